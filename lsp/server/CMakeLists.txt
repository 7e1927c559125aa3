# Documents, settings, worlds and workspace commands: the server's state in editor terms; JSON
# only as the value a workspace command returns.
add_library(rcl_lsp_server STATIC
  uri.cpp
  document_store.cpp
  robot_profile.cpp
  world_objects.cpp
  workspace_commands.cpp
  child_process.cpp
  runtime_verify.cpp)
target_include_directories(rcl_lsp_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# Object names for completion come from the world file's object list alone (rcl_world_file);
# rcl.runtimeVerify runs the verifier in rclc's part rclc-world, a child process. So the server
# links none of the verifier's libraries (OMPL, FCL, OctoMap, urdfdom, Boost: issue 16).
target_link_libraries(rcl_lsp_server PUBLIC rcl_lsp_analysis rcl_lsp_transport
                      nlohmann_json::nlohmann_json
                      PRIVATE rcl_codegen rcl_world_file rcl_diagnostics)
