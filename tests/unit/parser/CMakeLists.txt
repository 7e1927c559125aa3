add_executable(rcl-parser-tests parser_test.cpp recovery_test.cpp hostile_input_test.cpp
                                tree_walk_test.cpp foreign_constructs_test.cpp
                                incremental_parse_test.cpp)
target_link_libraries(rcl-parser-tests PRIVATE rcl_compiler rcl_program_generator GTest::gtest_main)
gtest_discover_tests(rcl-parser-tests)
