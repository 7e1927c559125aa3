#pragma once
// Motion checks of the robot base against an occupancy grid (spec section 8): a straight drive
// (forward/backward), a turn in place (turnleft/turnright) and a single pose.
//
// The footprint is the padded one (RobotModel::paddedFootprint). Poses are sampled along the
// motion so that no footprint point moves more than a quarter cell between samples, and each
// sample is tested with the footprint grown by half that step (an eighth of a cell): every
// point the moving footprint covers lies within half a step of a sample's footprint, so a
// motion reported Free is free in between the samples too. Each non-free cell near a sample is
// tested with FCL (the cell as a box, the footprint as prisms and cylinders).
//
// Cells are read in order along the motion: the first sample that meets a non-free cell
// decides. Within that sample an occupied cell wins over a cell outside the map, which wins
// over an unknown one (all were met within one step; a known obstacle is the definite news).
// Cell values: 0 free, >= 100 occupied, negative or 1..99 unknown (motion/cell_class.h).

#include "world/footprint.h"
#include "world/occupancy_grid.h"
#include "world/pose2d.h"

namespace rcl::verifier {

struct SweepResult {
  enum class Verdict { Free, Collision, Unknown, OutOfMap };
  Verdict verdict = Verdict::Free;
  /// How far (metres for straight, radians for rotation; never negative) the robot can go
  /// before the first blocked pose; the whole amount when Free. Conservative by at most one
  /// sample step (a quarter cell) plus the eighth-cell growth.
  double safeAmount = 0;
  /// Map-frame centre of the first occupied / unknown / outside cell met (Free: unset).
  Point2 contact{};
  /// The pose at the end of the full motion (whatever the verdict).
  Pose2D end{};
  /// The pose at safeAmount: where the robot would stop short of the contact.
  Pose2D lastFree{};
};

/// Drives `signedDistance` metres along the heading (negative: backward).
SweepResult sweepStraight(const OccupancyGrid& map, const Footprint& footprint, Pose2D start,
                          double signedDistance);
/// Turns in place by `signedAngle` radians (counter-clockwise positive).
SweepResult sweepRotation(const OccupancyGrid& map, const Footprint& footprint, Pose2D start,
                          double signedAngle);
/// Translates from `start` to `to` at the start yaw (a holonomic step; the planner's links).
SweepResult sweepSegment(const OccupancyGrid& map, const Footprint& footprint, Pose2D start,
                         Point2 to);
/// One pose, tested exactly (no growth). safeAmount is 0.
SweepResult checkPose(const OccupancyGrid& map, const Footprint& footprint, Pose2D pose);

const char* toString(SweepResult::Verdict verdict);

} // namespace rcl::verifier
