# Tests of the base motion checks and the planner (verifier/motion), on hand-built maps whose
# answers are known by construction, on seeded random maps against an independent search, and
# on the example world (examples/world).
add_executable(verifier_motion_tests
  test_maps.cpp
  sweep_test.cpp
  clearance_margin_test.cpp
  fcl_reference.cpp
  swept_footprint_test.cpp
  clearance_test.cpp
  planner_test.cpp
  approach_test.cpp
  budget_test.cpp
  property_test.cpp
  example_world_test.cpp)
# FCL is the tests' independent reference for the exact footprint geometry (fcl_reference.h).
find_package(fcl 0.7 REQUIRED)
target_link_libraries(verifier_motion_tests PRIVATE rcl_motion fcl GTest::gtest_main)
target_compile_definitions(verifier_motion_tests PRIVATE
  RCL_EXAMPLE_WORLD="${PROJECT_SOURCE_DIR}/examples/world/rcl-world.yaml")
gtest_discover_tests(verifier_motion_tests DISCOVERY_TIMEOUT 60)
