#pragma once
// goto and approach (spec section 8): is a pose reachable by a collision-free path of the
// padded footprint through known free space? The verdict is sound and complete at grid
// resolution (README.md in this folder gives the argument):
//   1. the goal pose itself, with its yaw, is tested exactly (checkPose);
//   2. A* over the cells clear of the footprint's circumscribed disk: a path there is free at
//      any yaw, so finding one proves "Reachable";
//   3. no path even over the cells clear of the inscribed disk proves "Unreachable": every
//      lattice pose in any other cell overlaps an obstacle whatever its yaw;
//   4. in between (a doorway narrower than the circumscribed but wider than the inscribed
//      footprint), an (x, y, yaw) lattice search decides (lattice.h).
// Unknown cells are not traversable. When the goal is in unknown space or reachable only
// through it, the same search with unknown counted as free gives a path whose last known-free
// pose is the exploration step.
// Clearance fields and regions are cached per map version (map_cache.h): the first goto on a
// map pays O(cells) (about 20 ms at 2000 x 2000), the next ones only the search.
// Every search spends a budget (search_budget.h); when it runs out first the verdict is
// Undecided ("search budget exhausted"), never a guess.
//
// Paths: consecutive poses either share a position (a turn in place) or a yaw (a straight
// move at that yaw). On cells clear of the circumscribed disk the robot drives forward along
// the path; through a tight doorway the lattice may ask for a step at a fixed yaw that is not
// the direction of travel, and the links from the real start and goal poses to their cell
// centres are such steps too (under a cell long): the path assumes a base that can make them
// (holonomic, or a controller that approximates them within the footprint margin).

#include "motion/search_budget.h"
#include "motion/sweep.h"
#include "world/world.h"

#include <optional>
#include <string>
#include <vector>

namespace rcl::verifier {

struct PlanResult {
  enum class Verdict {
    Reachable,
    GoalOutsideMap,
    GoalBlocked,
    GoalUnknown,
    Unreachable,
    Undecided // the search budget ran out (or its stop hook fired) before a verdict
  };
  Verdict verdict = Verdict::Unreachable;
  std::vector<Pose2D> path; // start..goal when Reachable (map frame)
  /// GoalUnknown: the exploration step I*, the last known-free pose on a path to the goal
  /// through unknown space (the start itself when the first step is already unknown).
  std::optional<Pose2D> exploreTarget;
  /// GoalBlocked / Unreachable: the reachable free pose closest to the goal, facing it.
  std::optional<Pose2D> nearestReachable;
  /// GoalBlocked: an occupied cell under the goal footprint (its centre). GoalOutsideMap with
  /// the goal point on the map: a cell past the map's edge the footprint there reaches.
  Point2 blockedAt{};
  /// GoalOutsideMap: whether the goal point itself lies on the map (then only the footprint
  /// at the goal crosses the map's edge).
  bool goalPointOnMap = false;
  std::string method; // "A*", "lattice (x, y, yaw)", "goal check", ... for messages
  std::string reason; // one sentence for a message: why this verdict
};

/// Throws std::invalid_argument for non-finite poses. Spends `budget`; without one, a fresh
/// default budget.
PlanResult planPath(const OccupancyGrid& map, const Footprint& footprint, Pose2D start, Pose2D goal,
                    SearchBudget& budget);
PlanResult planPath(const OccupancyGrid& map, const Footprint& footprint, Pose2D start,
                    Pose2D goal);

/// approach "obj": a pose facing the object's box, square to one of its sides, with the
/// footprint's front `standoff` metres from the box, reachable from `start`. Sides are tried
/// nearest first, each from its middle outward along the side. All candidates share one
/// budget, and what a failed search proved (everything reachable from the start) is reused
/// by the next candidate instead of being searched again.
struct ApproachResult {
  std::optional<Pose2D> pose; // nullopt: no such pose is reachable (see plan and reason)
  PlanResult plan;            // the plan to pose, or the most useful failure
  std::string reason;
};
ApproachResult planApproach(const OccupancyGrid& map, const Footprint& footprint, Pose2D start,
                            const WorldObject& object, double standoff, SearchBudget& budget);
ApproachResult planApproach(const OccupancyGrid& map, const Footprint& footprint, Pose2D start,
                            const WorldObject& object, double standoff = 0.3);

std::string_view toString(PlanResult::Verdict verdict);

} // namespace rcl::verifier
