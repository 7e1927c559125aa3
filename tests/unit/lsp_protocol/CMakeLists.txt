# The protocol adapter over a real transport on string streams: lifecycle, errors,
# cancellation, framing, long requests in the background. Every server message is checked
# against the LSP 3.17 meta model.
if(NOT TARGET rcl_lsp_metamodel)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../support/lsp_metamodel
                   ${CMAKE_BINARY_DIR}/tests/support/lsp_metamodel)
endif()

add_executable(rcl_lsp_protocol_tests lifecycle_test.cpp framing_test.cpp hostile_document_test.cpp
                                      diagnostics_pull_test.cpp background_test.cpp)
target_include_directories(rcl_lsp_protocol_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The verifier API and its picture, in the test only: background_test compares what
# rcl.runtimeVerify (which runs them in rclc-world) gives with what they give in-process.
target_link_libraries(rcl_lsp_protocol_tests PRIVATE rcl_lsp_protocol rcl_lsp_metamodel
                      rcl_verifier_api rcl_picture GTest::gmock GTest::gtest_main)
# rcl.runtimeVerify runs the verifier in rclc-world (lsp/server/runtime_verify.h): the one built.
target_compile_definitions(rcl_lsp_protocol_tests PRIVATE
  RCL_EXAMPLE_WORLD="${PROJECT_SOURCE_DIR}/examples/world/rcl-world.yaml"
  RCL_WORLD_PART="$<TARGET_FILE:rclc-world>")
add_dependencies(rcl_lsp_protocol_tests rclc-world)
gtest_discover_tests(rcl_lsp_protocol_tests)
