#pragma once
// The simulated LiDAR: what the robot sees of the truth map from a pose. Rays are cast round
// the robot in steps small enough that neighbouring rays are less than half a cell apart at
// the full range, so no cell within range and in line of sight is skipped.
#include "world/occupancy_grid.h"
#include "world/pose2d.h"

namespace rcl::verifier {

/// Copies into `map` every truth cell a ray from `pose` reaches within `range` metres (each
/// ray stops at the first occupied cell, which it reveals). Returns how many cells changed.
size_t revealFrom(const OccupancyGrid& truth, OccupancyGrid& map, Pose2D pose, double range);

/// Whether the straight line from `from` to `to` crosses no occupied truth cell, ignoring
/// cells within `ignoreRadius` of `to` (what the target stands on).
bool lineOfSight(const OccupancyGrid& truth, Point2 from, Point2 to, double ignoreRadius);

} // namespace rcl::verifier
