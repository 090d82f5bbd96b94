# Run at every build (target coopsim_git_commit): writes OUT with the source tree's
# commit and whether it has uncommitted changes, rewriting it only when that changed, so
# a new commit recompiles one file (common/src/build_info.cpp) and relinks. Without git
# or outside a checkout (a tarball) the commit is "unknown".
#   cmake -DSOURCE_DIR=... -DOUT=... -P git_commit.cmake
set(commit "unknown")
set(dirty 0)
find_program(GIT git)
if(GIT)
  execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} rev-parse HEAD OUTPUT_VARIABLE head
                  RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(rc EQUAL 0 AND head MATCHES "^[0-9a-f]+$")
    set(commit ${head})
    # Tracked files only: build/ and runs/ are ignored, and untracked scratch files do
    # not change what was built.
    execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} status --porcelain --untracked-files=no
                    OUTPUT_VARIABLE changes RESULT_VARIABLE rc2 ERROR_QUIET)
    if(rc2 EQUAL 0 AND NOT changes STREQUAL "")
      set(dirty 1)
    endif()
  endif()
endif()
set(text "#pragma once\n#define COOPSIM_GIT_COMMIT \"${commit}\"\n#define COOPSIM_GIT_DIRTY ${dirty}\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
else()
  set(old "")
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
