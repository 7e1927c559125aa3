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

TEST(Clearance, RegionsSplitAtAWallAndJoinThroughAGap) {
  OccupancyGrid map = room(3, 1, 0.1);
  fill(map, 1.5, 0, 1.6, 1, OccupancyGrid::kOccupied);
  const auto c = motion::computeClearance(map, Belief::Pessimistic, 3);
  const auto split = motion::labelRegions(c, 0.4, true);
  const auto left = split.label[map.index({5, 5})];
  const auto right = split.label[map.index({25, 5})];
  EXPECT_GE(left, 0);
  EXPECT_GE(right, 0);
  EXPECT_NE(left, right);
  map.set({15, 5}, OccupancyGrid::kFree); // a one-cell gap: 0.5 cells from its sides
  const auto joined =
      motion::labelRegions(motion::computeClearance(map, Belief::Pessimistic, 3), 0.4, true);
  EXPECT_EQ(joined.label[map.index({5, 5})], joined.label[map.index({25, 5})]);
  // Too narrow for a disk of 1 cell radius.
  const auto wide =
      motion::labelRegions(motion::computeClearance(map, Belief::Pessimistic, 3), 1.0, true);
  EXPECT_NE(wide.label[map.index({5, 5})], wide.label[map.index({25, 5})]);
}

} // namespace
} // namespace rcl::verifier::test
