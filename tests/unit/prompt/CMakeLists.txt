add_executable(rcl-prompt-tests
  commands_test.cpp
  environment_test.cpp
  examples_test.cpp
  profile_test.cpp
  prompt_helpers.cpp)
target_link_libraries(rcl-prompt-tests PRIVATE rcl_prompt rcl_compiler GTest::gtest_main)
target_compile_definitions(rcl-prompt-tests PRIVATE
  RCL_GRAMMAR_FILE="${PROJECT_SOURCE_DIR}/grammar/rcl.grammar"
  RCL_TEST_PROFILE="${CMAKE_CURRENT_SOURCE_DIR}/test_profile.yaml")
gtest_discover_tests(rcl-prompt-tests)

# rclc prompt end to end: the task comes last, a profile changes the commands, and a bad profile
# is a clear error with exit status 2.
add_test(NAME rclc_prompt_cli
  COMMAND ${CMAKE_COMMAND} -DRCLC=$<TARGET_FILE:rclc>
          -DPROFILE=${CMAKE_CURRENT_SOURCE_DIR}/test_profile.yaml
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_cli.cmake)
