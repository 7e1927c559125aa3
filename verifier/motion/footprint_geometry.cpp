#include "motion/footprint_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rcl::verifier::motion {
namespace {

double polygonInscribed(const ConvexPolygon2D& polygon) {
  const auto& v = polygon.vertices;
  if (v.size() < 3 || !polygon.contains(Eigen::Vector2d::Zero())) {
    return 0;
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Eigen::Vector2d a = v[i];
    const Eigen::Vector2d b = v[(i + 1) % v.size()];
    const Eigen::Vector2d edge = b - a;
    const double length = edge.norm();
    if (length == 0) {
      continue;
    }
    // Counter-clockwise vertices: the origin lies left of every edge.
    best = std::min(best, (edge.x() * (-a.y()) - edge.y() * (-a.x())) / length);
  }
  return std::max(0.0, best);
}

// Separating axis test of a convex polygon against an axis-aligned square. Closed sets:
// touching counts as overlapping, which is the conservative side for a collision check.
bool polygonMeetsSquare(const std::vector<Eigen::Vector2d>& poly, double x0, double y0,
                        double side) {
  constexpr double kEps = 1e-12;
  double minX = poly[0].x(), maxX = minX, minY = poly[0].y(), maxY = minY;
  for (const auto& p : poly) {
    minX = std::min(minX, p.x());
    maxX = std::max(maxX, p.x());
    minY = std::min(minY, p.y());
    maxY = std::max(maxY, p.y());
  }
  if (maxX < x0 - kEps || minX > x0 + side + kEps || maxY < y0 - kEps || minY > y0 + side + kEps) {
    return false;
  }
  // A segment (two vertices) yields its normal twice over, both signs: still a valid SAT.
  const Eigen::Vector2d corners[4] = {
      {x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d a = poly[i];
    const Eigen::Vector2d b = poly[(i + 1) % poly.size()];
    const Eigen::Vector2d normal(b.y() - a.y(), a.x() - b.x()); // outward for ccw
    if (normal.squaredNorm() == 0) {
      continue;
    }
    const double limit = normal.dot(a);
    double smallest = std::numeric_limits<double>::infinity();
    for (const auto& c : corners) {
      smallest = std::min(smallest, normal.dot(c));
    }
    if (smallest > limit + kEps * normal.norm()) {
      return false;
    }
  }
  return true;
}

} // namespace

double inscribedRadius(const Footprint& footprint) {
  double best = 0;
  for (const Circle2D& circle : footprint.circles()) {
    best = std::max(best, circle.radius - circle.center.norm());
  }
  for (const ConvexPolygon2D& polygon : footprint.polygons()) {
    best = std::max(best, polygonInscribed(polygon));
  }
  return best;
}

double frontReach(const Footprint& footprint) {
  double reach = -std::numeric_limits<double>::infinity();
  for (const Circle2D& circle : footprint.circles()) {
    reach = std::max(reach, circle.center.x() + circle.radius);
  }
  for (const ConvexPolygon2D& polygon : footprint.polygons()) {
    for (const auto& v : polygon.vertices) {
      reach = std::max(reach, v.x());
    }
  }
  return std::isfinite(reach) ? reach : 0.0;
}

PlacedFootprint::PlacedFootprint(const Footprint& footprint, Pose2D pose) {
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  const auto place = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y());
  };
  for (const Circle2D& circle : footprint.circles()) {
    circles.push_back({place(circle.center), circle.radius});
  }
  for (const ConvexPolygon2D& polygon : footprint.polygons()) {
    std::vector<Eigen::Vector2d> placed;
    placed.reserve(polygon.vertices.size());
    for (const auto& v : polygon.vertices) {
      placed.push_back(place(v));
    }
    if (!placed.empty()) {
      polygons.push_back(std::move(placed));
    }
  }
}

bool PlacedFootprint::overlapsSquare(double x0, double y0, double side) const {
  for (const Circle2D& circle : circles) {
    const double dx = std::max({x0 - circle.center.x(), 0.0, circle.center.x() - (x0 + side)});
    const double dy = std::max({y0 - circle.center.y(), 0.0, circle.center.y() - (y0 + side)});
    if (dx * dx + dy * dy <= circle.radius * circle.radius) {
      return true;
    }
  }
  return std::any_of(polygons.begin(), polygons.end(), [&](const auto& polygon) {
    return polygonMeetsSquare(polygon, x0, y0, side);
  });
}

} // namespace rcl::verifier::motion
