# rclc and its parts (part.h): rclc runs the compiler's subcommands and links the compiler only;
# rclc-world (verify, run, eval, feedback --world, prompt --world) adds the verifier; rclc-repair
# (repair) adds libcurl. Every subcommand's options are compiled once into rclc_commands and
# linked into all three, so each parses a command line the same way.
file(RELATIVE_PATH RCL_PARTS_RELATIVE ${CMAKE_INSTALL_FULL_BINDIR} ${RCL_INSTALL_FULL_PARTSDIR})

add_library(rclc_commands STATIC
  subcommands.cpp
  part.cpp
  source_input.cpp
  check_command.cpp
  cfg_command.cpp
  compile_command.cpp
  format_command.cpp
  feedback_command.cpp
  prompt_command.cpp
  verifier_commands.cpp
  eval_command.cpp)
# commands.h names verifier::ChatOptions (a plain struct) for repair's options; rclc links
# nothing of the verifier.
target_include_directories(rclc_commands PUBLIC ${PROJECT_SOURCE_DIR}/tools
                                                ${PROJECT_SOURCE_DIR}/verifier)
target_compile_definitions(rclc_commands PRIVATE RCL_VERSION="${RCL_VERSION_STRING}"
                                                 RCL_PARTS_RELATIVE="${RCL_PARTS_RELATIVE}")
target_link_libraries(rclc_commands
  PUBLIC rcl_cli rcl_compiler rcl_codegen rcl_prompt rcl_format rcl_diagnostics)

add_executable(rclc main.cpp)
target_link_libraries(rclc PRIVATE rclc_commands)

add_executable(rclc-world
  world/main.cpp
  world/verify_command.cpp
  world/run_command.cpp
  world/eval_command.cpp
  world/lsp_verify_command.cpp
  world/eval/programs.cpp
  world/eval/record.cpp
  world/eval/summary.cpp
  world/eval/merge.cpp
  world/eval/progress.cpp
  world_input.cpp)
target_link_libraries(rclc-world PRIVATE rclc_commands rcl_verifier_api rcl_picture)

add_executable(rclc-repair repair/main.cpp repair/repair_command.cpp world_input.cpp)
target_link_libraries(rclc-repair PRIVATE rclc_commands rcl_repair rcl_chat_client rcl_picture)

# The build tree is laid out as the installed one, so rclc finds its parts the same way in both.
set_target_properties(rclc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${RCL_BUILD_BINDIR})
set_target_properties(rclc-world rclc-repair PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                        ${RCL_BUILD_PARTSDIR})
# Whoever builds rclc (the tests, the editor clients) gets the parts it hands work to.
add_dependencies(rclc rclc-world rclc-repair)
install(TARGETS rclc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS rclc-world rclc-repair RUNTIME DESTINATION ${RCL_INSTALL_PARTSDIR})
