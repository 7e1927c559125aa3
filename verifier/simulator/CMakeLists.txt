# rcl_simulator: the simulated robot of the closed loop (simulator.h): executes verified
# segments on the truth map, ray-casts the LiDAR, answers perception queries.
add_library(rcl_simulator STATIC lidar.cpp simulator.cpp)
target_include_directories(rcl_simulator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rcl_simulator PUBLIC rcl_runtime rcl_motion rcl_world)
