add_executable(rcl-cfg-tests cfg_test.cpp)
target_link_libraries(rcl-cfg-tests PRIVATE rcl_compiler nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(rcl-cfg-tests)
