#pragma once
// Poses in the grid frame: metres along the grid's columns and rows from the lower-left corner
// of cell (0,0), yaw relative to the grid's x axis. Every motion computation runs in this frame
// so that a map whose origin is rotated needs no special case. Internal to verifier/motion.

#include "world/occupancy_grid.h"
#include "world/pose2d.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace rcl::verifier::motion {

inline Pose2D toGridFrame(const OccupancyGrid& map, Pose2D pose) {
  const Point2 g = map.worldToGrid({pose.x, pose.y});
  return {g.x * map.resolution(), g.y * map.resolution(), pose.yaw - map.origin().yaw};
}

inline Pose2D toMapFrame(const OccupancyGrid& map, Pose2D pose) {
  const Point2 w = map.gridToWorld({pose.x / map.resolution(), pose.y / map.resolution()});
  return {w.x, w.y, pose.yaw + map.origin().yaw};
}

/// An angle in (-pi, pi].
inline double wrapAngle(double angle) {
  double a = std::remainder(angle, 2 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2 * std::numbers::pi : a;
}

/// The cell under a grid-frame point (may lie outside the grid).
inline Cell cellOf(const OccupancyGrid& map, double gx, double gy) {
  // Clamped like OccupancyGrid::worldToCellUnbounded: a far point must not overflow int.
  constexpr double kLimit = 1 << 30;
  const auto clamp = [&](double v) {
    return static_cast<int>(std::fmax(-kLimit, std::fmin(kLimit, std::floor(v))));
  };
  return {clamp(gx / map.resolution()), clamp(gy / map.resolution())};
}

/// The octile distance in cells: the length of the shortest 8-connected path between two cells
/// of an empty grid, the heuristic of both grid searches (grid_search.cpp, lattice.cpp).
inline double octile(int dx, int dy) {
  const int a = std::abs(dx);
  const int b = std::abs(dy);
  return std::max(a, b) + (std::numbers::sqrt2 - 1) * std::min(a, b);
}

} // namespace rcl::verifier::motion
