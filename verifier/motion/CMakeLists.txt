# rcl_motion: base motion checks (sweeps) and the goto/approach planner (README.md here).
# The footprint-versus-cell geometry is exact and our own (swept_footprint.h says why not FCL);
# the public headers (sweep.h, planner.h) need only rcl_world's types. OMPL (ompl_stage.cpp
# only) tries the narrow-passage case first; the exact (x, y, yaw) lattice search decides when
# it finds nothing (ompl_stage.h says why).
find_package(ompl REQUIRED)
# OMPL_LIBRARIES names Boost libraries libompl-dev does not install; libompl.so alone links
# (it pulls the Boost runtimes itself). See the workplace's notes/dependencies.md.
list(GET OMPL_LIBRARIES 0 RCL_OMPL_LIBRARY)

add_library(rcl_motion STATIC
  footprint_geometry.cpp
  swept_footprint.cpp
  sweep.cpp
  clearance_margin.cpp
  clearance.cpp
  map_cache.cpp
  grid_search.cpp
  lattice.cpp
  planner.cpp
  ompl_stage.cpp
  approach.cpp)
target_include_directories(rcl_motion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rcl_motion PUBLIC rcl_world PRIVATE rcl_support ${RCL_OMPL_LIBRARY})
target_include_directories(rcl_motion SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})

# The distance transform is the first goto's cost on every new SLAM map; its row sweeps are
# branch-free min/add loops that GCC vectorizes only at -O3 (RelWithDebInfo builds at -O2).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(clearance.cpp PROPERTIES COMPILE_OPTIONS "-O3")
endif()
