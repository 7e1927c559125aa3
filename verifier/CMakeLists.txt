# The runtime verifier (spec section 8). verifier/ is an include root: `#include "world/world.h"`.
# It may use compiler/; nothing in compiler/ uses it.

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PNG REQUIRED)
find_package(octomap REQUIRED)
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)

# What the robot knows before a program runs: maps, OctoMap, URDF model, objects (world/).
add_subdirectory(world)

# Base motion checks against the occupancy grid (FCL) and the goto/approach planner (motion/).
add_subdirectory(motion)

# The arm checks: reach, IK, arm vs OctoMap (FCL), base poses, gripper limits (arm/).
add_subdirectory(arm)

# Algorithm 1 over the CFG, the runtime data, and every command's check (runtime/), on top of
# the base motion checks (motion/) and the arm checks (arm/).
add_subdirectory(runtime)

# What the generation prompt says about a world (commands/world_environment.h): rclc prompt,
# the repair loop and the MCP server all describe worlds the same way.
add_library(rcl_world_environment STATIC commands/world_environment.cpp)
target_include_directories(rcl_world_environment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcl_world_environment PUBLIC rcl_runtime rcl_prompt)

# The SVG picture of a verification (picture/), and the LLM repair loop (repair/).
add_subdirectory(picture)
add_subdirectory(repair)

# The simulated robot of the closed loop (simulator/): truth map, LiDAR, perception answers.
add_subdirectory(simulator)

# rclc's verifier subcommands and --world support (commands/): compiled into the rclc
# executable, which the compiler defines; the compiler's libraries never see the verifier.
add_library(rcl_verifier_commands STATIC
  commands/verify_command.cpp
  commands/run_command.cpp
  commands/world_support.cpp
  commands/world_input.cpp
  commands/repair_command.cpp)
target_include_directories(rcl_verifier_commands PRIVATE ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(rcl_verifier_commands
  PUBLIC rcl_runtime rcl_simulator CLI11::CLI11 rcl_diagnostics nlohmann_json::nlohmann_json
         rcl_picture rcl_repair rcl_world_environment)
