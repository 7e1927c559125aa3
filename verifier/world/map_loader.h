#pragma once
// Loads a ROS map_server map (YAML + PGM/PNG image) into an OccupancyGrid, converting pixels
// exactly as map_server does (see pixel_to_cell.h) and flipping rows so that cell (0,0) is the
// lower-left pixel.
//
// Unknown fields in a map YAML are ignored, as map_server ignores them (map tools add their
// own). Errors are LoadError: the YAML's fields name the YAML file, the image's problems name
// the image file.

#include "world/map_metadata.h"
#include "world/occupancy_grid.h"

#include <filesystem>

namespace rcl::verifier {

/// Reads and checks the map YAML: image (required; relative to the YAML), resolution (> 0),
/// origin ([x, y, yaw]), occupied_thresh and free_thresh (in [0, 1], free < occupied), negate
/// (optional, default false), mode (optional, default trinary). The image must exist.
MapMetadata loadMapMetadata(const std::filesystem::path& yamlPath);

/// Decodes the image a metadata names. Supports PGM P2/P5 (8- and 16-bit) and PNG.
OccupancyGrid loadMapImage(const MapMetadata& metadata);

/// loadMapMetadata then loadMapImage.
OccupancyGrid loadMap(const std::filesystem::path& yamlPath);

} // namespace rcl::verifier
