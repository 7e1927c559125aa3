// The map layer: runs merge into rectangles, big or noisy maps are downsampled to stay within
// the rectangle budget, and obstacles never vanish from the picture.
#include "picture/map_layer.h"
#include "picture/svg_text.h"

#include <gtest/gtest.h>
#include <iostream>
#include <random>
#include <sstream>
#include <vector>

namespace rcl::verifier {
namespace {

size_t countRects(const std::string& path) {
  return std::count(path.begin(), path.end(), 'M');
}

TEST(MapLayer, MergesAnUniformMapIntoOneRectangle) {
  const OccupancyGrid map(50, 40, 0.05, {}, OccupancyGrid::kFree);
  const MapLayer layer = buildMapLayer(map, 1000);
  EXPECT_EQ(layer.block, 1);
  EXPECT_EQ(layer.rects, 1u);
  EXPECT_EQ(layer.freePath, "M0 0h50v40h-50z");
  EXPECT_TRUE(layer.occupiedPath.empty());
}

TEST(MapLayer, KeepsUnknownAsBackgroundAndWallsAsRuns) {
  OccupancyGrid map(10, 10, 0.1, {}, OccupancyGrid::kUnknown);
  for (int y = 0; y < 10; ++y) {
    map.set({4, y}, OccupancyGrid::kOccupied); // a wall: one rectangle
    map.set({0, y}, OccupancyGrid::kFree);     // a free column: one rectangle
  }
  const MapLayer layer = buildMapLayer(map, 1000);
  EXPECT_EQ(layer.occupiedPath, "M4 0h1v10h-1z");
  EXPECT_EQ(layer.freePath, "M0 0h1v10h-1z");
  EXPECT_EQ(layer.rects, 2u);
}

TEST(MapLayer, ScaleModeValuesCountAsUnknownLikeTheMotionChecks) {
  OccupancyGrid map(4, 1, 0.1, {}, OccupancyGrid::kFree);
  map.set({1, 0}, 50);
  const MapLayer layer = buildMapLayer(map, 1000);
  EXPECT_EQ(layer.freePath, "M0 0h1v1h-1zM2 0h2v1h-2z");
}

TEST(MapLayer, DownsamplesNoiseToTheBudgetAndKeepsEveryObstacle) {
  OccupancyGrid map(2000, 2000, 0.05, {}, OccupancyGrid::kFree);
  std::mt19937 random(7);
  auto cells = map.mutableCells();
  for (auto& c : cells) {
    const auto r = random() % 100;
    c = r < 10 ? OccupancyGrid::kOccupied : r < 30 ? OccupancyGrid::kUnknown : OccupancyGrid::kFree;
  }
  const MapLayer layer = buildMapLayer(map, 60000);
  EXPECT_GT(layer.block, 1);
  EXPECT_LE(layer.rects, 60000u);
  EXPECT_EQ(layer.rects, countRects(layer.freePath) + countRects(layer.occupiedPath));
  EXPECT_LT(layer.freePath.size() + layer.occupiedPath.size(), 3u << 20);
  std::cout << "2000x2000 noise: blocks of " << layer.block << ", " << layer.rects
            << " rectangles, " << layer.freePath.size() + layer.occupiedPath.size() << " bytes\n";
  // Every occupied cell lies under a drawn obstacle rectangle, however coarse the blocks.
  std::vector<bool> covered(map.size(), false);
  std::istringstream in(layer.occupiedPath);
  char m, h, v, h2, z;
  int x, y, w, hh, back;
  while (in >> m >> x >> y >> h >> w >> v >> hh >> h2 >> back >> z) {
    ASSERT_EQ(back, -w);
    for (int j = y; j < y + hh; ++j) {
      for (int i = x; i < x + w; ++i) {
        covered[static_cast<size_t>(j) * map.width() + i] = true;
      }
    }
  }
  size_t uncovered = 0;
  for (size_t i = 0; i < map.size(); ++i) {
    uncovered += map.cells()[i] == OccupancyGrid::kOccupied && !covered[i];
  }
  EXPECT_EQ(uncovered, 0u);
}

TEST(MapLayer, ClipsTheLastBlockAtTheMapEdge) {
  OccupancyGrid map(5, 3, 0.1, {}, OccupancyGrid::kOccupied);
  // A budget of 0 forces downsampling until one block covers the map.
  const MapLayer layer = buildMapLayer(map, 0);
  EXPECT_EQ(layer.block, 8);
  EXPECT_EQ(layer.occupiedPath, "M0 0h5v3h-5z");
}

TEST(SvgText, NumbersAreShortAndNeverNegativeZero) {
  EXPECT_EQ(svg::number(1.0), "1");
  EXPECT_EQ(svg::number(1.254), "1.25");
  EXPECT_EQ(svg::number(-0.001), "0");
  EXPECT_EQ(svg::number(std::nan("")), "0");
}

TEST(SvgText, EscapesMarkupAndReplacesBytesXmlForbids) {
  EXPECT_EQ(svg::escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
  EXPECT_EQ(svg::escape(std::string("x\x01y\xffz")), "x\xEF\xBF\xBDy\xEF\xBF\xBDz");
  EXPECT_EQ(svg::escape("caf\xC3\xA9"), "caf\xC3\xA9");
}

} // namespace
} // namespace rcl::verifier
