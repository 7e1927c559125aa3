add_executable(rcl-grammar-tests grammar_analysis_test.cpp command_table_test.cpp)
target_link_libraries(rcl-grammar-tests PRIVATE rcl_grammar_analysis rcl_grammar GTest::gtest_main)
target_compile_definitions(rcl-grammar-tests PRIVATE
  RCL_GRAMMAR_FILE="${PROJECT_SOURCE_DIR}/grammar/rcl.grammar")
gtest_discover_tests(rcl-grammar-tests)

# The build-time check itself: rcl-grammar must refuse a grammar that is not LL(1), naming the
# rule, the token and both productions.
add_test(NAME grammar_tool_rejects_conflict
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:rcl-grammar>
          -DGRAMMAR=${CMAKE_CURRENT_SOURCE_DIR}/not_ll1.grammar
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_conflict.cmake)
