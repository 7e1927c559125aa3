#pragma once
// Which non-free cells a footprint at one grid-frame pose meets: the inner step of every sweep.
// Internal to verifier/motion.

#include "motion/cell_class.h"
#include "motion/fcl_footprint.h"
#include "world/footprint.h"
#include "world/occupancy_grid.h"

namespace rcl::verifier::motion {

struct PoseHit {
  bool blocked = false;
  CellClass cls = CellClass::Free; // the worst class met: Occupied > Outside > Unknown
  Cell cell{};                     // a cell of that class, the one nearest the base origin
};

class PoseChecker {
public:
  PoseChecker(const OccupancyGrid& map, const Footprint& footprint);
  /// Tests every non-free cell within the footprint's reach: cheap distance tests first (a
  /// cell nearer than the inscribed radius is met, one beyond the circumscribed radius is
  /// not), FCL for the cells in between.
  PoseHit check(const Pose2D& gridPose) const;
  double outerRadius() const { return outer_; }

private:
  const OccupancyGrid& map_;
  FclFootprint fcl_;
  double outer_;
  double inner_;
  bool empty_;
};

} // namespace rcl::verifier::motion
