#pragma once
// The robot base's outline on the floor, in the base_link frame (x forward, y left, metres).
//
// Rule: every <collision> element of base_link becomes one shape, projected onto the floor with
// its collision origin applied: a sphere becomes a circle; a cylinder standing upright becomes a
// circle, a tilted one the outline of its bounding box; a box becomes the convex outline of its
// 8 projected corners (a rectangle when only yawed). The shapes are kept as a list (exact), and
// their convex hull is kept too (one conservative polygon, circles replaced by circumscribed
// 16-gons) for checks that want a single shape.

#include <Eigen/Core>
#include <vector>

namespace rcl::verifier {

struct Circle2D {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0;
};

/// A convex polygon, vertices counter-clockwise, no repeated vertex.
struct ConvexPolygon2D {
  std::vector<Eigen::Vector2d> vertices;
  bool contains(const Eigen::Vector2d& point) const; // boundary counts as inside
};

/// The convex hull of points (Andrew's monotone chain), counter-clockwise.
ConvexPolygon2D convexHull(std::vector<Eigen::Vector2d> points);

/// Vertices of the regular 16-gon whose edges touch the circle from outside.
std::vector<Eigen::Vector2d> circumscribedPolygon(const Circle2D& circle);

class Footprint {
public:
  Footprint() = default;
  Footprint(std::vector<Circle2D> circles, std::vector<ConvexPolygon2D> polygons);

  const std::vector<Circle2D>& circles() const { return circles_; }
  const std::vector<ConvexPolygon2D>& polygons() const { return polygons_; }
  /// One convex polygon that contains every shape.
  const ConvexPolygon2D& hull() const { return hull_; }
  /// The largest distance from the base_link origin to a point of the footprint.
  double boundingRadius() const { return boundingRadius_; }
  bool empty() const { return circles_.empty() && polygons_.empty(); }

  /// Whether a point (base_link frame) lies in one of the shapes.
  bool contains(const Eigen::Vector2d& point) const;

  /// The footprint grown by `margin` metres on every side: circles by radius, polygons by a
  /// conservative outward offset (the hull of a circumscribed 16-gon around each vertex).
  Footprint inflated(double margin) const;

private:
  std::vector<Circle2D> circles_;
  std::vector<ConvexPolygon2D> polygons_;
  ConvexPolygon2D hull_;
  double boundingRadius_ = 0;
};

} // namespace rcl::verifier
