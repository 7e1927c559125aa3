#include "simulator/lidar.h"

#include <cmath>
#include <numbers>

namespace rcl::verifier {

size_t revealFrom(const OccupancyGrid& truth, OccupancyGrid& map, Pose2D pose, double range) {
  if (truth.empty() || map.width() != truth.width() || map.height() != truth.height()) {
    return 0;
  }
  const double step = truth.resolution() / 2;
  const double angleStep = std::fmin(step / std::fmax(range, step), 0.05);
  const int rays = static_cast<int>(std::ceil(2 * std::numbers::pi / angleStep));
  size_t changed = 0;
  for (int r = 0; r < rays; ++r) {
    const double a = r * (2 * std::numbers::pi / rays);
    const double dx = std::cos(a);
    const double dy = std::sin(a);
    for (double t = 0; t <= range; t += step) {
      const auto cell = truth.worldToCell({pose.x + dx * t, pose.y + dy * t});
      if (!cell) {
        break;
      }
      const std::int8_t value = truth[*cell];
      if (value == OccupancyGrid::kUnknown) {
        break; // the truth itself does not say; nothing to reveal beyond
      }
      if (map[*cell] != value) {
        map.set(*cell, value);
        ++changed;
      }
      if (value >= OccupancyGrid::kOccupied) {
        break;
      }
    }
  }
  return changed;
}

bool lineOfSight(const OccupancyGrid& truth, Point2 from, Point2 to, double ignoreRadius) {
  const double length = std::hypot(to.x - from.x, to.y - from.y);
  const double step = truth.resolution() / 2;
  for (double t = 0; t < length; t += step) {
    const Point2 p{from.x + (to.x - from.x) * t / length, from.y + (to.y - from.y) * t / length};
    if (std::hypot(to.x - p.x, to.y - p.y) <= ignoreRadius) {
      return true;
    }
    const auto cell = truth.worldToCell(p);
    if (!cell || truth[*cell] >= OccupancyGrid::kOccupied) {
      return false;
    }
  }
  return true;
}

} // namespace rcl::verifier
