#pragma once
// Clearance of every cell centre from the blocked cells, exact on the grid, and the connected
// regions the planner's verdicts read. Internal to verifier/motion.
//
// value(c) = 4 d^2, d the distance in cells from the centre of c to the nearest blocked cell's
// closed square (so a disk of radius r at c is clear of every blocked cell iff d > r). With
// integer offsets (i, j) that square's distance is ((|i| - 1/2)+, (|j| - 1/2)+), hence
// 4 d^2 = (2|i| - 1)+^2 + (2|j| - 1)+^2, an integer. The transform is separable: a vertical
// pass finds each column's nearest blocked row, a horizontal pass takes the minimum over the
// columns within `window` cells (outside the grid counts as blocked). Values beyond the window
// are capped; the planner asks only about radii inside it. Cost: O(cells x window), once per
// map version (see map_cache.h). Both passes walk memory in row order (the vertical one keeps
// one running count per column), because the first goto on every new SLAM map pays for them:
// a column-order walk over a 2000 x 2000 grid costs more in cache misses than in arithmetic.

#include "motion/cell_class.h"
#include "motion/page_buffer.h"
#include "world/occupancy_grid.h"

#include <cstdint>
#include <vector>

namespace rcl::verifier::motion {

struct Clearance {
  int width = 0;
  int height = 0;
  int window = 0;
  std::uint32_t cap = 0;           // every value is <= cap; cap means "window or farther"
  PageVector<std::uint32_t> value; // 4 d^2 per cell, row-major

  /// Whether a disk of `radiusCells` at the cell's centre is clear (strictly: touching is not).
  bool clear(std::size_t index, double radiusCells) const {
    return value[index] > 4 * radiusCells * radiusCells;
  }
};

Clearance computeClearance(const OccupancyGrid& map, Belief belief, int window);

/// One byte per cell, with a border of blocked cells around the grid so that a scan needs no
/// bounds checks: what the any-yaw search reads in its inner loop (4 MB for 2000 x 2000 cells,
/// a quarter of the clearance values it is made from).
struct Passable {
  int width = 0; // of the grid, without the border
  int height = 0;
  PageVector<std::uint8_t> cells; // (width + 2) x (height + 2)
  bool at(int x, int y) const {   // -1 .. width, -1 .. height
    return cells[static_cast<std::size_t>(y + 1) * (width + 2) + (x + 1)] != 0;
  }
};
Passable passableCells(const Clearance& clearance, double radiusCells);

/// Connected regions of the cells clear of a disk. Four-connected: that is what a disk path
/// with the corner rule connects (a diagonal step needs both side cells clear, so it never
/// joins two otherwise separate regions). Eight-connected: any diagonal neighbour.
///
/// Stored as runs of clear cells, row by row, not as a label per cell: a map has far fewer
/// runs than cells (about 40 000 against 4 M for a cluttered 2000 x 2000 house), so labelling
/// them with union-find is a few milliseconds and a few hundred kilobytes, where a per-cell
/// flood fill was the largest part of the first goto on a new map. Labels are numbered in
/// row-major order of each region's first cell.
struct Regions {
  struct Run {
    std::int32_t x0 = 0; // cells [x0, x1) of one row
    std::int32_t x1 = 0;
    std::int32_t label = 0;
  };
  int width = 0;
  int height = 0;
  std::int32_t count = 0;              // number of regions
  std::vector<std::uint32_t> rowStart; // height + 1 offsets into runs
  std::vector<Run> runs;               // row-major, sorted by x0 within a row

  /// The region of the cell at a row-major index; -1 where the disk is not clear.
  std::int32_t label(std::size_t index) const;
};
Regions labelRegions(const Clearance& clearance, double radiusCells, bool eightConnected);

} // namespace rcl::verifier::motion
