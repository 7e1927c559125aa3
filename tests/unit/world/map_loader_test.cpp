// The map YAML, PGM decoding (P5, P2, 16-bit, comments), the pixel rule in all three modes, and
// every map error: wrong fields, bad thresholds, truncated or oversized images.

#include "test_support.h"
#include "world/map_loader.h"
#include "world/pixel_to_cell.h"

#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>

namespace rcl::verifier::test {
namespace {

OccupancyGrid loadPgm(TempDir& dir, const std::string& image, const std::string& extra = "") {
  dir.write("map.pgm", image);
  return loadMap(dir.write("map.yaml", mapYaml("map.pgm", extra)));
}

LoadError mapError(const std::string& yaml) {
  TempDir dir;
  dir.write("map.pgm", pgm(1, 1, {254}));
  return expectLoadError([&] { loadMap(dir.write("map.yaml", yaml)); });
}

TEST(MapYaml, ReadsEveryField) {
  TempDir dir;
  dir.write("img/house.pgm", pgm(1, 1, {0}));
  const fs::path yaml = dir.write("house.yaml", "image: img/house.pgm\nresolution: 0.025\n"
                                                "origin: [-3.5, 2, 0.25]\nnegate: true\n"
                                                "occupied_thresh: 0.7\nfree_thresh: 0.2\n"
                                                "mode: scale\nextra_tool_field: ignored\n");
  const MapMetadata map = loadMapMetadata(yaml);
  EXPECT_EQ(map.image, dir / "img/house.pgm");
  EXPECT_DOUBLE_EQ(map.resolution, 0.025);
  EXPECT_DOUBLE_EQ(map.origin.x, -3.5);
  EXPECT_DOUBLE_EQ(map.origin.y, 2.0);
  EXPECT_DOUBLE_EQ(map.origin.yaw, 0.25);
  EXPECT_TRUE(map.negate);
  EXPECT_DOUBLE_EQ(map.occupiedThresh, 0.7);
  EXPECT_DOUBLE_EQ(map.freeThresh, 0.2);
  EXPECT_EQ(map.mode, MapMode::Scale);
}

TEST(MapYaml, DefaultsAndNegateForms) {
  TempDir dir;
  dir.write("m.pgm", pgm(1, 1, {0}));
  const MapMetadata plain = loadMapMetadata(dir.write("a.yaml", mapYaml("m.pgm")));
  EXPECT_FALSE(plain.negate);
  EXPECT_EQ(plain.mode, MapMode::Trinary);
  EXPECT_TRUE(loadMapMetadata(dir.write("b.yaml", mapYaml("m.pgm", "negate: 1\n"))).negate);
  EXPECT_FALSE(loadMapMetadata(dir.write("c.yaml", mapYaml("m.pgm", "negate: 0\n"))).negate);
  EXPECT_FALSE(loadMapMetadata(dir.write("d.yaml", mapYaml("m.pgm", "negate: false\n"))).negate);
  const LoadError error = expectLoadError(
      [&] { loadMapMetadata(dir.write("e.yaml", mapYaml("m.pgm", "negate: 2\n"))); });
  EXPECT_EQ(error.field(), "negate");
  EXPECT_EQ(error.problem(), "expected true, false, 0 or 1, got '2'");
}

TEST(MapYaml, ResolutionMustBeAPositiveNumber) {
  const std::string rest = "origin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  LoadError error = mapError("image: map.pgm\nresolution: abc\n" + rest);
  EXPECT_EQ(error.field(), "resolution");
  EXPECT_EQ(error.problem(), "expected a positive number, got 'abc'");
  EXPECT_EQ(error.line(), 2);
  EXPECT_NE(std::string(error.what())
                .find("map.yaml: field 'resolution': expected a positive "
                      "number, got 'abc'"),
            std::string::npos);
  EXPECT_EQ(mapError("image: map.pgm\nresolution: 0\n" + rest).problem(),
            "expected a positive number, got 0");
  EXPECT_EQ(mapError("image: map.pgm\nresolution: -0.05\n" + rest).problem(),
            "expected a positive number, got -0.05");
  EXPECT_EQ(mapError("image: map.pgm\nresolution: [1]\n" + rest).problem(),
            "expected a positive number, got a list of 1");
  EXPECT_EQ(mapError("image: map.pgm\nresolution: .nan\n" + rest).problem(),
            "expected a positive number, got '.nan'");
}

TEST(MapYaml, RequiredFieldsMustBeThere) {
  for (const std::string field :
       {"image", "resolution", "origin", "occupied_thresh", "free_thresh"}) {
    std::string yaml;
    const std::string full = mapYaml("map.pgm");
    std::size_t start = 0;
    while (start < full.size()) { // drop the line of `field`
      const std::size_t end = full.find('\n', start);
      const std::string line = full.substr(start, end - start + 1);
      if (line.rfind(field + ":", 0) != 0) {
        yaml += line;
      }
      start = end + 1;
    }
    const LoadError error = mapError(yaml);
    EXPECT_EQ(error.field(), field);
    EXPECT_EQ(error.problem(), "required field is missing");
  }
  EXPECT_EQ(mapError("image:\n" + mapYaml("x").substr(mapYaml("x").find('\n') + 1)).problem(),
            "required field has no value");
}

TEST(MapYaml, OriginMustBeThreeNumbers) {
  const std::string head = "image: map.pgm\nresolution: 0.05\noccupied_thresh: 0.65\n"
                           "free_thresh: 0.196\n";
  LoadError error = mapError(head + "origin: [1.0, 2.0]\n");
  EXPECT_EQ(error.field(), "origin");
  EXPECT_EQ(error.problem(), "expected a list of 3 numbers [x, y, yaw], got a list of 2");
  error = mapError(head + "origin: [1.0, 2.0, 0, 4]\n");
  EXPECT_EQ(error.problem(), "expected a list of 3 numbers [x, y, yaw], got a list of 4");
  error = mapError(head + "origin: [1.0, north, 0]\n");
  EXPECT_EQ(error.problem(), "expected a list of 3 numbers [x, y, yaw], but item 2 is 'north'");
  error = mapError(head + "origin: 5\n");
  EXPECT_EQ(error.problem(), "expected a list of 3 numbers [x, y, yaw], got '5'");
}

TEST(MapYaml, ThresholdsMustBeOrderedFractions) {
  const std::string head = "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  LoadError error = mapError(head + "occupied_thresh: 1.5\nfree_thresh: 0.196\n");
  EXPECT_EQ(error.field(), "occupied_thresh");
  EXPECT_EQ(error.problem(), "expected a number between 0 and 1, got 1.5");
  error = mapError(head + "occupied_thresh: 0.65\nfree_thresh: -0.1\n");
  EXPECT_EQ(error.field(), "free_thresh");
  EXPECT_EQ(error.problem(), "expected a number between 0 and 1, got -0.1");
  error = mapError(head + "occupied_thresh: 0.5\nfree_thresh: 0.5\n");
  EXPECT_EQ(error.field(), "free_thresh");
  EXPECT_EQ(error.problem(), "must be less than occupied_thresh (0.5), got 0.5");
  error = mapError(head + "occupied_thresh: 0.3\nfree_thresh: 0.6\n");
  EXPECT_EQ(error.problem(), "must be less than occupied_thresh (0.3), got 0.6");
}

TEST(MapYaml, UnknownModeAndDuplicateField) {
  LoadError error = mapError(mapYaml("map.pgm", "mode: fancy\n"));
  EXPECT_EQ(error.field(), "mode");
  EXPECT_EQ(error.problem(), "unknown mode 'fancy' (expected trinary, scale or raw)");
  error = mapError(mapYaml("map.pgm", "resolution: 0.1\n"));
  EXPECT_EQ(error.field(), "resolution");
  EXPECT_EQ(error.problem(), "given twice");
}

TEST(MapYaml, MissingImageNamesTheYamlField) {
  TempDir dir;
  const fs::path yaml = dir.write("map.yaml", mapYaml("nope.pgm"));
  const LoadError error = expectLoadError([&] { loadMap(yaml); });
  EXPECT_EQ(error.file(), yaml.string());
  EXPECT_EQ(error.field(), "image");
  EXPECT_EQ(error.problem(), "'" + (dir / "nope.pgm").string() + "': file not found");
}

TEST(Pgm, P5RowsAreFlippedSoCellZeroIsLowerLeft) {
  TempDir dir;
  // Top row: occupied, free, unknown. Bottom row: free, free, occupied.
  const OccupancyGrid grid = loadPgm(dir, pgm(3, 2, {0, 254, 205, 254, 254, 0}));
  ASSERT_EQ(grid.width(), 3);
  ASSERT_EQ(grid.height(), 2);
  EXPECT_DOUBLE_EQ(grid.resolution(), 0.5);
  EXPECT_EQ(std::vector<std::int8_t>(grid.cells().begin(), grid.cells().end()),
            (std::vector<std::int8_t>{F, F, O, O, F, U}));
}

TEST(Pgm, P2WithCommentsEverywhere) {
  TempDir dir;
  const std::string image = "P2\n# made by hand\n3 # width\n2\n# maxval next\n255\n"
                            "0 254 205\n# a comment between rows\n254 254 0\n";
  const OccupancyGrid grid = loadPgm(dir, image);
  EXPECT_EQ(std::vector<std::int8_t>(grid.cells().begin(), grid.cells().end()),
            (std::vector<std::int8_t>{F, F, O, O, F, U}));
  const OccupancyGrid same = loadPgm(dir, pgm(3, 2, {0, 254, 205, 254, 254, 0}, false));
  EXPECT_EQ(std::vector<std::int8_t>(same.cells().begin(), same.cells().end()),
            (std::vector<std::int8_t>{F, F, O, O, F, U}));
}

TEST(Pgm, SixteenBitAndSmallMaxval) {
  TempDir dir;
  // 16-bit: 65535 white (free), 0 black (occupied), 52685 = 205/255 of full scale (unknown).
  OccupancyGrid grid = loadPgm(dir, pgm(3, 1, {65535, 0, 52685}, true, 65535));
  EXPECT_EQ(grid.at({0, 0}), F);
  EXPECT_EQ(grid.at({1, 0}), O);
  EXPECT_EQ(grid.at({2, 0}), U);
  // Text 16-bit.
  grid = loadPgm(dir, pgm(3, 1, {65535, 0, 52685}, false, 65535));
  EXPECT_EQ(grid.at({2, 0}), U);
  // maxval 15: 15 is white, 0 black, 12 is 0.8 of full scale (p = 0.2: unknown).
  grid = loadPgm(dir, pgm(3, 1, {15, 0, 12}, true, 15));
  EXPECT_EQ(grid.at({0, 0}), F);
  EXPECT_EQ(grid.at({1, 0}), O);
  EXPECT_EQ(grid.at({2, 0}), U);
}

TEST(Pgm, NegateSwapsBlackAndWhite) {
  TempDir dir;
  const OccupancyGrid grid = loadPgm(dir, pgm(3, 1, {0, 255, 128}), "negate: 1\n");
  EXPECT_EQ(grid.at({0, 0}), F); // black is free when negated
  EXPECT_EQ(grid.at({1, 0}), O);
  EXPECT_EQ(grid.at({2, 0}), U);
}

TEST(Pgm, TrinaryThresholdsAreStrict) {
  TempDir dir;
  // occupied_thresh 0.6 and free_thresh 0.2 at exact pixel values: p = (255 - x) / 255.
  // x = 102 gives p = 0.6 exactly: not > 0.6, so unknown. x = 204 gives p = 0.2: not < 0.2.
  const std::string extra = "occupied_thresh: 0.6\nfree_thresh: 0.2\n";
  dir.write("map.pgm", pgm(4, 1, {102, 101, 204, 205}));
  const fs::path yaml = dir.write("map.yaml", "image: map.pgm\nresolution: 1\n"
                                              "origin: [0, 0, 0]\n" +
                                                  extra);
  const OccupancyGrid grid = loadMap(yaml);
  EXPECT_EQ(grid.at({0, 0}), U);
  EXPECT_EQ(grid.at({1, 0}), O);
  EXPECT_EQ(grid.at({2, 0}), U);
  EXPECT_EQ(grid.at({3, 0}), F);
}

TEST(Pgm, ScaleModeIsLinearBetweenTheThresholds) {
  TempDir dir;
  // free 0.2, occupied 0.6: p = 0.4 is halfway, 1 + 98 * 0.5 = 50.
  dir.write("map.pgm", pgm(4, 1, {153, 0, 255, 204}));
  const fs::path yaml = dir.write(
      "map.yaml", "image: map.pgm\nresolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 0.6\n"
                  "free_thresh: 0.2\nmode: scale\n");
  const OccupancyGrid grid = loadMap(yaml);
  EXPECT_EQ(grid.at({0, 0}), 50);
  EXPECT_EQ(grid.at({1, 0}), O);
  EXPECT_EQ(grid.at({2, 0}), F);
  EXPECT_EQ(grid.at({3, 0}), 1); // p = 0.2 exactly: not free, ratio 0 -> 1
}

TEST(Pgm, RawModeKeepsPixelValues) {
  TempDir dir;
  const OccupancyGrid grid = loadPgm(dir, pgm(4, 1, {0, 42, 100, 200}), "mode: raw\n");
  EXPECT_EQ(grid.at({0, 0}), 0);
  EXPECT_EQ(grid.at({1, 0}), 42);
  EXPECT_EQ(grid.at({2, 0}), 100);
  EXPECT_EQ(grid.at({3, 0}), U); // beyond 100: not an occupancy value
  const OccupancyGrid negated = loadPgm(dir, pgm(2, 1, {255, 213}), "mode: raw\nnegate: true\n");
  EXPECT_EQ(negated.at({0, 0}), 0);
  EXPECT_EQ(negated.at({1, 0}), 42);
}

TEST(Pgm, OriginYawIsKept) {
  TempDir dir;
  dir.write("map.pgm", pgm(2, 2, {254, 254, 0, 254}));
  const fs::path yaml = dir.write("map.yaml", "image: map.pgm\nresolution: 1.0\n"
                                              "origin: [2.0, 1.0, 1.5707963267948966]\n"
                                              "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const OccupancyGrid grid = loadMap(yaml);
  EXPECT_DOUBLE_EQ(grid.origin().yaw, 1.5707963267948966);
  // The occupied pixel is bottom-left: cell (0, 0), centred 0.5 m along the rotated axes.
  const auto cell = grid.worldToCell({1.5, 1.5});
  ASSERT_TRUE(cell);
  EXPECT_EQ(*cell, (Cell{0, 0}));
  EXPECT_EQ(grid.at(*cell), O);
}

TEST(PgmErrors, TruncatedData) {
  TempDir dir;
  std::string image = pgm(4, 4, std::vector<int>(16, 254));
  image.resize(image.size() - 3);
  dir.write("map.pgm", image);
  const LoadError error =
      expectLoadError([&] { loadMap(dir.write("map.yaml", mapYaml("map.pgm"))); });
  EXPECT_EQ(error.file(), (dir / "map.pgm").string());
  EXPECT_EQ(error.problem(), "image data is truncated: the header says 4 x 4 pixels, needing 16 "
                             "bytes of pixels, but 13 follow the header");

  std::string text = pgm(3, 3, std::vector<int>(9, 7), false, 9);
  text = text.substr(0, text.rfind('7'));
  text += "\n\n\n\n\n";
  dir.write("map.pgm", text);
  const LoadError textError =
      expectLoadError([&] { loadMap(dir.write("map.yaml", mapYaml("map.pgm"))); });
  EXPECT_EQ(textError.problem(),
            "image data is truncated: the header says 3 x 3 pixels, but the file ends after 8 of "
            "9 samples");
}

TEST(PgmErrors, HugeHeadersAreRejectedBeforeAllocating) {
  TempDir dir;
  dir.write("map.yaml", mapYaml("map.pgm"));
  // 10^9 pixels claimed by a 20-byte file: over the cell cap.
  dir.write("map.pgm", "P5\n100000 10000\n255\n");
  LoadError error = expectLoadError([&] { loadMap(dir / "map.yaml"); });
  EXPECT_EQ(error.problem(),
            "image is 100000 x 10000 pixels, more than the limit of 100000000 map cells");
  // 10^5 x 10^5.
  dir.write("map.pgm", "P5\n100000 100000\n255\n\x01\x02");
  error = expectLoadError([&] { loadMap(dir / "map.yaml"); });
  EXPECT_EQ(error.problem(),
            "image is 100000 x 100000 pixels, more than the limit of 100000000 map cells");
  // Under the cap but far more than the file holds: rejected by the file size.
  dir.write("map.pgm", "P5\n10000 10000\n255\nxyz");
  error = expectLoadError([&] { loadMap(dir / "map.yaml"); });
  EXPECT_EQ(error.problem(), "image data is truncated: the header says 10000 x 10000 pixels, "
                             "needing 100000000 bytes of pixels, but 3 follow the header");
  // Numbers that overflow 32 bits.
  dir.write("map.pgm", "P5\n99999999999999999999 1\n255\n");
  error = expectLoadError([&] { loadMap(dir / "map.yaml"); });
  EXPECT_EQ(error.problem(), "the image width is too large");
  EXPECT_EQ(error.line(), 2);
}

TEST(PgmErrors, BadHeadersAndSamples) {
  TempDir dir;
  dir.write("map.yaml", mapYaml("map.pgm"));
  const auto problemFor = [&](const std::string& image) {
    dir.write("map.pgm", image);
    return expectLoadError([&] { loadMap(dir / "map.yaml"); });
  };
  EXPECT_EQ(problemFor("P5\nwide 2\n255\n").problem(), "expected the image width, got 'w'");
  EXPECT_EQ(problemFor("P5\n0 2\n255\n").problem(),
            "image is 0 x 2 pixels; a map needs at least one pixel");
  EXPECT_EQ(problemFor("P5\n1 1\n70000\n").problem(),
            "maximum grey value must be 1..65535, got 70000");
  const LoadError sample = problemFor("P2\n2 1\n10\n3\n11\n");
  EXPECT_EQ(sample.problem(), "sample value 11 is larger than the maximum grey value 10");
  EXPECT_EQ(sample.line(), 5);
  EXPECT_EQ(problemFor("P2\n2 1\n10\n3 x5\n").problem(), "expected a sample value, got 'x'");
  EXPECT_EQ(problemFor("P5\n2 1\n10\n\x03\x0b").problem(),
            "pixel (1, 0) has value 11, larger than the maximum grey value 10");
  EXPECT_EQ(problemFor("GIF89a....").problem(),
            "not a PGM (P2, P5) or PNG image (unrecognised file signature)");
  EXPECT_EQ(problemFor("").problem(), "the image file is empty");
}

TEST(PixelToCell, MatchesTheRosRule) {
  MapMetadata map;
  map.occupiedThresh = 0.65;
  map.freeThresh = 0.196;
  // The values map_saver writes.
  EXPECT_EQ(pixelToCell(map, 254, false), F);
  EXPECT_EQ(pixelToCell(map, 0, false), O);
  EXPECT_EQ(pixelToCell(map, 205, false), U);
  map.mode = MapMode::Scale;
  EXPECT_EQ(pixelToCell(map, 205, false),
            static_cast<std::int8_t>(1 + 98 * ((50.0 / 255 - 0.196) / (0.65 - 0.196))));
  EXPECT_EQ(pixelToCell(map, 205, true), U); // transparent in between: unknown
  EXPECT_EQ(pixelToCell(map, 254, true), F); // thresholds come first
  EXPECT_EQ(pixelToCell(map, 0, true), O);
}

} // namespace
} // namespace rcl::verifier::test
