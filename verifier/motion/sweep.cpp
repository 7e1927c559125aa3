#include "motion/sweep.h"

#include "motion/cell_class.h"
#include "motion/footprint_geometry.h"
#include "motion/grid_frame.h"
#include "motion/grid_motion.h"
#include "motion/swept_footprint.h"
#include "support/enum_names.h"

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace rcl::verifier {
namespace {

using motion::CellClass;

// A blocked motion stops this many cells of travel of the farthest footprint point short of
// its first contact, and contacts this close after the first one count as met together.
constexpr double kStepCells = 0.25;

SweepResult::Verdict verdictOf(CellClass c) {
  switch (c) {
  case CellClass::Occupied:
    return SweepResult::Verdict::Collision;
  case CellClass::Outside:
    return SweepResult::Verdict::OutOfMap;
  case CellClass::Unknown:
    return SweepResult::Verdict::Unknown;
  case CellClass::Free:
    break;
  }
  return SweepResult::Verdict::Free;
}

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

void requireFinite(std::initializer_list<double> values, const char* what) {
  for (double v : values) {
    if (!std::isfinite(v)) {
      throw std::invalid_argument(std::string(what) + ": pose and amount must be finite");
    }
  }
}

// The earliest contact of each cell class; ties go to the cell nearest the start.
struct Contacts {
  struct First {
    double t = std::numeric_limits<double>::infinity();
    Cell cell{};
    double distance = 0;
  };
  First byRank[4];

  double first() const { return std::min({byRank[1].t, byRank[2].t, byRank[3].t}); }
};

// Every blocked cell that meets `area` is tested exactly against the moving footprint.
void scan(const OccupancyGrid& map, const motion::SweptFootprint& swept, const motion::Box& area,
          Belief belief, Point2 start, Contacts& contacts) {
  const double res = map.resolution();
  const Cell low = motion::cellOf(map, area.x0, area.y0);
  const Cell high = motion::cellOf(map, area.x1, area.y1);
  for (int y = low.y; y <= high.y; ++y) {
    for (int x = low.x; x <= high.x; ++x) {
      const CellClass cls = motion::classifyCell(map, {x, y});
      if (!motion::isBlocked(cls, belief)) {
        continue;
      }
      const auto t = swept.firstContact(x * res, y * res, res);
      if (!t) {
        continue;
      }
      Contacts::First& best = contacts.byRank[rank(cls)];
      const double distance = std::hypot((x + 0.5) * res - start.x, (y + 0.5) * res - start.y);
      if (*t < best.t || (*t == best.t && distance < best.distance)) {
        best = {*t, {x, y}, distance};
      }
    }
  }
}

// A motion given in the grid frame, with `pose(t)` its map-frame poses for t in [0, 1]; `amount`
// is what safeAmount measures (metres or radians), `travel` how far the farthest footprint point
// moves (metres).
SweepResult sweep(const OccupancyGrid& map, const Footprint& footprint,
                  const motion::Motion& motion, const std::function<Pose2D(double)>& pose,
                  double amount, double travel, Belief belief) {
  SweepResult result;
  result.end = pose(1.0);
  result.lastFree = result.end;
  result.safeAmount = amount;
  if (footprint.empty()) {
    return result;
  }
  const motion::SweptFootprint swept(footprint, motion, motion::kContactTolerance);
  const double step = travel > 0 ? kStepCells * map.resolution() / travel : 1.0;
  const Point2 start{motion.from.x, motion.from.y};
  Contacts contacts;
  if (motion.kind == motion::Motion::Kind::Rotation || travel == 0) {
    scan(map, swept, swept.bounds(), belief, start, contacts);
  } else {
    // Along a straight motion, pieces about a footprint long, in order: once the pieces seen
    // cover every time up to a step past the first contact found, no later cell can change
    // the answer, so a long drive toward a near wall looks only at the cells near the robot.
    const double reach = motion::circumscribedRadius(footprint) + motion::kContactTolerance;
    const double pieceLength = std::max(reach, map.resolution());
    const double pieces = std::ceil(travel / pieceLength);
    for (double k = 0; k < pieces; ++k) {
      const double t0 = k / pieces;
      const double t1 = (k + 1) / pieces;
      const Pose2D a = motion.at(t0);
      const Pose2D b = motion.at(t1);
      scan(map, swept,
           {std::min(a.x, b.x) - reach, std::min(a.y, b.y) - reach, std::max(a.x, b.x) + reach,
            std::max(a.y, b.y) + reach},
           belief, start, contacts);
      if (contacts.first() + step <= t1) {
        break;
      }
    }
  }
  const double first = contacts.first();
  if (!std::isfinite(first)) {
    return result;
  }
  int worst = 1;
  for (int r = 3; r >= 1; --r) {
    if (contacts.byRank[r].t <= first + step) {
      worst = r;
      break;
    }
  }
  const CellClass classes[4] = {CellClass::Free, CellClass::Unknown, CellClass::Outside,
                                CellClass::Occupied};
  result.verdict = verdictOf(classes[worst]);
  result.contact = map.cellCenter(contacts.byRank[worst].cell);
  const double tSafe = std::max(0.0, first - step);
  result.safeAmount = tSafe * amount;
  result.lastFree = pose(tSafe);
  return result;
}

} // namespace

SweepResult sweepStraight(const OccupancyGrid& map, const Footprint& footprint, Pose2D start,
                          double signedDistance, Belief belief) {
  requireFinite({start.x, start.y, start.yaw, signedDistance}, "sweepStraight");
  const double dx = std::cos(start.yaw) * signedDistance;
  const double dy = std::sin(start.yaw) * signedDistance;
  return sweep(
      map, footprint, motion::gridTranslation(map, start, dx, dy),
      [&](double t) {
        return Pose2D{start.x + t * dx, start.y + t * dy, start.yaw};
      },
      std::abs(signedDistance), std::abs(signedDistance), belief);
}

SweepResult sweepSegment(const OccupancyGrid& map, const Footprint& footprint, Pose2D start,
                         Point2 to, Belief belief) {
  requireFinite({start.x, start.y, start.yaw, to.x, to.y}, "sweepSegment");
  const double dx = to.x - start.x;
  const double dy = to.y - start.y;
  const double length = std::hypot(dx, dy);
  return sweep(
      map, footprint, motion::gridTranslation(map, start, dx, dy),
      [&](double t) {
        return Pose2D{start.x + t * dx, start.y + t * dy, start.yaw};
      },
      length, length, belief);
}

SweepResult sweepRotation(const OccupancyGrid& map, const Footprint& footprint, Pose2D start,
                          double signedAngle, Belief belief) {
  requireFinite({start.x, start.y, start.yaw, signedAngle}, "sweepRotation");
  // Beyond a full turn no new pose is met: test at most one turn, report the whole amount.
  const double turn = std::min(std::abs(signedAngle), 2 * std::numbers::pi);
  const double sign = signedAngle < 0 ? -1.0 : 1.0;
  const motion::Motion motion = motion::gridRotation(map, start, signedAngle);
  SweepResult result = sweep(
      map, footprint, motion,
      [&](double t) {
        return Pose2D{start.x, start.y, start.yaw + sign * t * turn};
      },
      turn, turn * motion::circumscribedRadius(footprint), belief);
  result.end = {start.x, start.y, start.yaw + signedAngle};
  if (result.verdict == SweepResult::Verdict::Free) {
    result.safeAmount = std::abs(signedAngle);
    result.lastFree = result.end;
  }
  return result;
}

SweepResult checkPose(const OccupancyGrid& map, const Footprint& footprint, Pose2D pose,
                      Belief belief) {
  requireFinite({pose.x, pose.y, pose.yaw}, "checkPose");
  SweepResult result = sweep(
      map, footprint, motion::Motion::stay(motion::toGridFrame(map, pose)),
      [&](double) { return pose; }, 0.0, 0.0, belief);
  return result;
}

double turnBetween(double from, double to) {
  return motion::wrapAngle(to - from);
}

std::string_view toString(SweepResult::Verdict verdict) {
  static constexpr std::string_view kNames[] = {"free", "collision", "unknown", "out of map"};
  return enumName<SweepResult::Verdict::OutOfMap>(verdict, kNames);
}

} // namespace rcl::verifier
