# rcl_world_file: the world file's YAML and its object list alone (world_objects.h), for the
# language server's completion, which must start without the libraries the rest loads.
add_library(rcl_world_file STATIC
  load_error.cpp
  file_io.cpp
  yaml_fields.cpp
  world_objects.cpp)
target_include_directories(rcl_world_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rcl_world_file PUBLIC Eigen3::Eigen PRIVATE rcl_support yaml-cpp)

# rcl_world: loads a world file (spec: world-and-runtime.md) into rcl::verifier types.
# The heavy third-party headers (urdfdom/TinyXML, OctoMap, libpng, yaml-cpp) stay private: the
# public headers need only the standard library and Eigen.
add_library(rcl_world STATIC
  occupancy_grid.cpp
  pixel_to_cell.cpp
  image_reader.cpp
  pgm_reader.cpp
  png_reader.cpp
  map_loader.cpp
  footprint.cpp
  kinematic_chain.cpp
  urdf_loader.cpp
  octomap_loader.cpp
  world_loader.cpp)
target_include_directories(rcl_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rcl_world
  PUBLIC rcl_world_file Eigen3::Eigen
  PRIVATE rcl_support yaml-cpp PNG::PNG urdfdom::urdfdom_model console_bridge::console_bridge octomap)
