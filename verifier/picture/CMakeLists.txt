# rcl_picture: the SVG of what the verifier saw (picture.h), and its input built from a
# VerificationResult (picture_input.h). No XML library: the writer escapes everything itself.
add_library(rcl_picture STATIC
  svg_text.cpp
  map_layer.cpp
  picture.cpp
  shapes.cpp
  layers.cpp
  legend.cpp
  picture_input.cpp)
target_include_directories(rcl_picture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rcl_picture PUBLIC rcl_runtime rcl_world)
