// One runtime-verification pass of a 200-instruction program on a 2000 x 2000-cell map
// (100 m x 100 m at 0.05 m) with the example robot: the figure issue 4 asks for beside the
// single goto of rcl-bench-motion. The program drives, turns and plans inside the first room,
// then crosses the whole map with one goto; the map's walls every 10 m have 1.2 m doorways.
// Cold: the first pass on a map version (the planner builds its clearance fields); warm: the
// next passes.
#include "motion/map_cache.h"
#include "pipeline/compilation.h"
#include "runtime/verifier.h"
#include "world/world_loader.h"

#include <benchmark/benchmark.h>
#include <string>

namespace {

using namespace rcl;
using namespace rcl::verifier;

constexpr int kSide = 2000;

const World& bigWorld() {
  static const World world = [] {
    World w = loadWorld(RCL_EXAMPLE_WORLD);
    OccupancyGrid grid(kSide, kSide, 0.05, {0, 0, 0}, OccupancyGrid::kFree);
    auto cells = grid.mutableCells();
    for (int wall = 200; wall < kSide; wall += 200) {
      for (int t = 0; t < kSide; ++t) {
        const bool doorway = (t % 200) >= 80 && (t % 200) < 104;
        for (int k = 0; k < 3 && !doorway; ++k) {
          cells[static_cast<size_t>(t) * kSide + wall + k] = OccupancyGrid::kOccupied;
          cells[static_cast<size_t>(wall + k) * kSide + t] = OccupancyGrid::kOccupied;
        }
      }
    }
    w.map = grid;
    w.truth = grid;
    w.start = Pose2D{2.0, 2.0, 0};
    w.objects.clear();
    return w;
  }();
  return world;
}

/// slam, then 198 instructions of driving, turning and goto inside the first room, then one
/// goto across the map: 200 instructions.
std::string program() {
  std::string text = "slam;\n";
  for (int i = 0; i < 66; ++i) {
    const double x = 2.0 + (i % 7);
    const double y = 2.0 + (i / 7 % 7);
    text += "goto " + std::to_string(x) + ", " + std::to_string(y) + ", 0;\n";
    text += "turnleft 90;\n";
    text += "turnright 90;\n";
  }
  text += "goto 95, 95, 0;\n";
  return text;
}

void BM_Verify200Instructions(benchmark::State& state, bool warm) {
  const World& world = bigWorld();
  const Compilation compilation(SourceText("bench.rcl", program()));
  if (warm) {
    verifyProgram(compilation, world); // builds the map's clearance fields once
  }
  for (auto _ : state) {
    if (!warm) {
      state.PauseTiming();
      motion::clearMapCache();
      state.ResumeTiming();
    }
    const VerificationResult r = verifyProgram(compilation, world);
    if (r.status != VerificationStatus::Complete || r.verified.size() != 200) {
      state.SkipWithError("the program did not verify completely");
    }
    benchmark::DoNotOptimize(r.verified.size());
  }
}
BENCHMARK_CAPTURE(BM_Verify200Instructions, warm, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Verify200Instructions, cold, false)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

} // namespace
