# rcl-mcp: the Model Context Protocol server (stdio, one message per line) with the tools
# rcl_check, rcl_verify, rcl_feedback, rcl_prompt. It reuses the transport's JSON-RPC parsing
# and error types, and the verifier's tool texts; it needs the verifier.
if(TARGET rcl_tool_check AND TARGET rcl_world_environment)
  add_library(rcl_mcp STATIC line_transport.cpp mcp_server.cpp rcl_tools.cpp)
  target_include_directories(rcl_mcp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(rcl_mcp PUBLIC rcl_lsp_transport rcl_tool_check rcl_world_environment
                        rcl_prompt)
  add_executable(rcl-mcp main.cpp)
  target_link_libraries(rcl-mcp PRIVATE rcl_mcp)
  target_compile_definitions(rcl-mcp PRIVATE RCL_VERSION="${RCL_VERSION_STRING}")
endif()
