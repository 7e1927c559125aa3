#include "test_maps.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rcl::verifier::test {

OccupancyGrid room(double width, double height, double resolution, std::int8_t fillValue,
                   Pose2D origin) {
  return OccupancyGrid(static_cast<int>(std::lround(width / resolution)),
                       static_cast<int>(std::lround(height / resolution)), resolution, origin,
                       fillValue);
}

void fill(OccupancyGrid& map, double x0, double y0, double x1, double y1, std::int8_t value) {
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      const Point2 c = map.cellCenter({x, y});
      if (c.x >= x0 && c.x <= x1 && c.y >= y0 && c.y <= y1) {
        map.set({x, y}, value);
      }
    }
  }
}

Footprint rectangle(double length, double width) {
  const double l = length / 2;
  const double w = width / 2;
  return Footprint({}, {ConvexPolygon2D{{{-l, -w}, {l, -w}, {l, w}, {-l, w}}}});
}

Footprint disk(double radius) {
  return Footprint({Circle2D{{0, 0}, radius}}, {});
}

bool rasterBlocked(const OccupancyGrid& map, const Footprint& footprint, Pose2D pose,
                   double spacing) {
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  const auto blockedAt = [&](double bx, double by) {
    const Point2 p{pose.x + c * bx - s * by, pose.y + s * bx + c * by};
    const auto cell = map.worldToCell(p);
    return !cell || map[*cell] != OccupancyGrid::kFree;
  };
  for (const Circle2D& circle : footprint.circles()) {
    const int n = std::max(8, static_cast<int>(2 * M_PI * circle.radius / spacing));
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      if (blockedAt(circle.center.x() + circle.radius * std::cos(a),
                    circle.center.y() + circle.radius * std::sin(a))) {
        return true;
      }
    }
  }
  for (const ConvexPolygon2D& polygon : footprint.polygons()) {
    const auto& v = polygon.vertices;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Eigen::Vector2d a = v[i];
      const Eigen::Vector2d b = v[(i + 1) % v.size()];
      const int n = std::max(1, static_cast<int>((b - a).norm() / spacing));
      for (int k = 0; k <= n; ++k) {
        const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
        if (blockedAt(p.x(), p.y())) {
          return true;
        }
      }
    }
  }
  // Inside: a grid of points, enough to find a cell lying wholly inside the footprint.
  const double r = footprint.boundingRadius();
  const double step = std::min(spacing * 4, map.resolution() / 2);
  for (double y = -r; y <= r; y += step) {
    for (double x = -r; x <= r; x += step) {
      if (footprint.contains({x, y}) && blockedAt(x, y)) {
        return true;
      }
    }
  }
  return false;
}

bool rasterMotionBlocked(const OccupancyGrid& map, const Footprint& footprint, Pose2D from,
                         Pose2D to, double spacing) {
  const double turn = std::remainder(to.yaw - from.yaw, 2 * M_PI);
  const double travel =
      std::hypot(to.x - from.x, to.y - from.y) + std::abs(turn) * footprint.boundingRadius();
  const int n = std::max(1, static_cast<int>(std::ceil(travel / spacing)));
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    const Pose2D p{from.x + t * (to.x - from.x), from.y + t * (to.y - from.y), from.yaw + t * turn};
    if (rasterBlocked(map, footprint, p, spacing)) {
      return true;
    }
  }
  return false;
}

std::string pathProblem(const OccupancyGrid& map, const Footprint& footprint,
                        const std::vector<Pose2D>& path) {
  if (path.empty()) {
    return "empty path";
  }
  const double spacing = map.resolution() / 20;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Pose2D a = path[i];
    const Pose2D b = path[i + 1];
    const bool samePlace = std::hypot(b.x - a.x, b.y - a.y) < 1e-9;
    const double turn = std::remainder(b.yaw - a.yaw, 2 * M_PI);
    std::ostringstream leg;
    leg << "leg " << i << " (" << a.x << ", " << a.y << ", " << a.yaw << ") -> (" << b.x << ", "
        << b.y << ", " << b.yaw << ")";
    if (!samePlace && std::abs(turn) > 1e-9) {
      return leg.str() + " both moves and turns";
    }
    if (rasterMotionBlocked(map, footprint, a, b, spacing)) {
      return leg.str() + " covers a cell that is not known free";
    }
  }
  return "";
}

} // namespace rcl::verifier::test
