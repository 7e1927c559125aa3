# Editor clients (editor-clients/README.md): the VS Code extension's .vsix (target rcl-vsix, not
# in ALL) and the tests that drive each client in its real editor against this build's rcl-lsp
# and rclc.
#
# RCL_EDITOR_TESTS: AUTO registers the tests whose editor is installed and says which are not;
# ON (the default when CI is set) registers every one, so an editor that .ci/install-deps.sh did
# not install fails its test instead of vanishing; OFF registers none.
set(RCL_EDITOR_TESTS AUTO CACHE STRING "Editor tests: AUTO, ON or OFF")
set_property(CACHE RCL_EDITOR_TESTS PROPERTY STRINGS AUTO ON OFF)

find_program(RCL_EDITORS_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT RCL_EDITORS_PYTHON)
  find_program(RCL_EDITORS_PYTHON NAMES python3)
endif()
find_program(RCL_NPM npm)
find_program(RCL_NODE node)
find_program(RCL_BASH bash)

# The .vsix: sources staged into the build directory, npm ci there (again only when the lock
# changes), the TextMate grammar generated from grammar/, esbuild, vsce; it bundles this build's
# rcl-lsp as server/rcl-lsp, and the verifier's part it runs rcl.runtimeVerify in.
set(RCL_VSCODE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/vscode)
set(RCL_VSCODE_STAGE ${CMAKE_CURRENT_BINARY_DIR}/vscode)
set(RCL_VSIX ${CMAKE_CURRENT_BINARY_DIR}/rcl.vsix)
file(GLOB RCL_VSCODE_SOURCES CONFIGURE_DEPENDS ${RCL_VSCODE_DIR}/src/*.ts ${RCL_VSCODE_DIR}/snippets/*.json)
set(RCL_VSIX_SERVER $<TARGET_FILE:rcl-lsp>)
set(RCL_VSIX_PART $<TARGET_FILE:rclc-world>)
set(RCL_VSIX_SERVER_TARGET rcl-lsp rclc-world)
if(RCL_NPM AND RCL_NODE AND RCL_EDITORS_PYTHON)
  add_custom_command(
    OUTPUT ${RCL_VSIX}
    COMMAND ${RCL_BASH} ${RCL_VSCODE_DIR}/scripts/build-vsix.sh ${RCL_VSCODE_STAGE} ${RCL_VSIX} ${RCL_VSIX_SERVER} ${RCL_VSIX_PART}
    DEPENDS ${RCL_VSCODE_SOURCES} ${RCL_VSCODE_DIR}/package.json ${RCL_VSCODE_DIR}/package-lock.json
            ${RCL_VSCODE_DIR}/language-configuration.json ${RCL_VSCODE_DIR}/README.md
            ${RCL_VSCODE_DIR}/scripts/build-vsix.sh
            ${CMAKE_CURRENT_SOURCE_DIR}/tools/gen_grammars.py ${CMAKE_CURRENT_SOURCE_DIR}/tools/rcl_words.py
            ${PROJECT_SOURCE_DIR}/grammar/rcl.grammar ${PROJECT_SOURCE_DIR}/grammar/commands.yaml
            ${RCL_VSIX_SERVER_TARGET}
    COMMENT "Building the VS Code extension ${RCL_VSIX}"
    VERBATIM USES_TERMINAL)
  add_custom_target(rcl-vsix DEPENDS ${RCL_VSIX})
else()
  message(STATUS "rcl-vsix: not available (needs node, npm and python3)")
endif()

if(NOT RCL_BUILD_TESTS OR RCL_EDITOR_TESTS STREQUAL "OFF")
  return()
endif()

set(required ${RCL_EDITOR_TESTS})
# CI counts as set as .ci/test.sh counts it: any value but empty, "false" or "0".
if(required STREQUAL "AUTO" AND NOT "$ENV{CI}" MATCHES "^(|false|0)$")
  set(required ON)
endif()

# A test that always fails and says what is missing (only when the editor tests are required).
function(rcl_missing_editor_test name what)
  if(required STREQUAL "ON")
    add_test(NAME ${name} COMMAND ${RCL_BASH} -c
             "echo '${name}: ${what} is missing: run .ci/install-deps.sh editors and reconfigure'; exit 1")
  else()
    message(STATUS "${name}: not registered, ${what} is missing (.ci/install-deps.sh installs it)")
  endif()
endfunction()

set(src ${PROJECT_SOURCE_DIR})
set(rclc $<TARGET_FILE:rclc>)

# Generated editor grammars that are committed (Vim syntax, Emacs keywords) agree with grammar/.
add_test(NAME editors/grammars-in-sync
         COMMAND ${RCL_EDITORS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/gen_grammars.py --check)
# Every snippet, expanded with its defaults, checks clean.
add_test(NAME editors/vscode/snippets
         COMMAND ${RCL_EDITORS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_snippets.py ${rclc}
                 ${RCL_VSCODE_DIR}/snippets/rcl.json)

# VS Code: the .vsix is built once (a fixture), then the TextMate grammar test and code-server.
if(TARGET rcl-vsix)
  add_test(NAME editors/vscode/vsix
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target rcl-vsix)
  set_tests_properties(editors/vscode/vsix PROPERTIES FIXTURES_SETUP rcl_vsix TIMEOUT 600)
  add_test(NAME editors/vscode/tmgrammar
           COMMAND ${RCL_BASH} ${RCL_VSCODE_DIR}/test/run-tmgrammar.sh ${RCL_VSCODE_STAGE})
  set_tests_properties(editors/vscode/tmgrammar PROPERTIES FIXTURES_REQUIRED rcl_vsix TIMEOUT 60)
  # The extension's server lookup: an installed rcl-lsp on PATH is found (the package's .vsix).
  add_test(NAME editors/vscode/server-search
           COMMAND ${RCL_BASH} ${RCL_VSCODE_DIR}/test/run-server-search.sh ${RCL_VSCODE_STAGE}
                   $<TARGET_FILE:rcl-lsp> ${RCL_NODE})
  set_tests_properties(editors/vscode/server-search PROPERTIES FIXTURES_REQUIRED rcl_vsix
                       TIMEOUT 60)
else()
  rcl_missing_editor_test(editors/vscode/vsix "node/npm")
endif()

set(lsp $<TARGET_FILE:rcl-lsp>)

find_program(RCL_NVIM nvim)
if(RCL_NVIM)
  # Two parts of one script: the compile-phase features, and :RclVerify (rcl.runtimeVerify).
  add_test(NAME editors/nvim
           COMMAND ${RCL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/nvim/test/run.sh ${lsp} ${rclc} ${src})
  add_test(NAME editors/nvim/verify
           COMMAND ${RCL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/nvim/test/run.sh ${lsp} ${rclc} ${src})
  set_tests_properties(editors/nvim PROPERTIES TIMEOUT 150 ENVIRONMENT RCL_TEST_PART=lsp)
  set_tests_properties(editors/nvim/verify PROPERTIES TIMEOUT 150 ENVIRONMENT RCL_TEST_PART=verify)
else()
  rcl_missing_editor_test(editors/nvim "Neovim (nvim)")
endif()

find_program(RCL_EMACS emacs)
if(RCL_EMACS)
  add_test(NAME editors/emacs
           COMMAND ${RCL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/emacs/test/run.sh ${lsp} ${rclc} ${src})
  set_tests_properties(editors/emacs PROPERTIES TIMEOUT 150)
else()
  rcl_missing_editor_test(editors/emacs "Emacs (emacs-nox, elpa-eglot)")
endif()

set(RCL_CODE_SERVER_DIR "$ENV{RCL_CODE_SERVER_DIR}")
if(NOT RCL_CODE_SERVER_DIR)
  set(RCL_CODE_SERVER_DIR /opt/rcl/code-server-4.100.3)
endif()
find_program(RCL_CODE_SERVER code-server HINTS ${RCL_CODE_SERVER_DIR}/node_modules/.bin NO_DEFAULT_PATH)
find_program(RCL_CHROMIUM chromium)
if(TARGET rcl-vsix AND RCL_CODE_SERVER AND RCL_CHROMIUM)
  # Heavy (a VS Code server and a browser): run alone, so parallel tests do not starve it.
  add_test(NAME editors/vscode/code-server
           COMMAND ${CMAKE_COMMAND} -E env CODE_SERVER=${RCL_CODE_SERVER} RCL_VSIX=${RCL_VSIX}
                   RCLC=${rclc} RCL_SOURCE_DIR=${src} RCL_NODE_MODULES=${RCL_VSCODE_STAGE}/node_modules
                   RCL_ARTIFACTS=${CMAKE_CURRENT_BINARY_DIR}/artifacts CHROMIUM=${RCL_CHROMIUM}
                   ${RCL_NODE} ${RCL_VSCODE_DIR}/test/e2e/code-server.test.js)
  set_tests_properties(editors/vscode/code-server PROPERTIES FIXTURES_REQUIRED rcl_vsix
                       RUN_SERIAL ON TIMEOUT 240)
else()
  rcl_missing_editor_test(editors/vscode/code-server
                          "code-server 4.100.3 (editor-clients/vscode/test/install-code-server.sh) or chromium")
endif()
