#pragma once
// What a ROS map_server map YAML says about its image (wiki.ros.org/map_server):
//   image: house.pgm        # relative to the YAML file
//   resolution: 0.05        # metres per pixel
//   origin: [x, y, yaw]     # pose of the lower-left pixel, metres and radians
//   negate: 0               # 0/1 or false/true; optional here (default 0), required by ROS
//   occupied_thresh: 0.65
//   free_thresh: 0.196
//   mode: trinary           # optional: trinary (default), scale or raw

#include "world/pose2d.h"

#include <cstdint>
#include <filesystem>
#include <string_view>

namespace rcl::verifier {

enum class MapMode : std::uint8_t { Trinary, Scale, Raw };

std::string_view toString(MapMode mode);

struct MapMetadata {
  std::filesystem::path image; // resolved against the YAML file's folder
  double resolution = 0.05;
  Pose2D origin{};
  bool negate = false;
  double occupiedThresh = 0.65;
  double freeThresh = 0.196;
  MapMode mode = MapMode::Trinary;
};

/// The largest map accepted, in cells (100 M cells = 100 MB of int8, e.g. 500 m x 500 m at
/// 5 cm). Image headers claiming more are rejected before anything is allocated.
inline constexpr std::uint64_t kMaxMapCells = 100'000'000;

} // namespace rcl::verifier
