#pragma once
// Measures of a footprint the planner and the sweeps need, and the exact test of a footprint
// against one grid cell (separating axes), used to build the planner's cell stencils.
// Internal to verifier/motion.

#include "world/footprint.h"
#include "world/pose2d.h"

#include <Eigen/Core>

namespace rcl::verifier::motion {

/// The largest distance from the base origin to a footprint point: within a disk of this
/// radius the robot may turn to any yaw.
inline double circumscribedRadius(const Footprint& footprint) {
  return footprint.boundingRadius();
}

/// A lower bound of the radius of the largest disk about the base origin inside the footprint
/// (the best single shape's; the union may hold a larger disk). A lower bound is what the
/// "unreachable" argument needs: a cell closer than this to an obstacle is blocked at any yaw.
double inscribedRadius(const Footprint& footprint);

/// How far the footprint reaches ahead of the base origin (largest x in base_link).
double frontReach(const Footprint& footprint);

/// A footprint placed at a pose: shapes in the pose's frame (grid frame metres).
struct PlacedFootprint {
  PlacedFootprint(const Footprint& footprint, Pose2D pose);
  /// Whether the closed square [x0, x0+side] x [y0, y0+side] meets a shape.
  bool overlapsSquare(double x0, double y0, double side) const;

  std::vector<Circle2D> circles;
  std::vector<std::vector<Eigen::Vector2d>> polygons;
};

} // namespace rcl::verifier::motion
