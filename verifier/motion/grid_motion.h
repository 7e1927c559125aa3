#pragma once
// Map-frame motions as grid-frame `Motion`s: what the sweeps (sweep.cpp) and the clearance
// margins (clearance_margin.cpp) both test, so both build them the same way. Internal to
// verifier/motion.

#include "motion/grid_frame.h"
#include "motion/swept_footprint.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rcl::verifier::motion {

/// A map-frame translation by (dx, dy) from `start`, yaw unchanged.
inline Motion gridTranslation(const OccupancyGrid& map, Pose2D start, double dx, double dy) {
  const Pose2D from = toGridFrame(map, start);
  const Pose2D to = toGridFrame(map, {start.x + dx, start.y + dy, start.yaw});
  return Motion::translation(from, to.x - from.x, to.y - from.y);
}

/// A turn in place by `signedAngle` (counter-clockwise positive), at most one full turn: beyond
/// it no new pose is met.
inline Motion gridRotation(const OccupancyGrid& map, Pose2D start, double signedAngle) {
  const double turn = std::min(std::abs(signedAngle), 2 * std::numbers::pi);
  return Motion::rotation(toGridFrame(map, start), signedAngle < 0 ? -turn : turn);
}

} // namespace rcl::verifier::motion
