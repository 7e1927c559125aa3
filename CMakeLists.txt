cmake_minimum_required(VERSION 3.25)
project(rcl VERSION 0.1.0 LANGUAGES CXX)

# rcl: compiler, runtime verifier and language server for the Robot Control Language.
# Layout and dependency direction are described in docs/ARCHITECTURE.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Every part (compiler, verifier, language server, tools) is always built; these only choose
# what is built around them.
option(RCL_BUILD_TESTS "Build the test suite" ON)
option(RCL_BUILD_BENCHMARKS "Build the Google Benchmark performance suite" ON)
option(RCL_SANITIZE "Build with the given sanitizers, e.g. address,undefined" "")
option(RCL_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)

if(RCL_SANITIZE)
  # A sanitizer report fails the test that triggered it instead of scrolling past.
  add_compile_options(-fsanitize=${RCL_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${RCL_SANITIZE})
endif()

# Fuzzing instruments every library for coverage; only the fuzz targets (tests/fuzz) link the
# libFuzzer driver. The `fuzz` preset adds RCL_SANITIZE=address,undefined.
if(RCL_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RCL_BUILD_FUZZERS needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++ or the `fuzz` preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# ccache, when installed, makes rebuilds in several build directories (presets, sanitizers,
# fuzzers) share their objects. CCACHE_BASEDIR set to the checkout makes the paths relative.
find_program(RCL_CCACHE ccache)
if(RCL_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${RCL_CCACHE})
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# The scripts build with CMAKE_UNITY_BUILD (.ci/build.sh, the presets): CMake compiles a
# target's sources in batches, each batch one unit that #includes them, so the dependencies'
# headers are read once per batch (docs/hardening.md, "Cost"). Every source must then compile
# beside the others of its target: no two may define the same name in an anonymous namespace.
# GCC takes a class defined in such an included .cpp for a header's and warns that a member of
# an anonymous-namespace type has internal linkage (-Wsubobject-linkage, meant for headers).
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-subobject-linkage)
endif()

set(RCL_VERSION_STRING ${PROJECT_VERSION})
set(RCL_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)

find_package(nlohmann_json 3.10 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)

# Where the executables go: the build tree is laid out as the installed one (bin/ and, for the
# parts of rclc that hold the verifier, libexec/rcl/), so rclc finds its parts the same way in
# both (tools/rclc/part.h).
include(GNUInstallDirs)
set(RCL_INSTALL_PARTSDIR ${CMAKE_INSTALL_LIBEXECDIR}/rcl)
set(RCL_INSTALL_FULL_PARTSDIR ${CMAKE_INSTALL_FULL_LIBEXECDIR}/rcl)
set(RCL_BUILD_BINDIR ${CMAKE_BINARY_DIR}/bin)
file(RELATIVE_PATH RCL_PARTS_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${RCL_INSTALL_FULL_PARTSDIR})
cmake_path(SET RCL_BUILD_PARTSDIR NORMALIZE "${RCL_BUILD_BINDIR}/${RCL_PARTS_FROM_BIN}")

# The three floors, each using only the ones before it (docs/ARCHITECTURE.md), then the
# executables over them.
add_subdirectory(compiler)
add_subdirectory(verifier)
add_subdirectory(lsp)
add_subdirectory(tools)

if(RCL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(RCL_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# Editor clients: the rcl-vsix target and the tests in real editors (editor-clients/).
add_subdirectory(editor-clients)

# cmake --install and the .deb around the executables: man pages, completions, editor files,
# the .vsix; last, because CPack packages every install rule above.
add_subdirectory(packaging)
