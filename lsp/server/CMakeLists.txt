# Documents, settings, worlds and workspace commands: the server's state in editor terms, no
# JSON. main.cpp (rcl-lsp) is built from lsp/CMakeLists.txt.
add_library(rcl_lsp_server STATIC
  uri.cpp
  document_store.cpp
  robot_profile.cpp
  world_objects.cpp
  workspace_commands.cpp
  runtime_verify.cpp)
target_include_directories(rcl_lsp_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rcl_lsp_server PUBLIC rcl_lsp_analysis rcl_lsp_transport PRIVATE rcl_codegen)
# Object names for completion come from the world file, through the verifier's loader.
if(TARGET rcl_world)
  target_link_libraries(rcl_lsp_server PRIVATE rcl_world)
  target_compile_definitions(rcl_lsp_server PRIVATE RCL_LSP_WITH_WORLD)
endif()
# rcl.runtimeVerify: the runtime verifier and its picture.
if(TARGET rcl_runtime AND TARGET rcl_picture)
  target_link_libraries(rcl_lsp_server PRIVATE rcl_runtime rcl_picture)
  target_compile_definitions(rcl_lsp_server PRIVATE RCL_LSP_WITH_VERIFIER)
endif()
