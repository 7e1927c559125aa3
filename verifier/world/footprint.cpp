#include "world/footprint.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rcl::verifier {
namespace {

constexpr int kCircleSides = 16;

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

} // namespace

bool ConvexPolygon2D::contains(const Eigen::Vector2d& point) const {
  if (vertices.empty()) {
    return false;
  }
  constexpr double kTolerance = 1e-12;
  if (vertices.size() < 3) {
    // A point or a segment: inside when on it.
    const Eigen::Vector2d& a = vertices.front();
    const Eigen::Vector2d& b = vertices.back();
    const Eigen::Vector2d ab = b - a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0 ? std::clamp((point - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    return (a + t * ab - point).norm() <= 1e-9;
  }
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector2d& a = vertices[i];
    const Eigen::Vector2d& b = vertices[(i + 1) % vertices.size()];
    if (cross(a, b, point) < -kTolerance) {
      return false;
    }
  }
  return true;
}

ConvexPolygon2D convexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) {
    return {points};
  }
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (const Eigen::Vector2d& p : points) { // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) {
      --k;
    }
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (auto it = points.rbegin() + 1; it != points.rend(); ++it) { // upper hull
    while (k >= lower && cross(hull[k - 2], hull[k - 1], *it) <= 0) {
      --k;
    }
    hull[k++] = *it;
  }
  hull.resize(k - 1); // the last point repeats the first
  return {hull};
}

std::vector<Eigen::Vector2d> circumscribedPolygon(const Circle2D& circle) {
  const double step = 2 * std::numbers::pi / kCircleSides;
  const double reach = circle.radius / std::cos(step / 2);
  std::vector<Eigen::Vector2d> vertices;
  vertices.reserve(kCircleSides);
  for (int i = 0; i < kCircleSides; ++i) {
    const double angle = (i + 0.5) * step;
    vertices.push_back(circle.center + reach * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  return vertices;
}

Footprint::Footprint(std::vector<Circle2D> circles, std::vector<ConvexPolygon2D> polygons)
    : circles_(std::move(circles)), polygons_(std::move(polygons)) {
  std::vector<Eigen::Vector2d> points;
  for (const Circle2D& circle : circles_) {
    const auto outline = circumscribedPolygon(circle);
    points.insert(points.end(), outline.begin(), outline.end());
    boundingRadius_ = std::max(boundingRadius_, circle.center.norm() + circle.radius);
  }
  for (const ConvexPolygon2D& polygon : polygons_) {
    points.insert(points.end(), polygon.vertices.begin(), polygon.vertices.end());
    for (const Eigen::Vector2d& v : polygon.vertices) {
      boundingRadius_ = std::max(boundingRadius_, v.norm());
    }
  }
  hull_ = convexHull(std::move(points));
}

bool Footprint::contains(const Eigen::Vector2d& point) const {
  for (const Circle2D& circle : circles_) {
    if ((point - circle.center).norm() <= circle.radius) {
      return true;
    }
  }
  return std::any_of(polygons_.begin(), polygons_.end(),
                     [&](const ConvexPolygon2D& polygon) { return polygon.contains(point); });
}

Footprint Footprint::inflated(double margin) const {
  if (margin <= 0) {
    return *this;
  }
  std::vector<Circle2D> circles = circles_;
  for (Circle2D& circle : circles) {
    circle.radius += margin;
  }
  std::vector<ConvexPolygon2D> polygons;
  polygons.reserve(polygons_.size());
  for (const ConvexPolygon2D& polygon : polygons_) {
    std::vector<Eigen::Vector2d> points;
    for (const Eigen::Vector2d& v : polygon.vertices) {
      const auto around = circumscribedPolygon({v, margin});
      points.insert(points.end(), around.begin(), around.end());
    }
    polygons.push_back(convexHull(std::move(points)));
  }
  return Footprint(std::move(circles), std::move(polygons));
}

} // namespace rcl::verifier
