#pragma once
// Motion checks of the robot base against an occupancy grid (spec section 8): a straight drive
// (forward/backward), a turn in place (turnleft/turnright), a holonomic step and a single pose.
//
// Exact, not sampled (swept_footprint.h): a motion is Free when the padded footprint, moving
// continuously, stays farther than a nanometre (motion::kContactTolerance) from the closed
// square of every blocked cell. This is the one notion of "free" in rcl: the runtime checks use
// it on the robot's map, the planner's proofs are never looser than it (README.md here), and
// the simulator uses it on the truth map as its collision oracle, so a motion the verifier
// passed can only be reported as a collision when the truth differs from what the robot knew.
//
// A blocked motion stops at its first contact: safeAmount is the travel up to it less one step
// (a quarter cell of travel of the farthest footprint point), so the pose there is free with
// room to spare. Contacts within that step of the first one count as met together: an occupied
// cell wins over a cell outside the map, which wins over an unknown one (a known obstacle is the
// definite news). Cell values: 0 free, >= 100 occupied, negative or 1..99 unknown
// (motion/cell_class.h). With Belief::Optimistic only occupied cells and the outside block.

#include "motion/belief.h"
#include "world/footprint.h"
#include "world/occupancy_grid.h"
#include "world/pose2d.h"

#include <string_view>

namespace rcl::verifier {

struct SweepResult {
  enum class Verdict { Free, Collision, Unknown, OutOfMap };
  Verdict verdict = Verdict::Free;
  /// How far (metres for straight, radians for rotation; never negative) the robot can go
  /// before the first contact; the whole amount when Free. Short of the contact by one step
  /// (a quarter cell of travel of the farthest footprint point) or less at the start.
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
                          double signedDistance, Belief belief = Belief::Pessimistic);
/// Turns in place by `signedAngle` radians (counter-clockwise positive).
SweepResult sweepRotation(const OccupancyGrid& map, const Footprint& footprint, Pose2D start,
                          double signedAngle, Belief belief = Belief::Pessimistic);
/// Translates from `start` to `to` at the start yaw (a holonomic step; the planner's links).
SweepResult sweepSegment(const OccupancyGrid& map, const Footprint& footprint, Pose2D start,
                         Point2 to, Belief belief = Belief::Pessimistic);
/// One pose. safeAmount is 0.
SweepResult checkPose(const OccupancyGrid& map, const Footprint& footprint, Pose2D pose,
                      Belief belief = Belief::Pessimistic);

/// The turn in place from yaw `from` to yaw `to` the shorter way, in (-pi, pi]: how every turn
/// of a planned path is taken, by the planner that proves it and the simulator that drives it.
double turnBetween(double from, double to);

std::string_view toString(SweepResult::Verdict verdict);

} // namespace rcl::verifier
