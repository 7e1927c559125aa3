#include "motion/pose_checker.h"

#include "motion/footprint_geometry.h"
#include "motion/grid_frame.h"

#include <algorithm>
#include <cmath>

namespace rcl::verifier::motion {
namespace {

int rank(CellClass c) {
  switch (c) {
  case CellClass::Occupied:
    return 3;
  case CellClass::Outside:
    return 2;
  case CellClass::Unknown:
    return 1;
  case CellClass::Free:
    break;
  }
  return 0;
}

} // namespace

PoseChecker::PoseChecker(const OccupancyGrid& map, const Footprint& footprint)
    : map_(map), fcl_(footprint, map.resolution()), outer_(circumscribedRadius(footprint)),
      inner_(inscribedRadius(footprint)), empty_(footprint.empty()) {}

PoseHit PoseChecker::check(const Pose2D& pose) const {
  PoseHit hit;
  if (empty_) {
    return hit;
  }
  const double res = map_.resolution();
  const Cell low = cellOf(map_, pose.x - outer_, pose.y - outer_);
  const Cell high = cellOf(map_, pose.x + outer_, pose.y + outer_);
  double bestDistance = 0;
  for (int y = low.y; y <= high.y; ++y) {
    for (int x = low.x; x <= high.x; ++x) {
      const CellClass cls = classifyCell(map_, {x, y});
      if (cls == CellClass::Free || rank(cls) < rank(hit.cls)) {
        continue;
      }
      const double x0 = x * res;
      const double y0 = y * res;
      const double dx = std::max({x0 - pose.x, 0.0, pose.x - (x0 + res)});
      const double dy = std::max({y0 - pose.y, 0.0, pose.y - (y0 + res)});
      const double distance = std::sqrt(dx * dx + dy * dy);
      if (distance > outer_) {
        continue;
      }
      if (rank(cls) == rank(hit.cls) && distance >= bestDistance) {
        continue; // already have one as bad and nearer
      }
      if (distance <= inner_ || fcl_.overlapsCell(pose, x0, y0)) {
        hit = {true, cls, {x, y}};
        bestDistance = distance;
      }
    }
  }
  return hit;
}

} // namespace rcl::verifier::motion
