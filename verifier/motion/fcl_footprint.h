#pragma once
// The footprint as FCL geometry, tested against single grid cells. The only place FCL is
// included (fcl_footprint.cpp), so its headers' compile cost stays in one file.
// Internal to verifier/motion.

#include "world/footprint.h"
#include "world/pose2d.h"

#include <memory>

namespace rcl::verifier::motion {

class FclFootprint {
public:
  /// `footprint` in base_link metres; cells are squares of side `cellSize` in the grid frame.
  FclFootprint(const Footprint& footprint, double cellSize);
  ~FclFootprint();
  FclFootprint(const FclFootprint&) = delete;
  FclFootprint& operator=(const FclFootprint&) = delete;

  /// Whether the footprint placed at `gridPose` (grid frame) meets the closed square of the
  /// cell whose lower-left corner is (x0, y0). Each cell is an FCL box; each polygon an
  /// extruded convex prism, each circle an upright cylinder.
  bool overlapsCell(const Pose2D& gridPose, double x0, double y0) const;

private:
  struct Shapes;
  std::unique_ptr<Shapes> shapes_;
};

} // namespace rcl::verifier::motion
