// goto across a 2000 x 2000-cell map (100 m x 100 m at 0.05 m): the verdict with a warm cache
// (the floor: under 50 ms) and cold (the clearance fields and regions built first), plus the
// sweeps. The map is generated from a fixed seed: rooms of walls with doorways, scattered
// furniture boxes, and an unknown band, so the search meets realistic clutter.
#include "motion/clearance.h"
#include "motion/map_cache.h"
#include "motion/planner.h"
#include "motion/sweep.h"

#include <benchmark/benchmark.h>
#include <random>

namespace {

using rcl::verifier::Circle2D;
using rcl::verifier::ConvexPolygon2D;
using rcl::verifier::Footprint;
using rcl::verifier::OccupancyGrid;
using rcl::verifier::Pose2D;

constexpr int kSide = 2000;
constexpr double kResolution = 0.05;

// Walls every 10 m with 1.2 m doorways, 600 boxes of 0.3..1.5 m, an unknown stripe.
const OccupancyGrid& bigMap() {
  static const OccupancyGrid map = [] {
    OccupancyGrid grid(kSide, kSide, kResolution, {0, 0, 0}, OccupancyGrid::kFree);
    auto cells = grid.mutableCells();
    const auto put = [&](int x, int y, std::int8_t v) {
      if (x >= 0 && y >= 0 && x < kSide && y < kSide) {
        cells[static_cast<std::size_t>(y) * kSide + x] = v;
      }
    };
    std::mt19937 rng(20261214);
    for (int wall = 200; wall < kSide; wall += 200) {
      for (int t = 0; t < kSide; ++t) {
        const bool doorway = (t % 200) >= 80 && (t % 200) < 104; // 1.2 m
        for (int k = 0; k < 3; ++k) {
          if (!doorway) {
            put(wall + k, t, OccupancyGrid::kOccupied);
            put(t, wall + k, OccupancyGrid::kOccupied);
          }
        }
      }
    }
    std::uniform_int_distribution<int> where(0, kSide - 1);
    std::uniform_int_distribution<int> size(6, 30);
    for (int box = 0; box < 600; ++box) {
      const int x0 = where(rng);
      const int y0 = where(rng);
      const int w = size(rng);
      const int h = size(rng);
      for (int y = y0; y < y0 + h; ++y) {
        for (int x = x0; x < x0 + w; ++x) {
          put(x, y, OccupancyGrid::kOccupied);
        }
      }
    }
    for (int y = 1500; y < 1560; ++y) {
      for (int x = 0; x < 600; ++x) {
        put(x, y, OccupancyGrid::kUnknown);
      }
    }
    // Keep the start and goal corners clear.
    for (int y = 0; y < 60; ++y) {
      for (int x = 0; x < 60; ++x) {
        put(x + 10, y + 10, OccupancyGrid::kFree);
        put(kSide - 70 + x, kSide - 70 + y, OccupancyGrid::kFree);
      }
    }
    return grid;
  }();
  return map;
}

// The example robot's padded footprint: 0.55 x 0.45 m.
Footprint robot() {
  ConvexPolygon2D box{{{-0.275, -0.225}, {0.275, -0.225}, {0.275, 0.225}, {-0.275, 0.225}}};
  return Footprint({}, {box});
}

const Pose2D kStart{2.0, 2.0, 0.0};
const Pose2D kGoal{98.0, 98.0, 1.0};

void BM_GotoWarm(benchmark::State& state) {
  const Footprint footprint = robot();
  auto result = rcl::verifier::planPath(bigMap(), footprint, kStart, kGoal); // warms the cache
  if (result.verdict != rcl::verifier::PlanResult::Verdict::Reachable) {
    state.SkipWithError("the benchmark goal should be reachable");
    return;
  }
  for (auto _ : state) {
    result = rcl::verifier::planPath(bigMap(), footprint, kStart, kGoal);
    benchmark::DoNotOptimize(result.path.data());
  }
  state.counters["path_poses"] = static_cast<double>(result.path.size());
}
BENCHMARK(BM_GotoWarm)->Unit(benchmark::kMillisecond);

// The first goto on a new map version, in a verifier that has planned before (the closed
// loop: every round brings a new SLAM map): the clearance fields and regions are built, then
// the search runs. The warm-up call outside the loop allocates the search's per-thread scratch
// once, as a running verifier already has.
void BM_GotoCold(benchmark::State& state) {
  const Footprint footprint = robot();
  benchmark::DoNotOptimize(rcl::verifier::planPath(bigMap(), footprint, kStart, kGoal));
  for (auto _ : state) {
    rcl::verifier::motion::clearMapCache();
    auto result = rcl::verifier::planPath(bigMap(), footprint, kStart, kGoal);
    benchmark::DoNotOptimize(result.path.data());
  }
}
BENCHMARK(BM_GotoCold)->Unit(benchmark::kMillisecond)->Iterations(10);

// The parts of the cold cost: the distance transform alone, and the whole per-map entry
// (transform, passable cells, both region labellings).
void BM_ClearanceTransform(benchmark::State& state) {
  for (auto _ : state) {
    auto c = rcl::verifier::motion::computeClearance(bigMap(),
                                                     rcl::verifier::motion::Belief::Pessimistic, 9);
    benchmark::DoNotOptimize(c.value.data());
  }
}
BENCHMARK(BM_ClearanceTransform)->Unit(benchmark::kMillisecond);

void BM_MapFields(benchmark::State& state) {
  for (auto _ : state) {
    rcl::verifier::motion::clearMapCache();
    auto fields = rcl::verifier::motion::mapFields(bigMap(), 0.355, 0.225);
    benchmark::DoNotOptimize(fields.get());
  }
}
BENCHMARK(BM_MapFields)->Unit(benchmark::kMillisecond);

// A goal walled in on the known map: the warm Unreachable verdict (regions, then the scan for
// the nearest reachable pose, then the optimistic side).
const OccupancyGrid& walledMap() {
  static const OccupancyGrid walled = [] {
    OccupancyGrid grid = bigMap();
    for (int t = 1800; t <= 1900; ++t) {
      for (int k = 0; k < 3; ++k) {
        grid.set({t, 1800 + k}, OccupancyGrid::kOccupied);
        grid.set({t, 1898 + k}, OccupancyGrid::kOccupied);
        grid.set({1800 + k, t}, OccupancyGrid::kOccupied);
        grid.set({1898 + k, t}, OccupancyGrid::kOccupied);
      }
    }
    for (int y = 1803; y < 1898; ++y) {
      for (int x = 1803; x < 1898; ++x) {
        grid.set({x, y}, OccupancyGrid::kFree);
      }
    }
    return grid;
  }();
  return walled;
}

const Pose2D kWalledGoal{92.5, 92.5, 0};

void BM_GotoUnreachableWarm(benchmark::State& state) {
  const Footprint footprint = robot();
  const OccupancyGrid& walled = walledMap();
  const Pose2D goal = kWalledGoal;
  auto result = rcl::verifier::planPath(walled, footprint, kStart, goal);
  if (result.verdict != rcl::verifier::PlanResult::Verdict::Unreachable) {
    state.SkipWithError("the walled-in goal should be unreachable");
    return;
  }
  for (auto _ : state) {
    result = rcl::verifier::planPath(walled, footprint, kStart, goal);
    benchmark::DoNotOptimize(result.nearestReachable);
  }
}
BENCHMARK(BM_GotoUnreachableWarm)->Unit(benchmark::kMillisecond);

// The same verdict on a new map version: both sides' fields (known, and unknown as free, to
// rule out exploring) are built first.
void BM_GotoUnreachableCold(benchmark::State& state) {
  const Footprint footprint = robot();
  benchmark::DoNotOptimize(rcl::verifier::planPath(walledMap(), footprint, kStart, kWalledGoal));
  for (auto _ : state) {
    rcl::verifier::motion::clearMapCache();
    auto result = rcl::verifier::planPath(walledMap(), footprint, kStart, kWalledGoal);
    benchmark::DoNotOptimize(result.nearestReachable);
  }
}
BENCHMARK(BM_GotoUnreachableCold)->Unit(benchmark::kMillisecond)->Iterations(10);

void BM_SweepStraight10m(benchmark::State& state) {
  const Footprint footprint = robot();
  for (auto _ : state) {
    auto r = rcl::verifier::sweepStraight(bigMap(), footprint, {1.0, 1.5, 0.0}, 10.0);
    benchmark::DoNotOptimize(r.safeAmount);
  }
}
BENCHMARK(BM_SweepStraight10m)->Unit(benchmark::kMicrosecond);

void BM_SweepFullTurn(benchmark::State& state) {
  const Footprint footprint = robot();
  for (auto _ : state) {
    auto r = rcl::verifier::sweepRotation(bigMap(), footprint, {2.0, 2.0, 0.0}, 6.283);
    benchmark::DoNotOptimize(r.safeAmount);
  }
}
BENCHMARK(BM_SweepFullTurn)->Unit(benchmark::kMicrosecond);

} // namespace
