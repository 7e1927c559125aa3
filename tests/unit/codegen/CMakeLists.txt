# Python code generation: the emitter's unit tests, the corpus (every tests/codegen_corpus/*.rcl
# is compiled with `rclc compile`, checked against the allowlist and run against a recording
# robot) and the `rclc compile` command line.
add_executable(rcl-codegen-tests python_literals_test.cpp python_emitter_test.cpp segment_steps_test.cpp)
target_link_libraries(rcl-codegen-tests PRIVATE rcl_codegen rcl_compiler GTest::gtest_main)
gtest_discover_tests(rcl-codegen-tests)

# Debian's interpreter first: a pyenv shim costs a second per start.
find_program(RCL_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT RCL_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(RCL_PYTHON ${Python3_EXECUTABLE})
endif()

set(RCL_CODEGEN_CORPUS ${PROJECT_SOURCE_DIR}/tests/codegen_corpus)
file(GLOB RCL_CODEGEN_CORPUS_FILES CONFIGURE_DEPENDS RELATIVE ${RCL_CODEGEN_CORPUS}
     ${RCL_CODEGEN_CORPUS}/*.rcl)
foreach(file ${RCL_CODEGEN_CORPUS_FILES})
  add_test(NAME codegen_corpus/${file}
           COMMAND ${RCL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_python.py
                   $<TARGET_FILE:rclc> ${PROJECT_SOURCE_DIR}/grammar/commands.yaml ${file}
           WORKING_DIRECTORY ${RCL_CODEGEN_CORPUS})
  set_tests_properties(codegen_corpus/${file} PROPERTIES TIMEOUT 120)
endforeach()

foreach(case refuses_errors warnings_do_not_block output_file missing_file unwritable_output
             stdin usage nesting_limits)
  add_test(NAME codegen_cli/${case}
           COMMAND ${RCL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.py $<TARGET_FILE:rclc>
                   ${case})
  set_tests_properties(codegen_cli/${case} PROPERTIES TIMEOUT 60)
endforeach()

# The allowlist itself: it must refuse what the emitter must never write.
add_test(NAME codegen_allowlist_selftest
         COMMAND ${RCL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_python_selftest.py
                 ${PROJECT_SOURCE_DIR}/grammar/commands.yaml)
