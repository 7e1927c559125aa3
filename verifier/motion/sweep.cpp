#include "motion/sweep.h"

#include "motion/grid_frame.h"
#include "motion/pose_checker.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

namespace rcl::verifier {
namespace {

using motion::CellClass;

// No footprint point moves more than this many cells between two samples.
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

void requireFinite(std::initializer_list<double> values, const char* what) {
  for (double v : values) {
    if (!std::isfinite(v)) {
      throw std::invalid_argument(std::string(what) + ": pose and amount must be finite");
    }
  }
}

// Samples a motion given as pose(t), t in [0, 1], at `samples` + 1 evenly spaced t; `amount`
// is what safeAmount measures (metres or radians). Samples are checked with the footprint
// grown by half a step.
SweepResult sweep(const OccupancyGrid& map, const Footprint& footprint,
                  const std::function<Pose2D(double)>& pose, double amount, long samples) {
  SweepResult result;
  result.end = pose(1.0);
  result.lastFree = pose(0.0);
  result.safeAmount = amount;
  const Footprint grown = footprint.inflated(kStepCells * map.resolution() / 2);
  const motion::PoseChecker checker(map, samples == 0 ? footprint : grown);
  for (long i = 0; i <= samples; ++i) {
    const double t = samples == 0 ? 0.0 : static_cast<double>(i) / samples;
    const Pose2D here = pose(t);
    const motion::PoseHit hit = checker.check(motion::toGridFrame(map, here));
    if (!hit.blocked) {
      continue;
    }
    result.verdict = verdictOf(hit.cls);
    result.contact = map.cellCenter(hit.cell);
    const double tSafe = i == 0 ? 0.0 : static_cast<double>(i - 1) / samples;
    result.safeAmount = tSafe * amount;
    result.lastFree = pose(tSafe);
    return result;
  }
  result.lastFree = result.end;
  return result;
}

long sampleCount(double displacement, double resolution) {
  // A drive off the map stops at the first sample outside it, so a huge distance costs no
  // more than the map's extent; the cap only bounds a pathological call.
  constexpr double kMaxSamples = 1e8;
  return static_cast<long>(
      std::min(kMaxSamples, std::ceil(displacement / (kStepCells * resolution))));
}

} // namespace

SweepResult sweepStraight(const OccupancyGrid& map, const Footprint& footprint, Pose2D start,
                          double signedDistance) {
  requireFinite({start.x, start.y, start.yaw, signedDistance}, "sweepStraight");
  const double dx = std::cos(start.yaw) * signedDistance;
  const double dy = std::sin(start.yaw) * signedDistance;
  return sweep(
      map, footprint,
      [&](double t) {
        return Pose2D{start.x + t * dx, start.y + t * dy, start.yaw};
      },
      std::abs(signedDistance), sampleCount(std::abs(signedDistance), map.resolution()));
}

SweepResult sweepSegment(const OccupancyGrid& map, const Footprint& footprint, Pose2D start,
                         Point2 to) {
  requireFinite({start.x, start.y, start.yaw, to.x, to.y}, "sweepSegment");
  const double dx = to.x - start.x;
  const double dy = to.y - start.y;
  const double length = std::hypot(dx, dy);
  return sweep(
      map, footprint,
      [&](double t) {
        return Pose2D{start.x + t * dx, start.y + t * dy, start.yaw};
      },
      length, sampleCount(length, map.resolution()));
}

SweepResult sweepRotation(const OccupancyGrid& map, const Footprint& footprint, Pose2D start,
                          double signedAngle) {
  requireFinite({start.x, start.y, start.yaw, signedAngle}, "sweepRotation");
  // Beyond a full turn no new pose is met: sample at most one turn, report the whole amount.
  const double turn = std::min(std::abs(signedAngle), 2 * std::numbers::pi);
  const double arc = turn * footprint.boundingRadius();
  const long samples = sampleCount(arc, map.resolution());
  const double sign = signedAngle < 0 ? -1.0 : 1.0;
  SweepResult result = sweep(
      map, footprint,
      [&](double t) {
        return Pose2D{start.x, start.y, start.yaw + sign * t * turn};
      },
      turn, samples);
  result.end = {start.x, start.y, start.yaw + signedAngle};
  if (result.verdict == SweepResult::Verdict::Free) {
    result.safeAmount = std::abs(signedAngle);
    result.lastFree = result.end;
  }
  return result;
}

SweepResult checkPose(const OccupancyGrid& map, const Footprint& footprint, Pose2D pose) {
  requireFinite({pose.x, pose.y, pose.yaw}, "checkPose");
  SweepResult result = sweep(
      map, footprint, [&](double) { return pose; }, 0.0, 0);
  return result;
}

const char* toString(SweepResult::Verdict verdict) {
  switch (verdict) {
  case SweepResult::Verdict::Free:
    return "free";
  case SweepResult::Verdict::Collision:
    return "collision";
  case SweepResult::Verdict::Unknown:
    return "unknown";
  case SweepResult::Verdict::OutOfMap:
    return "out of map";
  }
  return "?";
}

} // namespace rcl::verifier
