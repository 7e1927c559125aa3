# `cmake --install` into a temporary prefix, then the installed rclc runs its parts from there
# (tools/rclc/part.h): the layout a .deb ships (/usr/bin, /usr/libexec/rcl).
find_program(RCL_INSTALL_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME install_layout
         COMMAND ${RCL_INSTALL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/install_layout.py
                 ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_INSTALL_BINDIR} ${RCL_INSTALL_PARTSDIR})
set_tests_properties(install_layout PROPERTIES TIMEOUT 300)

# The .deb (packaging/CMakeLists.txt): built by cpack, unpacked with dpkg -x into a temporary
# root, its rclc, rcl-lsp, completions and man pages run from there.
find_program(RCL_DPKG dpkg)
if(RCL_DPKG)
  add_test(NAME install/package_deb
           COMMAND ${RCL_INSTALL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/package_deb.py
                   ${CMAKE_CPACK_COMMAND} ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_COMMAND} $<TARGET_EXISTS:rcl-package-vsix>)
  # With node and npm the package must hold the .vsix: the test builds it after the .vsix
  # fixture (editor-clients/CMakeLists.txt), so two builds never run in this directory at once.
  set_tests_properties(install/package_deb PROPERTIES TIMEOUT 600 LABELS package
                       FIXTURES_REQUIRED rcl_vsix)
else()
  message(STATUS "install/package_deb: not registered, dpkg is missing (not a Debian system?)")
endif()

# The zsh completion the package installs (packaging/: target rcl-cli-docs, in ALL, writes it)
# completes subcommands, options and values in a real interactive zsh on a pseudo-terminal.
# zsh comes with the tests group of .ci/install-deps.sh; without it the test fails and says so.
add_test(NAME install/zsh_completion
         COMMAND ${RCL_INSTALL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/zsh_completion.py
                 ${CMAKE_BINARY_DIR}/packaging/cli-docs/zsh ${RCL_BUILD_BINDIR})
set_tests_properties(install/zsh_completion PROPERTIES TIMEOUT 120)
