# Golden tests: every .rcl file here has a .json twin holding the diagnostics
# `rclc check --format json` must print. RCL_UPDATE_GOLDEN=1 ctest -R golden rewrites them.
# Debian's interpreter first: a pyenv shim costs a second per start.
find_program(RCL_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT RCL_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(RCL_PYTHON ${Python3_EXECUTABLE})
endif()
file(GLOB_RECURSE RCL_GOLDEN_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*.rcl)
foreach(file ${RCL_GOLDEN_FILES})
  add_test(NAME golden/${file}
           COMMAND ${RCL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.py
                   $<TARGET_FILE:rclc> ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
