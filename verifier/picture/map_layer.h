#pragma once
// The map as few SVG rectangles: cells are classified (free, occupied, unknown, by the motion
// checks' rule), grouped into square blocks when the map is big, and runs of equal blocks are
// merged along rows and then down identical runs of the rows below. Unknown is the background,
// so only free and occupied runs are written.
#include "world/occupancy_grid.h"

#include <cstddef>
#include <string>

namespace rcl::verifier {

struct MapLayer {
  int block = 1;            // cells per side of one drawn square (1: every cell)
  std::string freePath;     // SVG path data in cell units, row 0 at the bottom
  std::string occupiedPath; // likewise
  std::size_t rects = 0;    // rectangles in both paths
};

/// The map layer with the smallest block size (1, 2, 4, ...) whose rectangles number at most
/// `maxRects`. A block is occupied when any of its cells is (an obstacle never disappears from
/// the picture), else free when at least half its cells are free, else unknown.
MapLayer buildMapLayer(const OccupancyGrid& map, std::size_t maxRects);

} // namespace rcl::verifier
