#include "world/occupancy_grid.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <stdexcept>

namespace rcl::verifier {
namespace {

TEST(OccupancyGrid, StoresRowMajorFromTheLowerLeft) {
  std::vector<std::int8_t> cells = {0, 1, 2, 10, 11, 12}; // rows y=0 then y=1
  const OccupancyGrid grid(3, 2, 0.1, {}, cells);
  EXPECT_EQ(grid.width(), 3);
  EXPECT_EQ(grid.height(), 2);
  EXPECT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid.at({2, 0}), 2);
  EXPECT_EQ(grid.at({0, 1}), 10);
  EXPECT_EQ(grid.index({1, 1}), 4u);
  EXPECT_EQ(grid.cellAt(5), (Cell{2, 1}));
  EXPECT_EQ((grid[Cell{1, 1}]), 11);
}

TEST(OccupancyGrid, BoundsChecks) {
  OccupancyGrid grid(4, 3, 0.5, {}, OccupancyGrid::kFree);
  EXPECT_TRUE(grid.contains({0, 0}));
  EXPECT_TRUE(grid.contains({3, 2}));
  EXPECT_FALSE(grid.contains({4, 0}));
  EXPECT_FALSE(grid.contains({0, 3}));
  EXPECT_FALSE(grid.contains({-1, 0}));
  EXPECT_THROW((void)grid.at({4, 0}), std::out_of_range);
  EXPECT_THROW(grid.set({0, -1}, 100), std::out_of_range);
  EXPECT_THROW(OccupancyGrid(2, 2, 0.0, {}), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid(-1, 2, 0.1, {}), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid(2, 2, 0.1, {}, std::vector<std::int8_t>(3)), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid(2, 2, 0.1, {NAN, 0, 0}), std::invalid_argument);
}

TEST(OccupancyGrid, WorldToCellWithoutYaw) {
  const OccupancyGrid grid(10, 5, 0.5, {-1.0, 2.0, 0.0});
  EXPECT_EQ(grid.worldToCell({-1.0, 2.0}), (Cell{0, 0}));
  EXPECT_EQ(grid.worldToCell({-0.51, 2.49}), (Cell{0, 0}));
  EXPECT_EQ(grid.worldToCell({-0.5, 2.5}), (Cell{1, 1}));
  EXPECT_EQ(grid.worldToCell({3.99, 4.49}), (Cell{9, 4}));
  EXPECT_FALSE(grid.worldToCell({4.0, 3.0}));   // right edge is outside
  EXPECT_FALSE(grid.worldToCell({-1.01, 3.0})); // left of the origin
  EXPECT_FALSE(grid.worldToCell({0.0, 1.99}));  // below
  EXPECT_FALSE(grid.worldToCell({1e300, 0.0})); // far away: no int overflow
  EXPECT_FALSE(grid.worldToCell({NAN, 3.0}));
  EXPECT_EQ(grid.worldToCellUnbounded({-1.2, 1.9}), (Cell{-1, -1}));
  const Point2 centre = grid.cellCenter({2, 3});
  EXPECT_DOUBLE_EQ(centre.x, 0.25);
  EXPECT_DOUBLE_EQ(centre.y, 3.75);
}

TEST(OccupancyGrid, OriginYawRotatesTheGrid) {
  // Rotated by +90 degrees: the grid's x axis points along the map's +y.
  const OccupancyGrid grid(4, 2, 1.0, {10.0, 0.0, std::numbers::pi / 2});
  const Point2 centre = grid.cellCenter({0, 0});
  EXPECT_NEAR(centre.x, 9.5, 1e-12);
  EXPECT_NEAR(centre.y, 0.5, 1e-12);
  EXPECT_EQ(grid.worldToCell({9.5, 3.5}), (Cell{3, 0}));
  EXPECT_EQ(grid.worldToCell({8.5, 0.5}), (Cell{0, 1}));
  EXPECT_FALSE(grid.worldToCell({10.5, 0.5})); // on the far side of the rotated x axis
}

TEST(OccupancyGrid, WorldCellRoundTripWithYaw) {
  const OccupancyGrid grid(50, 40, 0.05, {1.5, -2.0, 0.7});
  for (int y = 0; y < grid.height(); y += 3) {
    for (int x = 0; x < grid.width(); x += 7) {
      const Point2 world = grid.cellCenter({x, y});
      EXPECT_EQ(grid.worldToCell(world), (Cell{x, y}));
      const Point2 back = grid.worldToGrid(world);
      EXPECT_NEAR(back.x, x + 0.5, 1e-9);
      EXPECT_NEAR(back.y, y + 0.5, 1e-9);
    }
  }
  const Point2 p{2.0, -1.0};
  const Point2 round = grid.gridToWorld(grid.worldToGrid(p));
  EXPECT_NEAR(round.x, p.x, 1e-12);
  EXPECT_NEAR(round.y, p.y, 1e-12);
}

TEST(OccupancyGrid, CopiesShareCellsUntilWritten) {
  OccupancyGrid original(100, 100, 0.05, {}, OccupancyGrid::kUnknown);
  OccupancyGrid copy = original;
  EXPECT_TRUE(copy.sharesCellsWith(original));
  EXPECT_EQ(copy.cells().data(), original.cells().data());

  copy.set({5, 5}, OccupancyGrid::kFree);
  EXPECT_FALSE(copy.sharesCellsWith(original));
  EXPECT_EQ(copy.at({5, 5}), OccupancyGrid::kFree);
  EXPECT_EQ(original.at({5, 5}), OccupancyGrid::kUnknown);

  // A grid nobody else shares is written in place.
  const std::int8_t* before = copy.cells().data();
  copy.set({6, 6}, OccupancyGrid::kOccupied);
  EXPECT_EQ(copy.cells().data(), before);

  OccupancyGrid bulk = original;
  auto cells = bulk.mutableCells();
  std::fill(cells.begin(), cells.end(), OccupancyGrid::kFree);
  EXPECT_EQ(bulk.countCells().free, 10000u);
  EXPECT_EQ(original.countCells().unknown, 10000u);
}

TEST(OccupancyGrid, CountsCells) {
  const OccupancyGrid grid(5, 1, 1.0, {}, std::vector<std::int8_t>{0, 100, -1, 50, 0});
  const CellCounts counts = grid.countCells();
  EXPECT_EQ(counts.free, 2u);
  EXPECT_EQ(counts.occupied, 1u);
  EXPECT_EQ(counts.unknown, 1u);
  EXPECT_EQ(counts.other, 1u);
  EXPECT_TRUE(OccupancyGrid().empty());
  EXPECT_TRUE(OccupancyGrid().cells().empty());
}

} // namespace
} // namespace rcl::verifier
