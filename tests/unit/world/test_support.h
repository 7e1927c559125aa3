#pragma once
// Helpers for the world tests: a temporary folder, file writers (PGM, PNG), and a matcher for
// LoadError.

#include "world/load_error.h"
#include "world/occupancy_grid.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace rcl::verifier::test {

namespace fs = std::filesystem;

/// Cell values spelt short, for maps written out cell by cell in the tests.
constexpr std::int8_t F = OccupancyGrid::kFree;
constexpr std::int8_t O = OccupancyGrid::kOccupied;
constexpr std::int8_t U = OccupancyGrid::kUnknown;

fs::path fixture(const std::string& name); // tests/data/world/<name>
fs::path realMap(const std::string& name); // the shared real ROS maps

/// A fresh folder under the system temp dir, removed with everything in it at the end.
class TempDir {
public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }
  /// Writes `content` to <dir>/<name> and returns the path.
  fs::path write(const std::string& name, const std::string& content) const;

private:
  fs::path path_;
};

/// Runs `body`, expects a LoadError, and returns it (a failed expectation returns an empty one).
LoadError expectLoadError(const std::function<void()>& body);

/// A map YAML with the usual ROS values; `extra` lines are appended (and override nothing:
/// give only fields not already written, or use `fields` to replace the whole body).
std::string mapYaml(const std::string& image, const std::string& extra = "");

/// PGM bytes: P5 (binary) or P2 (text) with the given maxval; samples row-major, top first.
std::string pgm(int width, int height, const std::vector<int>& samples, bool binary = true,
                int maxValue = 255, const std::string& comment = "");

/// Writes a PNG with libpng. `samples` holds width * height * channels values (per colour type:
/// grey 1, grey+alpha 2, RGB 3, RGBA 4; palette: 1 index per pixel), top row first.
struct PngSpec {
  int width = 1;
  int height = 1;
  int colourType = 0; // PNG_COLOR_TYPE_*
  int bitDepth = 8;
  std::vector<int> samples;
  std::vector<std::array<int, 3>> palette; // for PNG_COLOR_TYPE_PALETTE
  std::vector<int> paletteAlpha;           // tRNS for palette entries
  bool interlaced = false;
};
void writePng(const fs::path& path, const PngSpec& spec);

/// Captures what the process writes to file descriptor 1 (stdout) while `body` runs.
std::string captureStdout(const std::function<void()>& body);

} // namespace rcl::verifier::test
