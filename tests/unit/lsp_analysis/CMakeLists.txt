# The language server's analysis API and its document store, without JSON.
add_executable(rcl_lsp_analysis_tests
  positions_test.cpp
  hover_test.cpp
  completion_test.cpp
  signature_help_test.cpp
  navigation_test.cpp
  code_actions_test.cpp
  inlay_hints_test.cpp
  document_store_test.cpp
  child_process_test.cpp)
target_link_libraries(rcl_lsp_analysis_tests PRIVATE rcl_lsp_analysis rcl_lsp_server
                      GTest::gmock GTest::gtest_main)
gtest_discover_tests(rcl_lsp_analysis_tests)
