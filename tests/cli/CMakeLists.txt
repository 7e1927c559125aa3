# rclc's command line as a user meets it: exit codes, stdin, formats, unreadable files.
find_program(RCL_CLI_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT RCL_CLI_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(RCL_CLI_PYTHON ${Python3_EXECUTABLE})
endif()
add_test(NAME rclc_check_cli COMMAND ${RCL_CLI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.py
         $<TARGET_FILE:rclc>)
