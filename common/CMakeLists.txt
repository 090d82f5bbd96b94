coopsim_add_component(NAME common
  PUBLIC_DEPS spdlog::spdlog yaml-cpp Threads::Threads
  PRIVATE_DEPS ZLIB::ZLIB)
# The commit this tree was built from (coopsim/common/build_info.hpp), refreshed at
# every build; the generated header changes only when the commit or dirtiness does.
set(git_commit_header ${CMAKE_CURRENT_BINARY_DIR}/generated/coopsim_git_commit.hpp)
add_custom_target(coopsim_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${git_commit_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${git_commit_header}
  COMMENT "coopsim: recording the git commit")
add_dependencies(coopsim_common coopsim_git_commit)
target_include_directories(coopsim_common PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
