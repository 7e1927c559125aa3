# Hostile inputs through whole components (issue 8), each case in a child process so its peak
# memory and the work it costs can be bounded and a crash is a failure, not the end of the
# binary (isolated.h, allocation_count.h). The lexer's, parser's and loaders' own hostile tests
# live with them. The texts and the child processes are a library of their own, so the hostile
# rows of the benchmark table (tests/bench/hostile) time the very cases these tests assert.
add_library(rcl_hostile_support STATIC isolated.cpp allocation_count.cpp hostile_texts.cpp)
target_include_directories(rcl_hostile_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcl_hostile_support PUBLIC rcl_compiler) # codesOf reads a Compilation

add_executable(rcl-hostile-tests compiler_hostile_test.cpp fuzz_regressions_test.cpp
                                 world_hostile_test.cpp)
target_link_libraries(rcl-hostile-tests PRIVATE rcl_hostile_support rcl_compiler rcl_codegen
                                                rcl_world GTest::gtest_main)
target_compile_definitions(rcl-hostile-tests PRIVATE
  RCL_RCLC="$<TARGET_FILE:rclc>"
  RCL_EXAMPLE_PROGRAM="${PROJECT_SOURCE_DIR}/examples/programs/fetch_bottle.rcl"
  RCL_WORLD_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/world")
add_dependencies(rcl-hostile-tests rclc)
gtest_discover_tests(rcl-hostile-tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS hostile)
