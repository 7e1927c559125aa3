# rcl_cli: the command-line setup every executable shares (cli.h): CLI11, --help, --version,
# exit status 2 on a usage error, --color, --no-warnings, --log; and writing the file an option
# names (output_file.h).
add_library(rcl_cli STATIC cli.cpp output_file.cpp)
target_include_directories(rcl_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(rcl_cli PRIVATE RCL_VERSION="${RCL_VERSION_STRING}")
target_link_libraries(rcl_cli PUBLIC CLI11::CLI11)
