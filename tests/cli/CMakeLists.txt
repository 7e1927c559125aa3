# rclc's command line as a user meets it: exit codes, stdin, formats, unreadable files.
find_program(RCL_CLI_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT RCL_CLI_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(RCL_CLI_PYTHON ${Python3_EXECUTABLE})
endif()
add_test(NAME rclc_check_cli COMMAND ${RCL_CLI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.py
         $<TARGET_FILE:rclc>)
add_test(NAME rclc_format_cli COMMAND ${RCL_CLI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/format_cli.py
         $<TARGET_FILE:rclc>)
# The verifier's subcommands (verify, run, feedback --world, prompt --world) on the example world.
add_test(NAME rclc_verify_cli COMMAND ${RCL_CLI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verify_cli.py
         $<TARGET_FILE:rclc> ${PROJECT_SOURCE_DIR})
# What rclc loads: the compiler's subcommands none of the verifier's libraries (tools/rclc/part.h).
add_test(NAME rclc_startup_libraries
         COMMAND ${RCL_CLI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/startup_libraries.py
                 $<TARGET_FILE:rclc> $<TARGET_FILE:rclc-world> $<TARGET_FILE:rclc-repair>
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE:rcl-lsp>)
# rclc eval over two model folders on the example world: the table, --shard/--merge, --jobs.
add_test(NAME rclc_eval_cli COMMAND ${RCL_CLI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/eval_cli.py
         $<TARGET_FILE:rclc> ${PROJECT_SOURCE_DIR})
# The changed-environment example (examples/moved-furniture): stop, re-verify, never collide.
add_test(NAME rclc_moved_furniture_cli
         COMMAND ${RCL_CLI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/moved_furniture_cli.py
                 $<TARGET_FILE:rclc> ${PROJECT_SOURCE_DIR})
