add_library(rcl_program_generator STATIC program_generator.cpp)
target_include_directories(rcl_program_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
