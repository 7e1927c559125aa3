# The language server, bottom layer first. Each layer knows only the one below it:
# transport/ (JSON-RPC framing, no LSP semantics) → protocol adapter → analysis API.
add_subdirectory(transport)
add_subdirectory(analysis)
# Semantic tokens, folding ranges, document symbols (rcl_lsp_ide), written beside the analysis.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/analysis/ide.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/analysis/ide.cmake)
endif()
add_subdirectory(server)
add_subdirectory(protocol)
# rcl-mcp, the Model Context Protocol server for LLM agents (mcp/).
add_subdirectory(mcp)

# rcl-lsp, at ${CMAKE_BINARY_DIR}/lsp/rcl-lsp (the editor clients start it from there).
set(RCL_LSP_DOCS_URI "file://${PROJECT_SOURCE_DIR}/docs/diagnostics.md"
    CACHE STRING "Where diagnostics' codeDescription links point (docs/diagnostics.md)")
add_executable(rcl-lsp main.cpp)
target_link_libraries(rcl-lsp PRIVATE rcl_lsp_protocol)
target_compile_definitions(rcl-lsp PRIVATE RCL_VERSION="${RCL_VERSION_STRING}"
                           RCL_LSP_DOCS_URI="${RCL_LSP_DOCS_URI}")
