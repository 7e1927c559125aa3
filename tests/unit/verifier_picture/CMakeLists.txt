# The verification picture (verifier/picture): map runs and downsampling, text escaping,
# determinism, the size of a 2000 x 2000 map; and `rclc verify --svg` on the example world,
# parsed as XML by Python (picture_cli.py).
if(TARGET rcl_picture)
  add_executable(verifier_picture_tests map_layer_test.cpp picture_test.cpp)
  target_link_libraries(verifier_picture_tests PRIVATE rcl_picture GTest::gtest_main)
  target_compile_definitions(verifier_picture_tests PRIVATE
    RCL_EXAMPLE_WORLD="${PROJECT_SOURCE_DIR}/examples/world/rcl-world.yaml"
    RCL_EXAMPLE_PROGRAMS="${PROJECT_SOURCE_DIR}/examples/programs")
  gtest_discover_tests(verifier_picture_tests DISCOVERY_TIMEOUT 30)

  find_program(RCL_PICTURE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  add_test(NAME rclc_verify_svg
           COMMAND ${RCL_PICTURE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/picture_cli.py
                   $<TARGET_FILE:rclc> ${PROJECT_SOURCE_DIR}/examples)
endif()
