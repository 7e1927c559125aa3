# The language server's editor features on one Compilation: semantic tokens, folding, symbols.
add_executable(rcl-lsp-ide-tests semantic_tokens_test.cpp folding_test.cpp symbols_test.cpp
                                 corpus.cpp)
target_link_libraries(rcl-lsp-ide-tests PRIVATE rcl_lsp_ide GTest::gtest_main)
target_compile_definitions(rcl-lsp-ide-tests PRIVATE RCL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(rcl-lsp-ide-tests)
