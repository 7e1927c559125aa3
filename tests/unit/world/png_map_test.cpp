// PNG maps through libpng: every colour type, 8 and 16 bits, palettes with transparency,
// interlacing, alpha in each mode, and corrupt files.

#include "test_support.h"
#include "world/map_loader.h"

#include <fstream>
#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

namespace rcl::verifier::test {
namespace {

PngSpec makePng(int width, int height, int colourType, int bitDepth, std::vector<int> samples) {
  PngSpec spec;
  spec.width = width;
  spec.height = height;
  spec.colourType = colourType;
  spec.bitDepth = bitDepth;
  spec.samples = std::move(samples);
  return spec;
}

class PngMap : public ::testing::Test {
protected:
  OccupancyGrid load(const PngSpec& spec, const std::string& extra = "") {
    writePng(dir_ / "map.png", spec);
    return loadMap(dir_.write("map.yaml", mapYaml("map.png", extra)));
  }
  std::vector<std::int8_t> cells(const OccupancyGrid& grid) {
    return {grid.cells().begin(), grid.cells().end()};
  }
  TempDir dir_;
};

TEST_F(PngMap, Grey8WithRowFlip) {
  PngSpec spec = makePng(3, 2, PNG_COLOR_TYPE_GRAY, 8, {0, 254, 205, 254, 254, 0});
  const OccupancyGrid grid = load(spec);
  EXPECT_EQ(cells(grid), (std::vector<std::int8_t>{F, F, O, O, F, U}));
}

TEST_F(PngMap, Grey16) {
  PngSpec spec = makePng(3, 1, PNG_COLOR_TYPE_GRAY, 16, {65535, 0, 52685});
  EXPECT_EQ(cells(load(spec)), (std::vector<std::int8_t>{F, O, U}));
}

TEST_F(PngMap, Grey1Bit) {
  PngSpec spec = makePng(4, 1, PNG_COLOR_TYPE_GRAY, 1, {1, 0, 0, 1});
  EXPECT_EQ(cells(load(spec)), (std::vector<std::int8_t>{F, O, O, F}));
}

TEST_F(PngMap, RgbUsesTheMeanOfTheChannels) {
  // (255, 255, 0): mean 170, p = 0.333: unknown. (255, 0, 0): mean 85, p = 0.667: occupied.
  // (254, 254, 254): free.
  PngSpec spec = makePng(3, 1, PNG_COLOR_TYPE_RGB, 8, {255, 255, 0, 255, 0, 0, 254, 254, 254});
  EXPECT_EQ(cells(load(spec)), (std::vector<std::int8_t>{U, O, F}));
}

TEST_F(PngMap, Rgb16) {
  PngSpec spec = makePng(2, 1, PNG_COLOR_TYPE_RGB, 16, {65535, 65535, 65535, 0, 0, 0});
  EXPECT_EQ(cells(load(spec)), (std::vector<std::int8_t>{F, O}));
}

TEST_F(PngMap, TrinaryAveragesAlphaAsRosDoes) {
  // ROS 1's image_loader averages every channel in trinary mode, alpha included, so an opaque
  // 205 grey (mean 217.5, p = 0.147) reads as free and a transparent white as unknown.
  PngSpec rgba = makePng(6, 1, PNG_COLOR_TYPE_RGB_ALPHA, 8,
                         {254, 254, 254, 255, 0, 0, 0, 255, 205, 205, 205, 255,
                          254, 254, 254, 0,   0, 0, 0, 0,   205, 205, 205, 0});
  EXPECT_EQ(cells(load(rgba)), (std::vector<std::int8_t>{F, O, F, U, O, U}));
  PngSpec greyAlpha = makePng(3, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 8, {254, 0, 0, 0, 205, 255});
  EXPECT_EQ(cells(load(greyAlpha)), (std::vector<std::int8_t>{U, O, F}));
}

TEST_F(PngMap, ScaleModeMakesTransparentInBetweenPixelsUnknown) {
  const std::string scale = "mode: scale\n";
  // Grey 153 with free 0.196 / occupied 0.65: p = 0.4, ratio (0.4 - 0.196) / 0.454.
  const auto expected = static_cast<std::int8_t>(1 + 98 * ((102.0 / 255 - 0.196) / (0.65 - 0.196)));
  PngSpec spec = makePng(4, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 8, {153, 255, 153, 0, 254, 0, 0, 0});
  EXPECT_EQ(cells(load(spec, scale)), (std::vector<std::int8_t>{expected, U, F, O}));
  PngSpec rgba = makePng(2, 1, PNG_COLOR_TYPE_RGB_ALPHA, 16,
                         {39321, 39321, 39321, 65535, 39321, 39321, 39321, 0});
  EXPECT_EQ(cells(load(rgba, scale)), (std::vector<std::int8_t>{expected, U}));
}

TEST_F(PngMap, RawModeReadsTheColourMean) {
  PngSpec spec =
      makePng(3, 1, PNG_COLOR_TYPE_RGB_ALPHA, 8, {10, 20, 30, 0, 100, 100, 100, 255, 0, 0, 0, 7});
  EXPECT_EQ(cells(load(spec, "mode: raw\n")), (std::vector<std::int8_t>{20, 100, 0}));
}

TEST_F(PngMap, NegatedPng) {
  PngSpec spec = makePng(2, 1, PNG_COLOR_TYPE_GRAY, 8, {0, 255});
  EXPECT_EQ(cells(load(spec, "negate: 1\n")), (std::vector<std::int8_t>{F, O}));
}

TEST_F(PngMap, PaletteWithTransparency) {
  PngSpec spec = makePng(4, 1, PNG_COLOR_TYPE_PALETTE, 8, {0, 1, 2, 3});
  spec.palette = {{254, 254, 254}, {0, 0, 0}, {205, 205, 205}, {153, 153, 153}};
  spec.paletteAlpha = {255, 255, 255, 0};
  // Expanded to RGBA, the opaque 205 entry averages with its alpha to free, as in ROS.
  EXPECT_EQ(cells(load(spec)), (std::vector<std::int8_t>{F, O, F, U}));
  // In scale mode the transparent mid-grey entry is unknown, the opaque 205 one is in between.
  const std::vector<std::int8_t> scaled = cells(load(spec, "mode: scale\n"));
  EXPECT_EQ(scaled[3], U);
  EXPECT_GE(scaled[2], 1);
  EXPECT_LE(scaled[2], 99);
}

TEST_F(PngMap, Palette4Bit) {
  PngSpec spec = makePng(3, 1, PNG_COLOR_TYPE_PALETTE, 4, {2, 0, 1});
  spec.palette = {{254, 254, 254}, {0, 0, 0}, {205, 205, 205}};
  EXPECT_EQ(cells(load(spec)), (std::vector<std::int8_t>{U, F, O}));
}

TEST_F(PngMap, Interlaced) {
  PngSpec spec = makePng(9, 9, PNG_COLOR_TYPE_GRAY, 8, {});
  for (int i = 0; i < 81; ++i) {
    spec.samples.push_back(i % 3 == 0 ? 0 : 254);
  }
  spec.interlaced = true;
  const OccupancyGrid grid = load(spec);
  for (int row = 0; row < 9; ++row) {
    for (int col = 0; col < 9; ++col) {
      EXPECT_EQ(grid.at({col, 8 - row}), (row * 9 + col) % 3 == 0 ? O : F);
    }
  }
}

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(PngMap, CorruptPngIsAnError) {
  PngSpec spec = makePng(16, 16, PNG_COLOR_TYPE_GRAY, 8, std::vector<int>(256, 254));
  writePng(dir_ / "good.png", spec);
  const std::string good = readAll(dir_ / "good.png");
  dir_.write("map.yaml", mapYaml("map.png"));

  // Truncated in the middle of the image data.
  dir_.write("map.png", good.substr(0, good.size() / 2));
  LoadError error = expectLoadError([&] { loadMap(dir_ / "map.yaml"); });
  EXPECT_EQ(error.file(), (dir_ / "map.png").string());
  EXPECT_EQ(error.problem().rfind("corrupt or truncated PNG: ", 0), 0u) << error.what();

  // A flipped byte inside IDAT: the chunk CRC fails.
  std::string flipped = good;
  const std::size_t idat = flipped.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  flipped[idat + 6] = static_cast<char>(flipped[idat + 6] ^ 0x5a);
  dir_.write("map.png", flipped);
  error = expectLoadError([&] { loadMap(dir_ / "map.yaml"); });
  EXPECT_EQ(error.problem().rfind("corrupt or truncated PNG: ", 0), 0u) << error.what();

  // The signature and then garbage.
  dir_.write("map.png", good.substr(0, 8) + std::string(64, '\x7f'));
  error = expectLoadError([&] { loadMap(dir_ / "map.yaml"); });
  EXPECT_EQ(error.problem().rfind("corrupt or truncated PNG: ", 0), 0u) << error.what();
}

TEST_F(PngMap, HugeDimensionsAreRejectedBeforeAllocating) {
  // A valid header claiming 20000 x 20000 pixels (4e8, over the 1e8 cell cap) and no pixels.
  const auto be32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                       static_cast<char>(v >> 8), static_cast<char>(v)};
  };
  const std::string ihdr = "IHDR" + be32(20000) + be32(20000) + std::string("\x01\0\0\0\0", 5);
  const auto crc = static_cast<std::uint32_t>(crc32(crc32(0, nullptr, 0),
                                                    reinterpret_cast<const Bytef*>(ihdr.data()),
                                                    static_cast<uInt>(ihdr.size())));
  dir_.write("map.png", std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + ihdr + be32(crc));
  const LoadError error =
      expectLoadError([&] { loadMap(dir_.write("map.yaml", mapYaml("map.png"))); });
  EXPECT_EQ(error.problem(),
            "image is 20000 x 20000 pixels, more than the limit of 100000000 map cells");
}

} // namespace
} // namespace rcl::verifier::test
