#include "motion/clearance_margin.h"

#include "motion/cell_class.h"
#include "motion/footprint_geometry.h"
#include "motion/grid_frame.h"
#include "motion/grid_motion.h"
#include "motion/sweep.h"
#include "motion/swept_footprint.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>

namespace rcl::verifier {
namespace {

using Vec = Eigen::Vector2d;
using motion::Box;
using motion::gridRotation;
using motion::gridTranslation;
using motion::Motion;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The first search box: most motions that pass near an obstacle pass within this of it.
constexpr double kNearSearch = 0.25;

/// The best distance found so far and the obstacle point it was measured to (grid frame).
struct Nearest {
  double distance = kInfinity;
  Vec obstacle = Vec::Zero();
  void offer(double d, const Vec& at) {
    if (d < distance) {
      distance = d;
      obstacle = at;
    }
  }
};

Vec clampToBox(const Vec& p, const Box& box) {
  return {std::clamp(p.x(), box.x0, box.x1), std::clamp(p.y(), box.y0, box.y1)};
}

/// The point of segment [a, b] nearest p.
Vec nearestOnSegment(const Vec& p, const Vec& a, const Vec& b) {
  const Vec ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

std::array<Vec, 4> corners(const Box& box) {
  return {Vec(box.x0, box.y0), Vec(box.x1, box.y0), Vec(box.x1, box.y1), Vec(box.x0, box.y1)};
}

/// Whether a convex polygon (or a segment, or a point: any vertex list in order) overlaps the
/// closed box: the separating-axis test on x, y and the polygon's edge normals.
bool overlapsBox(std::span<const Vec> poly, const Box& box) {
  double lx = kInfinity, hx = -kInfinity, ly = kInfinity, hy = -kInfinity;
  for (const Vec& v : poly) {
    lx = std::min(lx, v.x());
    hx = std::max(hx, v.x());
    ly = std::min(ly, v.y());
    hy = std::max(hy, v.y());
  }
  if (hx < box.x0 || lx > box.x1 || hy < box.y0 || ly > box.y1) {
    return false;
  }
  const auto square = corners(box);
  for (std::size_t i = 0; i < poly.size() && poly.size() >= 2; ++i) {
    const Vec edge = poly[(i + 1) % poly.size()] - poly[i];
    const Vec axis(-edge.y(), edge.x());
    if (axis.squaredNorm() == 0) {
      continue;
    }
    double pl = kInfinity, ph = -kInfinity, sl = kInfinity, sh = -kInfinity;
    for (const Vec& v : poly) {
      pl = std::min(pl, axis.dot(v));
      ph = std::max(ph, axis.dot(v));
    }
    for (const Vec& c : square) {
      sl = std::min(sl, axis.dot(c));
      sh = std::max(sh, axis.dot(c));
    }
    if (ph < sl || sh < pl) {
      return false;
    }
  }
  return true;
}

/// The exact distance between a convex vertex list (polygon, segment or point) and the box.
void convexToBox(std::span<const Vec> poly, const Box& box, double shrink, Nearest& best) {
  if (overlapsBox(poly, box)) {
    best.offer(0, clampToBox(poly.front(), box));
    return;
  }
  // Two disjoint convex sets are nearest at a vertex of one and a point of the other's boundary.
  for (const Vec& v : poly) {
    const Vec q = clampToBox(v, box);
    best.offer(std::max(0.0, (v - q).norm() - shrink), q);
  }
  if (poly.size() < 2) {
    return;
  }
  for (const Vec& c : corners(box)) {
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec p = nearestOnSegment(c, poly[i], poly[(i + 1) % poly.size()]);
      best.offer(std::max(0.0, (c - p).norm() - shrink), c);
    }
  }
}

/// An arc of the circle about `centre` through `from`, sweeping `angle` (signed, radians).
struct Arc {
  Vec centre;
  double radius = 0;
  double start = 0; // angle of `from` about the centre
  double angle = 0;

  Arc(const Vec& c, const Vec& from, double sweep)
      : centre(c), radius((from - c).norm()), start(std::atan2(from.y() - c.y(), from.x() - c.x())),
        angle(sweep) {}
  Vec at(double phi) const { return centre + radius * Vec(std::cos(phi), std::sin(phi)); }
  Vec end() const { return at(start + angle); }
  bool covers(double phi) const {
    if (std::abs(angle) >= 2 * std::numbers::pi) {
      return true;
    }
    const double turn = 2 * std::numbers::pi;
    double delta = angle >= 0 ? phi - start : start - phi;
    delta = std::fmod(delta, turn);
    if (delta < 0) {
      delta += turn;
    }
    return delta <= std::abs(angle);
  }
};

/// The exact distance between an arc and segment [a, b], less `shrink`. The obstacle's point
/// offered is `corner` when given (an obstacle corner's arc), else the segment's nearest point.
void arcToSegment(const Arc& arc, const Vec& a, const Vec& b, const Vec* corner, double shrink,
                  Nearest& best) {
  const auto offer = [&](double d, const Vec& /*onArc*/, const Vec& onSegment) {
    best.offer(std::max(0.0, d - shrink), corner != nullptr ? *corner : onSegment);
  };
  // The arc's ends against the segment.
  for (const Vec& e : {arc.at(arc.start), arc.end()}) {
    const Vec p = nearestOnSegment(e, a, b);
    offer((e - p).norm(), e, p);
  }
  if (arc.radius == 0) {
    return;
  }
  // The segment's ends against the arc (nearest along the radius, when the arc covers it).
  for (const Vec& q : {a, b}) {
    const Vec r = q - arc.centre;
    const double rn = r.norm();
    if (rn > 0 && arc.covers(std::atan2(r.y(), r.x()))) {
      offer(std::abs(rn - arc.radius), arc.centre + arc.radius * r / rn, q);
    }
  }
  // Interior points of both: where the line crosses the circle, or the circle's point nearest
  // the line (its foot must lie on the segment).
  const Vec ab = b - a;
  const double length = ab.norm();
  if (length == 0) {
    return;
  }
  const Vec u = ab / length;
  const double s = (arc.centre - a).dot(u);
  const Vec foot = a + s * u;
  const Vec toFoot = foot - arc.centre;
  const double h = toFoot.norm();
  if (h >= arc.radius) {
    if (h > 0 && s >= 0 && s <= length && arc.covers(std::atan2(toFoot.y(), toFoot.x()))) {
      offer(h - arc.radius, arc.centre + arc.radius * toFoot / h, foot);
    }
    return;
  }
  const double half = std::sqrt(arc.radius * arc.radius - h * h);
  for (double k : {-half, half}) {
    const Vec x = foot + k * u;
    const double sx = s + k;
    const Vec r = x - arc.centre;
    if (sx >= 0 && sx <= length && arc.covers(std::atan2(r.y(), r.x()))) {
      offer(0, x, x);
    }
  }
}

Vec rotate(const Vec& v, double yaw) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// The footprint's shapes placed at the motion's start (grid frame).
struct Placed {
  std::vector<std::vector<Vec>> polygons;
  std::vector<std::pair<Vec, double>> circles;
};

Placed place(const Footprint& footprint, const Pose2D& pose) {
  Placed out;
  const Vec origin(pose.x, pose.y);
  for (const ConvexPolygon2D& polygon : footprint.polygons()) {
    std::vector<Vec> placed;
    for (const Vec& v : polygon.vertices) {
      placed.push_back(origin + rotate(v, pose.yaw));
    }
    out.polygons.push_back(std::move(placed));
  }
  for (const Circle2D& circle : footprint.circles()) {
    out.circles.emplace_back(origin + rotate(circle.center, pose.yaw), circle.radius);
  }
  return out;
}

/// One motion, ready to be measured against many squares.
class MeasuredMotion {
public:
  MeasuredMotion(const Footprint& footprint, const Motion& motion)
      : motion_(motion), reach_(motion::circumscribedRadius(footprint)),
        start_(place(footprint, motion.from)) {
    if (motion.kind == Motion::Kind::Translation) {
      const Vec d(motion.dx, motion.dy);
      for (const auto& polygon : start_.polygons) {
        std::vector<Vec> both = polygon;
        for (const Vec& v : polygon) {
          both.push_back(v + d);
        }
        swept_.push_back(convexHull(std::move(both)).vertices);
      }
    }
  }

  /// A cheap lower bound of the distance to the square: the base origin's path's distance less
  /// the footprint's reach.
  double lowerBound(const Box& square) const {
    const Vec from(motion_.from.x, motion_.from.y);
    if (motion_.kind == Motion::Kind::Rotation) {
      return (from - clampToBox(from, square)).norm() - reach_;
    }
    Nearest n;
    const std::array<Vec, 2> path{from, from + Vec(motion_.dx, motion_.dy)};
    convexToBox(path, square, 0, n);
    return n.distance - reach_;
  }

  /// The box every footprint point stays in, grown by `by`.
  Box area(double by) const {
    const Pose2D end = motion_.at(1.0);
    const double r = reach_ + by;
    return {std::min(motion_.from.x, end.x) - r, std::min(motion_.from.y, end.y) - r,
            std::max(motion_.from.x, end.x) + r, std::max(motion_.from.y, end.y) + r};
  }

  void measure(const Box& square, Nearest& best) const {
    if (motion_.kind == Motion::Kind::Translation) {
      const Vec d(motion_.dx, motion_.dy);
      for (const auto& hull : swept_) {
        convexToBox(hull, square, 0, best);
      }
      for (const auto& [centre, radius] : start_.circles) {
        const std::array<Vec, 2> path{centre, centre + d};
        convexToBox(path, square, radius, best);
      }
      return;
    }
    const Vec c(motion_.from.x, motion_.from.y);
    const double angle = motion_.angle;
    const auto edges = corners(square);
    for (const auto& polygon : start_.polygons) {
      if (overlapsBox(polygon, square)) {
        best.offer(0, clampToBox(polygon.front(), square));
        continue;
      }
      // Disjoint at the start, so nearest (or first touching) at a vertex against an edge.
      for (const Vec& v : polygon) {
        const Arc arc(c, v, angle);
        for (std::size_t i = 0; i < 4; ++i) {
          arcToSegment(arc, edges[i], edges[(i + 1) % 4], nullptr, 0, best);
        }
      }
      for (const Vec& q : edges) {
        // In the robot's frame the corner turns the other way about the same centre.
        const Arc arc(c, q, -angle);
        for (std::size_t i = 0; i < polygon.size(); ++i) {
          arcToSegment(arc, polygon[i], polygon[(i + 1) % polygon.size()], &q, 0, best);
        }
      }
    }
    for (const auto& [centre, radius] : start_.circles) {
      Nearest around;
      const std::array<Vec, 1> point{centre};
      convexToBox(point, square, 0, around);
      if (around.distance <= radius) {
        best.offer(0, around.obstacle);
        continue;
      }
      const Arc arc(c, centre, angle);
      for (std::size_t i = 0; i < 4; ++i) {
        arcToSegment(arc, edges[i], edges[(i + 1) % 4], nullptr, radius, best);
      }
    }
  }

private:
  Motion motion_;
  double reach_;
  Placed start_;
  std::vector<std::vector<Vec>> swept_; // translation: each polygon's swept hull
};

/// Measures one motion against the occupied cells within `cap` of it, improving `best`.
void measureMotion(const OccupancyGrid& map, const Footprint& footprint, const Motion& motion,
                   Nearest& best) {
  if (footprint.empty()) {
    return;
  }
  const MeasuredMotion measured(footprint, motion);
  const double res = map.resolution();
  struct Candidate {
    double bound;
    Box square;
  };
  std::vector<Candidate> candidates;
  for (double search : {kNearSearch, kMarginRange}) {
    const double radius = std::min(search, best.distance);
    const Box area = measured.area(radius);
    const Cell low = motion::cellOf(map, area.x0, area.y0);
    const Cell high = motion::cellOf(map, area.x1, area.y1);
    candidates.clear();
    for (int y = std::max(low.y, 0); y <= std::min(high.y, map.height() - 1); ++y) {
      for (int x = std::max(low.x, 0); x <= std::min(high.x, map.width() - 1); ++x) {
        if (motion::classifyValue(map[{x, y}]) != motion::CellClass::Occupied) {
          continue;
        }
        const Box square{x * res, y * res, (x + 1) * res, (y + 1) * res};
        const double bound = measured.lowerBound(square);
        if (bound <= std::min(radius, best.distance)) {
          candidates.push_back({bound, square});
        }
      }
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.bound < b.bound; });
    for (const Candidate& c : candidates) {
      if (c.bound >= best.distance) {
        break;
      }
      measured.measure(c.square, best);
    }
    // Every cell within `radius` of the motion lay in the box: nothing farther can be nearer.
    if (best.distance <= radius) {
      return;
    }
  }
}

std::optional<ClearanceMargin> answer(const OccupancyGrid& map, const Nearest& best) {
  if (!(best.distance <= kMarginRange)) {
    return std::nullopt;
  }
  const Pose2D at = motion::toMapFrame(map, {best.obstacle.x(), best.obstacle.y(), 0});
  return ClearanceMargin{best.distance, {at.x, at.y}};
}

} // namespace

std::optional<ClearanceMargin> straightMargin(const OccupancyGrid& map, const Footprint& footprint,
                                              Pose2D start, double signedDistance) {
  Nearest best;
  measureMotion(map, footprint,
                gridTranslation(map, start, std::cos(start.yaw) * signedDistance,
                                std::sin(start.yaw) * signedDistance),
                best);
  return answer(map, best);
}

std::optional<ClearanceMargin> rotationMargin(const OccupancyGrid& map, const Footprint& footprint,
                                              Pose2D start, double signedAngle) {
  Nearest best;
  measureMotion(map, footprint, gridRotation(map, start, signedAngle), best);
  return answer(map, best);
}

std::optional<ClearanceMargin> pathMargin(const OccupancyGrid& map, const Footprint& footprint,
                                          const std::vector<Pose2D>& path) {
  Nearest best;
  if (path.empty()) {
    return std::nullopt;
  }
  Pose2D pose = path.front();
  if (path.size() == 1) {
    measureMotion(map, footprint, gridTranslation(map, pose, 0, 0), best);
  }
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Pose2D& next = path[i];
    // The simulator's legs (Simulator::driveAlong): translate at the current yaw, then turn.
    if (std::hypot(next.x - pose.x, next.y - pose.y) > 1e-9) {
      measureMotion(map, footprint, gridTranslation(map, pose, next.x - pose.x, next.y - pose.y),
                    best);
    }
    const double delta = turnBetween(pose.yaw, next.yaw);
    if (std::abs(delta) > 1e-9) {
      measureMotion(map, footprint, gridRotation(map, {next.x, next.y, pose.yaw}, delta), best);
    }
    pose = next;
  }
  return answer(map, best);
}

double roundedDownToMillimetre(double metres) {
  return std::floor(metres * 1000.0 + 1e-9) / 1000.0;
}

} // namespace rcl::verifier
