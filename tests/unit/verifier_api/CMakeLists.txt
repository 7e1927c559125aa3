# Tests of the verifier API (verifier/api): one pass and its rules, the closed loop, the one
# verification JSON, the feedback text, cancellation, and many threads over one World. The small
# hand-built worlds come from the runtime tests' fixture.
add_executable(verifier_api_tests
  ${CMAKE_CURRENT_SOURCE_DIR}/../verifier_runtime/runtime_fixture.cpp
  verify_test.cpp
  closed_loop_test.cpp
  verification_json_test.cpp
  clearance_test.cpp)
target_include_directories(verifier_api_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../verifier_runtime)
target_link_libraries(verifier_api_tests PRIVATE rcl_verifier_api GTest::gmock GTest::gtest_main)
target_compile_definitions(verifier_api_tests PRIVATE
  RCL_EXAMPLE_WORLD="${PROJECT_SOURCE_DIR}/examples/world/rcl-world.yaml"
  RCL_EXAMPLE_PROGRAMS="${PROJECT_SOURCE_DIR}/examples/programs")
gtest_discover_tests(verifier_api_tests DISCOVERY_TIMEOUT 30)
