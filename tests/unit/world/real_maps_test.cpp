// The three real ROS maps (Nav2's depot, tb3_sandbox and warehouse). Expected cells come from a
// separate, minimal PGM reader here, so the loader is checked against an independent decoding.

#include "test_support.h"
#include "world/map_loader.h"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <map>

namespace rcl::verifier::test {
namespace {

struct RawPgm {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> pixels; // top row first
};

// Only what these files use: P5, 8-bit, comments between header tokens.
RawPgm readRawPgm(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t at = 2;
  std::vector<long> numbers;
  while (numbers.size() < 3) {
    if (bytes[at] == '#') {
      at = bytes.find('\n', at);
    } else if (std::isspace(static_cast<unsigned char>(bytes[at]))) {
      ++at;
    } else {
      std::size_t used = 0;
      numbers.push_back(std::stol(bytes.substr(at, 12), &used));
      at += used;
    }
  }
  ++at; // the single whitespace after maxval
  RawPgm pgm{static_cast<int>(numbers[0]), static_cast<int>(numbers[1]), {}};
  pgm.pixels.assign(bytes.begin() + static_cast<long>(at), bytes.end());
  return pgm;
}

std::int8_t expectedCell(unsigned char pixel, double occupied, double free) {
  const double p = (255.0 - pixel) / 255.0;
  return p > occupied ? 100 : p < free ? 0 : -1;
}

void checkAgainstRawPixels(const OccupancyGrid& grid, const RawPgm& raw, double occupied,
                           double free) {
  ASSERT_EQ(raw.pixels.size(), static_cast<std::size_t>(raw.width) * raw.height);
  CellCounts expected;
  int mismatches = 0;
  for (int row = 0; row < raw.height; ++row) {
    for (int col = 0; col < raw.width; ++col) {
      const std::int8_t want =
          expectedCell(raw.pixels[static_cast<std::size_t>(row) * raw.width + col], occupied, free);
      (want == 0 ? expected.free : want == 100 ? expected.occupied : expected.unknown)++;
      if (grid.at({col, raw.height - 1 - row}) != want && ++mismatches < 5) {
        ADD_FAILURE() << "pixel (" << col << ", " << row << ")";
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  const CellCounts counts = grid.countCells();
  EXPECT_EQ(counts.free, expected.free);
  EXPECT_EQ(counts.occupied, expected.occupied);
  EXPECT_EQ(counts.unknown, expected.unknown);
  EXPECT_EQ(counts.other, 0u);
}

TEST(RealMaps, Depot) {
  const OccupancyGrid grid = loadMap(realMap("depot.yaml"));
  EXPECT_EQ(grid.width(), 604);
  EXPECT_EQ(grid.height(), 307);
  EXPECT_DOUBLE_EQ(grid.resolution(), 0.05);
  EXPECT_DOUBLE_EQ(grid.origin().x, 0.0);
  EXPECT_DOUBLE_EQ(grid.origin().y, 0.0);
  EXPECT_DOUBLE_EQ(grid.origin().yaw, 0.0);
  // The file holds 254 (170587 pixels), 0 (5947) and 205 (8894). With depot's free_thresh of
  // 0.25, 205-grey (p = 0.196) is below the free threshold: it reads as free, not unknown.
  EXPECT_EQ(grid.at({157, 306}), OccupancyGrid::kOccupied); // first black pixel of the top row
  EXPECT_EQ(grid.at({226, 306}), OccupancyGrid::kFree);
  EXPECT_EQ(grid.at({0, 306}), OccupancyGrid::kFree); // a 205 pixel
  const CellCounts counts = grid.countCells();
  EXPECT_EQ(counts.free, 170587u + 8894u);
  EXPECT_EQ(counts.occupied, 5947u);
  EXPECT_EQ(counts.unknown, 0u);
  checkAgainstRawPixels(grid, readRawPgm(realMap("depot.pgm")), 0.65, 0.25);
}

TEST(RealMaps, Tb3SandboxWithHeaderComment) {
  const MapMetadata metadata = loadMapMetadata(realMap("tb3_sandbox.yaml"));
  EXPECT_EQ(metadata.mode, MapMode::Trinary); // no mode field: the default
  EXPECT_DOUBLE_EQ(metadata.freeThresh, 0.196);
  const OccupancyGrid grid = loadMapImage(metadata);
  EXPECT_EQ(grid.width(), 384);
  EXPECT_EQ(grid.height(), 384);
  EXPECT_DOUBLE_EQ(grid.origin().x, -10.0);
  EXPECT_DOUBLE_EQ(grid.origin().y, -10.0);
  // The map frame's origin is the centre of the 384 x 384 cell square (10 m / 0.05 m = 200).
  EXPECT_EQ(grid.worldToCell({0.0, 0.0}), (Cell{200, 200}));
  EXPECT_EQ(grid.at({178, 383 - 132}), OccupancyGrid::kOccupied);
  EXPECT_EQ(grid.at({180, 383 - 133}), OccupancyGrid::kFree);
  checkAgainstRawPixels(grid, readRawPgm(realMap("tb3_sandbox.pgm")), 0.65, 0.196);
}

TEST(RealMaps, WarehouseFromGimp) {
  const OccupancyGrid grid = loadMap(realMap("warehouse.yaml"));
  EXPECT_EQ(grid.width(), 1006);
  EXPECT_EQ(grid.height(), 1674);
  EXPECT_DOUBLE_EQ(grid.resolution(), 0.03);
  EXPECT_DOUBLE_EQ(grid.origin().x, -15.1);
  EXPECT_DOUBLE_EQ(grid.origin().y, -25.0);
  // GIMP wrote pure white (255) as well as 254: both are free.
  const RawPgm raw = readRawPgm(realMap("warehouse.pgm"));
  std::map<int, std::size_t> histogram;
  for (const unsigned char pixel : raw.pixels) {
    ++histogram[pixel];
  }
  EXPECT_GT(histogram[255], 0u);
  const CellCounts counts = grid.countCells();
  EXPECT_EQ(counts.free, histogram[254] + histogram[255]);
  EXPECT_EQ(counts.occupied, histogram[0]);
  EXPECT_EQ(counts.unknown, histogram[205]);
  checkAgainstRawPixels(grid, raw, 0.65, 0.1);
  // A cell centre maps back to its cell through the origin.
  const Point2 centre = grid.cellCenter({503, 837});
  EXPECT_NEAR(centre.x, -15.1 + 503.5 * 0.03, 1e-9);
  EXPECT_NEAR(centre.y, -25.0 + 837.5 * 0.03, 1e-9);
  EXPECT_EQ(grid.worldToCell(centre), (Cell{503, 837}));
}

} // namespace
} // namespace rcl::verifier::test
