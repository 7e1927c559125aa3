# A whole verification pass: 200 instructions on 500, 2000 and 4000 square maps (Google
# Benchmark; built, never run by ctest). Run: build/tests/bench/verifier/rcl-bench-verify
add_executable(rcl-bench-verify verify_bench.cpp)
target_link_libraries(rcl-bench-verify PRIVATE rcl_runtime rcl_motion benchmark::benchmark_main)
target_compile_definitions(rcl-bench-verify PRIVATE
  RCL_EXAMPLE_WORLD="${PROJECT_SOURCE_DIR}/examples/world/rcl-world.yaml")
