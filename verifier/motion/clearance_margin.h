#pragma once
// How close a verified motion comes to the known obstacles: its clearance margin (the
// "uncertainty-aware verdicts" of issue 15). A pass says a motion is free; the margin says by how
// much, so that a reviewer (or an LLM) sees which verified motions squeeze past furniture.
//
// Definition: the smallest Euclidean distance, over the whole motion, between the exact padded
// footprint (the shapes the sweeps test, swept_footprint.h: polygons and circles, not the hull)
// and the closed square of an occupied cell of the map (value >= 100). Only occupied cells count:
// unknown cells and the map's edge are not obstacles the robot knows of (the verdict already
// kept the footprint in known free space). It is exact, not sampled: a straight motion's swept
// area is the convex hull of the footprint's two end positions, and a turn's distance to a square
// is attained where a footprint vertex's arc meets a square edge or a square corner's arc (in the
// robot's frame) meets a footprint edge, both solved in closed form. It is meant for free
// motions (the verifier computes it only for the motions it passed); a motion that overlaps an
// obstacle measures 0.
//
// Range: obstacles are looked for within kMarginRange of the motion; none there gives nullopt
// ("none in range"), never an infinite margin. Cost: the occupied cells near the motion, nearest
// first by a cheap bound, and only those that could beat the best found; the search box starts
// small and grows to the range only when nothing was found near.

#include "world/footprint.h"
#include "world/occupancy_grid.h"
#include "world/pose2d.h"

#include <optional>
#include <vector>

namespace rcl::verifier {

/// Obstacles farther than this (metres) from a motion are "none in range".
inline constexpr double kMarginRange = 1.0;

struct ClearanceMargin {
  double distance = 0; // metres, exact (callers round it down for display)
  Point2 obstacle{};   // map frame: the point of the nearest occupied cell nearest the robot
};

/// Drives `signedDistance` metres along the heading from `start` (as sweepStraight).
std::optional<ClearanceMargin> straightMargin(const OccupancyGrid& map, const Footprint& footprint,
                                              Pose2D start, double signedDistance);
/// Turns in place by `signedAngle` radians (as sweepRotation; at most one full turn matters).
std::optional<ClearanceMargin> rotationMargin(const OccupancyGrid& map, const Footprint& footprint,
                                              Pose2D start, double signedAngle);
/// A planned path in the planner's motion model, as the simulator drives it: from path[0], each
/// leg translates to the next position at the current yaw, then turns the shorter way
/// (turnBetween) to the next yaw.
std::optional<ClearanceMargin> pathMargin(const OccupancyGrid& map, const Footprint& footprint,
                                          const std::vector<Pose2D>& path);

/// The margin rounded down to the millimetre: what every report shows, never more than the truth.
double roundedDownToMillimetre(double metres);

} // namespace rcl::verifier
