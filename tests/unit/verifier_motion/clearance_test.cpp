// The clearance transform against brute force, and the regions built on it.
#include "motion/clearance.h"
#include "test_maps.h"

#include <gtest/gtest.h>
#include <random>

namespace rcl::verifier::test {
namespace {

using motion::Belief;

// 4 d^2 by brute force: d from the cell centre to the nearest blocked square, the border
// (one cell beyond the grid on every side) included.
std::uint32_t bruteForce(const OccupancyGrid& map, int x, int y, Belief belief) {
  std::int64_t best = std::numeric_limits<std::int64_t>::max();
  for (int by = -1; by <= map.height(); ++by) {
    for (int bx = -1; bx <= map.width(); ++bx) {
      if (!motion::isBlocked(motion::classifyCell(map, {bx, by}), belief)) {
        continue;
      }
      const std::int64_t ax = std::max<std::int64_t>(0, 2 * std::abs(bx - x) - 1);
      const std::int64_t ay = std::max<std::int64_t>(0, 2 * std::abs(by - y) - 1);
      best = std::min(best, ax * ax + ay * ay);
    }
  }
  return static_cast<std::uint32_t>(best);
}

TEST(Clearance, MatchesBruteForceInsideTheWindow) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 5 + trial;
    const int h = 25 - trial / 2;
    OccupancyGrid map(w, h, 0.1, {}, OccupancyGrid::kFree);
    std::uniform_int_distribution<int> value(0, 9);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const int v = value(rng);
        map.set({x, y}, v == 0   ? OccupancyGrid::kOccupied
                        : v == 1 ? OccupancyGrid::kUnknown
                                 : OccupancyGrid::kFree);
      }
    }
    for (const Belief belief : {Belief::Pessimistic, Belief::Optimistic}) {
      const int window = 4;
      const auto c = motion::computeClearance(map, belief, window);
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          const std::uint32_t truth = bruteForce(map, x, y, belief);
          const std::uint32_t got = c.value[map.index({x, y})];
          if (truth < c.cap / 2) { // within the window: exact
            ASSERT_EQ(got, truth) << "cell (" << x << ", " << y << ") trial " << trial;
          } else {
            ASSERT_GE(got, c.cap / 2);
          }
        }
      }
    }
  }
}

// Regions by a per-cell flood fill seeded in row-major order (what the planner used before the
// runs): the same partition, numbered the same way.
std::vector<std::int32_t> floodFill(const motion::Clearance& c, double radius, bool eight) {
  std::vector<std::int32_t> label(c.value.size(), -1);
  std::int32_t next = 0;
  for (std::size_t seed = 0; seed < label.size(); ++seed) {
    if (label[seed] != -1 || !c.clear(seed, radius)) {
      continue;
    }
    label[seed] = next;
    std::vector<std::size_t> stack{seed};
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      const int x = static_cast<int>(i % c.width);
      const int y = static_cast<int>(i / c.width);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx;
          const int ny = y + dy;
          if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0) || nx < 0 || ny < 0 ||
              nx >= c.width || ny >= c.height) {
            continue;
          }
          const std::size_t n = static_cast<std::size_t>(ny) * c.width + nx;
          if (label[n] == -1 && c.clear(n, radius)) {
            label[n] = next;
            stack.push_back(n);
          }
        }
      }
    }
    ++next;
  }
  return label;
}

TEST(Clearance, RegionRunsMatchAFloodFillOnRandomMaps) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 60; ++trial) {
    const int w = 3 + trial % 37;
    const int h = 2 + (trial * 7) % 31;
    OccupancyGrid map(w, h, 0.1, {}, OccupancyGrid::kFree);
    std::uniform_int_distribution<int> value(0, 2 + trial % 5);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (value(rng) == 0) {
          map.set({x, y}, OccupancyGrid::kOccupied);
        }
      }
    }
    const auto c = motion::computeClearance(map, Belief::Pessimistic, 4);
    for (const double radius : {0.0, 0.4, 0.5, 1.2, 2.0, 9.0}) {
      for (const bool eight : {false, true}) {
        const auto truth = floodFill(c, radius, eight);
        const auto regions = motion::labelRegions(c, radius, eight);
        std::int32_t most = -1;
        for (std::size_t i = 0; i < truth.size(); ++i) {
          ASSERT_EQ(regions.label(i), truth[i])
              << "cell " << i << " trial " << trial << " radius " << radius << " eight " << eight;
          most = std::max(most, truth[i]);
        }
        EXPECT_EQ(regions.count, most + 1);
      }
    }
  }
}

TEST(Clearance, RegionsSplitAtAWallAndJoinThroughAGap) {
  OccupancyGrid map = room(3, 1, 0.1);
  fill(map, 1.5, 0, 1.6, 1, OccupancyGrid::kOccupied);
  const auto c = motion::computeClearance(map, Belief::Pessimistic, 3);
  const auto split = motion::labelRegions(c, 0.4, true);
  const auto left = split.label(map.index({5, 5}));
  const auto right = split.label(map.index({25, 5}));
  EXPECT_GE(left, 0);
  EXPECT_GE(right, 0);
  EXPECT_NE(left, right);
  map.set({15, 5}, OccupancyGrid::kFree); // a one-cell gap: 0.5 cells from its sides
  const auto joined =
      motion::labelRegions(motion::computeClearance(map, Belief::Pessimistic, 3), 0.4, true);
  EXPECT_EQ(joined.label(map.index({5, 5})), joined.label(map.index({25, 5})));
  // Too narrow for a disk of 1 cell radius.
  const auto wide =
      motion::labelRegions(motion::computeClearance(map, Belief::Pessimistic, 3), 1.0, true);
  EXPECT_NE(wide.label(map.index({5, 5})), wide.label(map.index({25, 5})));
}

} // namespace
} // namespace rcl::verifier::test
