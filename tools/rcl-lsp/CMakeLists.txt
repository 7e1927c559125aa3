# rcl-lsp: the language server's executable (the server itself is lsp/).
#
# Diagnostics link their codes to docs/diagnostics.md (codeDescription). The page is installed
# as ${CMAKE_INSTALL_DOCDIR}/diagnostics.md and copied to the same place in the build tree (which
# mirrors the installed layout, CMakeLists.txt), so rcl-lsp finds it beside itself in both, the
# way rclc finds its parts. RCL_DIAGNOSTICS_DOCS_URI, when set, names another place (a web page).
set(RCL_DIAGNOSTICS_DOCS_URI "" CACHE STRING
    "Where diagnostics' codeDescription links point (default: the installed docs/diagnostics.md)")
file(RELATIVE_PATH RCL_DOCS_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DOCDIR})
cmake_path(SET rcl_build_docdir NORMALIZE "${RCL_BUILD_BINDIR}/${RCL_DOCS_FROM_BIN}")
configure_file(${PROJECT_SOURCE_DIR}/docs/diagnostics.md ${rcl_build_docdir}/diagnostics.md
               COPYONLY)
install(FILES ${PROJECT_SOURCE_DIR}/docs/diagnostics.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

add_executable(rcl-lsp main.cpp)
target_link_libraries(rcl-lsp PRIVATE rcl_lsp_protocol rcl_cli)
target_compile_definitions(rcl-lsp PRIVATE RCL_DIAGNOSTICS_DOCS_URI="${RCL_DIAGNOSTICS_DOCS_URI}"
                                           RCL_DOCS_FROM_BIN="${RCL_DOCS_FROM_BIN}"
                                           RCL_PARTS_FROM_BIN="${RCL_PARTS_FROM_BIN}")
set_target_properties(rcl-lsp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${RCL_BUILD_BINDIR})
install(TARGETS rcl-lsp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# rcl.runtimeVerify runs the verifier in rclc's part rclc-world (server/runtime_verify.h), found
# in ${RCL_BUILD_PARTSDIR} beside the build's bin as in the install (libexec/rcl): whoever
# builds the server (the editor tests, the LSP client test) gets it.
add_dependencies(rcl-lsp rclc-world)
