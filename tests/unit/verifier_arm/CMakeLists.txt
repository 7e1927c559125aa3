# Tests of the arm checks (verifier/arm) on the example robot (examples/world/robot.urdf) and on
# small URDFs written in the tests; OctoMaps are built in memory.
find_package(octomap REQUIRED)

add_executable(verifier_arm_tests
  arm_test_support.cpp
  arm_geometry_test.cpp
  reach_test.cpp
  ik_solver_test.cpp
  arm_check_test.cpp
  arm_collision_test.cpp
  base_poses_test.cpp
  grip_test.cpp
  example_world_test.cpp
  self_collision_test.cpp)
target_link_libraries(verifier_arm_tests PRIVATE rcl_arm rcl_world GTest::gtest_main octomap)
target_compile_definitions(verifier_arm_tests PRIVATE
  RCL_EXAMPLE_WORLD_DIR="${PROJECT_SOURCE_DIR}/examples/world")
gtest_discover_tests(verifier_arm_tests DISCOVERY_TIMEOUT 30)
