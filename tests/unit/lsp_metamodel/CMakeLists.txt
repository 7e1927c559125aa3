# tests/CMakeLists.txt only adds tests/unit/*, so the support library is added from here.
if(NOT TARGET rcl_lsp_metamodel)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../support/lsp_metamodel
                   ${CMAKE_BINARY_DIR}/tests/support/lsp_metamodel)
endif()

add_executable(rcl_lsp_metamodel_tests
  type_check_test.cpp
  message_check_test.cpp)
target_link_libraries(rcl_lsp_metamodel_tests PRIVATE rcl_lsp_metamodel GTest::gtest_main)
gtest_discover_tests(rcl_lsp_metamodel_tests)
