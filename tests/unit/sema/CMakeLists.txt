add_executable(rcl-sema-tests sema_test.cpp diagnostic_cap_test.cpp nesting_limits_test.cpp
                              llm_feedback_test.cpp incremental_analysis_test.cpp)
# rcl_codegen: the nesting tests check that the emitter refuses exactly what the analysis does.
target_link_libraries(rcl-sema-tests PRIVATE rcl_compiler rcl_codegen rcl_program_generator
                                             GTest::gtest_main)
gtest_discover_tests(rcl-sema-tests)
