# Hand-written lexer vs a re2c scanner of the same token classes: a plain timing program, not
# run by ctest. Built only with RCL_BUILD_BENCHMARKS and when re2c is installed.
if(NOT RCL_BUILD_BENCHMARKS)
  return()
endif()
find_program(RE2C_EXECUTABLE re2c)
if(NOT RE2C_EXECUTABLE OR NOT TARGET rcl_program_generator)
  message(STATUS "rcl-lexer-bench: skipped (needs re2c and tests/support/programs)")
  return()
endif()

set(RE2C_OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/re2c_scanner.cpp)
add_custom_command(
  OUTPUT ${RE2C_OUTPUT}
  COMMAND ${RE2C_EXECUTABLE} -W --no-generation-date --no-version
          ${CMAKE_CURRENT_SOURCE_DIR}/re2c_scanner.re -o ${RE2C_OUTPUT}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/re2c_scanner.re
  COMMENT "re2c: generating the comparison scanner"
  VERBATIM)

# EXCLUDE_FROM_ALL: built on request only (`ninja rcl-lexer-bench`), a comparison, not a suite.
add_executable(rcl-lexer-bench EXCLUDE_FROM_ALL lexer_bench.cpp ${RE2C_OUTPUT})
target_include_directories(rcl-lexer-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcl-lexer-bench PRIVATE rcl_lexer rcl_program_generator)
