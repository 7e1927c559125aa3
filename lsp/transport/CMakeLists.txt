# JSON-RPC 2.0 over a byte stream: Content-Length framing (LSP base protocol) or a delimited
# transcript for tests. Knows nothing about LSP methods.
find_package(Threads REQUIRED)

add_library(rcl_lsp_transport STATIC
  logger.cpp
  fd_stream.cpp
  byte_reader.cpp
  message_reader.cpp
  nesting_depth.cpp
  lone_surrogates.cpp
  json_rpc.cpp
  framing_transport.cpp
  stream_transport.cpp)
target_include_directories(rcl_lsp_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# Only json_rpc.cpp includes the full JSON library; the headers use <nlohmann/json_fwd.hpp>.
target_link_libraries(rcl_lsp_transport PUBLIC nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE rcl_support)
