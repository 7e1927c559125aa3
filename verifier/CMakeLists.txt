# The runtime verifier (spec section 8). verifier/ is an include root: `#include "world/world.h"`.
# It may use compiler/; nothing in compiler/ uses it.

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PNG REQUIRED)
find_package(octomap REQUIRED)
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)

# What the robot knows before a program runs: maps, OctoMap, URDF model, objects (world/).
add_subdirectory(world)
