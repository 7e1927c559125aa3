#pragma once
// Hand-built maps and footprints for the motion tests, and an independent check that a path
// is free: each leg swept again with the public sweeps.

#include "motion/planner.h"
#include "motion/sweep.h"
#include "world/footprint.h"
#include "world/occupancy_grid.h"

#include <string>

namespace rcl::verifier::test {

/// A width x height metres grid at `resolution`, all `fill`, origin (0, 0, 0) unless given.
OccupancyGrid room(double width, double height, double resolution,
                   std::int8_t fill = OccupancyGrid::kFree, Pose2D origin = {});
/// Sets every cell whose centre lies in [x0, x1] x [y0, y1] (map frame metres).
void fill(OccupancyGrid& map, double x0, double y0, double x1, double y1, std::int8_t value);

/// An axis-aligned rectangle centred on the base origin: length along x, width along y.
Footprint rectangle(double length, double width);
Footprint disk(double radius);

/// The resolution of most test maps: 5 cm cells, as in the example world.
inline constexpr double kRes = 0.05;
/// The example robot, margin included: 0.55 x 0.45 m (inscribed radius 0.225, circumscribed
/// 0.355, front reach 0.275).
inline const Footprint kRobot = rectangle(0.55, 0.45);
using V = PlanResult::Verdict;

/// Whether the footprint at a map-frame pose covers a cell that is not known free, found the
/// test's own way: points on every shape's outline every `spacing` metres and inside on a grid
/// of that spacing, each looked up in its cell. Misses only overlaps shallower than `spacing`.
bool rasterBlocked(const OccupancyGrid& map, const Footprint& footprint, Pose2D pose,
                   double spacing);
/// The same along a straight move or a turn, sampled every `spacing` metres of travel of the
/// farthest footprint point.
bool rasterMotionBlocked(const OccupancyGrid& map, const Footprint& footprint, Pose2D from,
                         Pose2D to, double spacing);

/// Whether a plan was decided by the narrow-passage stage (planner.h step 4): OMPL SE2, whose
/// path the sweeps re-checked, or the exact lattice when OMPL found none.
inline bool isNarrowPassageStage(const std::string& method) {
  return method.rfind("OMPL SE2", 0) == 0 || method == "lattice (x, y, yaw)";
}

/// "" when every leg of the path (a turn in place or a straight move at one yaw) is free by
/// rasterBlocked at a twentieth of a cell, else which leg failed.
std::string pathProblem(const OccupancyGrid& map, const Footprint& footprint,
                        const std::vector<Pose2D>& path);

} // namespace rcl::verifier::test
