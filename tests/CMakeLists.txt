find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(support/programs)
add_subdirectory(support/lsp_metamodel)

# One gtest binary per component; each folder adds its own. The list is written out, so the
# build does not depend on which folders happen to exist.
set(RCL_UNIT_TEST_COMPONENTS
    source support values cfg codegen diagnostics format grammar hostile lexer parser prompt sema
    world verifier_arm verifier_motion verifier_runtime verifier_api verifier_picture
    verifier_soundness verifier_python_parity
    lsp_analysis lsp_ide lsp_metamodel lsp_protocol lsp_transcripts lsp_transport)
foreach(component ${RCL_UNIT_TEST_COMPONENTS})
  add_subdirectory(unit/${component})
endforeach()
# A folder of tests left off the list would never be built or run, silently (four were, until
# 2026-12-20): configuring fails instead. This only checks the list; it adds nothing to the build.
file(GLOB unit_folders RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/unit
     ${CMAKE_CURRENT_SOURCE_DIR}/unit/*/CMakeLists.txt)
foreach(folder ${unit_folders})
  get_filename_component(folder ${folder} DIRECTORY)
  if(NOT folder IN_LIST RCL_UNIT_TEST_COMPONENTS)
    message(FATAL_ERROR "tests/unit/${folder} is not in RCL_UNIT_TEST_COMPONENTS "
                        "(tests/CMakeLists.txt): its tests would never run")
  endif()
endforeach()

add_subdirectory(golden)
add_subdirectory(llm_corpus) # after golden: it uses RCL_PYTHON
add_subdirectory(cli)
# The repair loop against a scripted LLM server, the MCP server with a scripted client, the
# language server with the VS Code client libraries, and the installed layout.
add_subdirectory(repair)
add_subdirectory(mcp)
add_subdirectory(lsp_client)
add_subdirectory(install)
add_subdirectory(fuzz)

if(RCL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
