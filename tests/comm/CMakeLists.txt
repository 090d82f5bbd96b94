coopsim_add_test_suite(NAME comm LIBS coopsim_comm spdlog::spdlog CycloneDDS::ddsc TIMEOUT 60
  PROCESSORS 2)
# A second process for the cross-process round trip (comm_process_test.cpp).
add_executable(comm_echo comm_echo.cpp)
target_compile_options(comm_echo PRIVATE ${COOPSIM_WARNINGS})
target_link_libraries(comm_echo PRIVATE coopsim_comm)
add_dependencies(tests_comm comm_echo)
# The plain or secured peer of the DDS Security tests (dds_security_test.cpp).
add_executable(comm_secure_peer comm_secure_peer.cpp)
target_compile_options(comm_secure_peer PRIVATE ${COOPSIM_WARNINGS})
target_link_libraries(comm_secure_peer PRIVATE coopsim_comm)
add_dependencies(tests_comm comm_secure_peer)
