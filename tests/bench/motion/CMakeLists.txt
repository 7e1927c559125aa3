# goto and sweeps on large generated maps (Google Benchmark; built, never run by ctest).
# Run: build-*/tests/bench/motion/rcl-bench-motion (README.md here).
add_executable(rcl-bench-motion motion_bench.cpp)
target_link_libraries(rcl-bench-motion PRIVATE rcl_motion benchmark::benchmark_main)
