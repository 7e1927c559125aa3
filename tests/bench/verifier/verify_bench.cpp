// One runtime-verification pass of a 200-instruction program on square maps of 500, 2000 and
// 4000 cells a side (25, 100 and 200 m at 0.05 m) with the example robot: the figure issue 4
// asks for beside the single goto of rcl-bench-motion. The program drives, turns and plans
// inside the first room, then crosses the whole map with one goto; the map's walls every 10 m
// have 1.2 m doorways, at every size. Cold: the first pass on a map version (the planner builds
// its clearance fields); warm: the next passes.
#include "motion/map_cache.h"
#include "pipeline/compilation.h"
#include "runtime/verifier.h"
#include "world/world_loader.h"

#include <benchmark/benchmark.h>
#include <map>
#include <string>

namespace {

using namespace rcl;
using namespace rcl::verifier;

World generateWorld(int side) {
  World w = loadWorld(RCL_EXAMPLE_WORLD);
  OccupancyGrid grid(side, side, 0.05, {0, 0, 0}, OccupancyGrid::kFree);
  auto cells = grid.mutableCells();
  for (int wall = 200; wall < side; wall += 200) {
    for (int t = 0; t < side; ++t) {
      const bool doorway = (t % 200) >= 80 && (t % 200) < 104;
      for (int k = 0; k < 3 && !doorway; ++k) {
        cells[static_cast<size_t>(t) * side + wall + k] = OccupancyGrid::kOccupied;
        cells[static_cast<size_t>(wall + k) * side + t] = OccupancyGrid::kOccupied;
      }
    }
  }
  w.map = grid;
  w.truth = grid;
  w.start = Pose2D{2.0, 2.0, 0};
  w.objects.clear();
  return w;
}

// One world per side for the whole process: the planner's cache is keyed by the map's cell
// storage, so the warm case needs the same map on every pass.
const World& bigWorld(int side) {
  static std::map<int, World> worlds;
  auto found = worlds.find(side);
  if (found == worlds.end()) {
    found = worlds.emplace(side, generateWorld(side)).first;
  }
  return found->second;
}

/// slam, then 198 instructions of driving, turning and goto inside the first room, then one
/// goto across the map to the middle of the far corner's room: 200 instructions.
std::string program(int side) {
  std::string text = "slam;\n";
  for (int i = 0; i < 66; ++i) {
    const double x = 2.0 + (i % 7);
    const double y = 2.0 + (i / 7 % 7);
    text += "goto " + std::to_string(x) + ", " + std::to_string(y) + ", 0;\n";
    text += "turnleft 90;\n";
    text += "turnright 90;\n";
  }
  // (95, 95) on the 100 m map; the last wall is at the last multiple of 10 m inside the map.
  const int lastWall = (side - 1) / 200 * 200;
  const std::string far = std::to_string((lastWall + side) / 2 * 0.05);
  text += "goto " + far + ", " + far + ", 0;\n";
  return text;
}

void BM_Verify200Instructions(benchmark::State& state, bool warm) {
  const int side = static_cast<int>(state.range(0));
  const World& world = bigWorld(side);
  const Compilation compilation(SourceText("bench.rcl", program(side)));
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
      // Leaving at once: another PauseTiming after the error aborts the whole binary.
      state.SkipWithError("the program did not verify completely");
      break;
    }
    benchmark::DoNotOptimize(r.verified.size());
  }
}
BENCHMARK_CAPTURE(BM_Verify200Instructions, warm, true)
    ->Arg(500)
    ->Arg(2000)
    ->Arg(4000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Verify200Instructions, cold, false)
    ->Arg(500)
    ->Arg(2000)
    ->Arg(4000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

} // namespace
