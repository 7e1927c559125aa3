# rcl_tool_check: the texts of rclc check/verify/feedback as library calls (tool_check.h), for
# the repair loop and the MCP server. rcl_repair: the VeBot repair loop against an
# OpenAI-compatible chat endpoint (libcurl), program extraction and the JSON log.
add_library(rcl_tool_check STATIC tool_check.cpp)
target_include_directories(rcl_tool_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rcl_tool_check PUBLIC rcl_runtime rcl_diagnostics
                      PRIVATE nlohmann_json::nlohmann_json)

find_package(CURL REQUIRED)
add_library(rcl_repair STATIC
  program_extraction.cpp
  chat_client.cpp
  repair_loop.cpp
  repair_log.cpp)
target_include_directories(rcl_repair PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rcl_repair PUBLIC rcl_tool_check rcl_world_environment rcl_prompt
                      PRIVATE CURL::libcurl nlohmann_json::nlohmann_json)
