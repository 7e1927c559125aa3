add_executable(rcl-sema-tests sema_test.cpp)
target_link_libraries(rcl-sema-tests PRIVATE rcl_compiler rcl_program_generator GTest::gtest_main)
gtest_discover_tests(rcl-sema-tests)
