// Base motion checks: forward/backward, turnleft/turnright, goto and approach, against the
// SLAM map in the runtime data, with the padded footprint (motion/sweep.h, motion/planner.h).
#include "motion/clearance_margin.h"
#include "motion/planner.h"
#include "motion/sweep.h"
#include "runtime/check_support.h"
#include "runtime/runtime_codes.h"
#include "sema/types.h"

#include <cmath>
#include <numbers>

namespace rcl::verifier {

namespace {

/// An error with the place it happened (VerificationResult::errorAt), which the picture marks.
CheckOutcome errorOutcomeAt(Diagnostic diagnostic, Point2 at) {
  CheckOutcome out = errorOutcome(std::move(diagnostic));
  out.errorAt = at;
  return out;
}

std::string degreesText(double radians) {
  return formatNumber(std::round(std::abs(toDegrees(radians)) * 10) / 10) + "°";
}

/// R102: the planner's budget ran out before it decided `what` (a warning: nothing is known
/// to be wrong, and nothing is verified from here on).
CheckOutcome undecidedOutcome(const CommandSite& site, const RuntimeData& data,
                              const std::string& what, const PlanResult& plan) {
  const std::string why = plan.reason.empty() ? "undecided: search budget exhausted" : plan.reason;
  Diagnostic d = runtimeError(codes::SearchBudget, site.node->range,
                              "'" + site.text + "': " + why + ", before the planner found a " +
                                  "collision-free path to " + what +
                                  " or proved there is none; verification stops here",
                              data);
  d.severity = Severity::Warning;
  d.hint = "nothing is known to be wrong; to verify further, give a target on the way first "
           "(a goto to a pose nearer the robot), so that each search is shorter";
  CheckOutcome out;
  out.verdict = CheckOutcome::Verdict::Undecided;
  out.reason = "the planner's search budget ran out before it decided '" + site.text + "'";
  out.error = std::move(d);
  return out;
}

/// The reachable free pose nearest a goal, as hint text and a goto fix-it.
void addNearestPoseRepair(const CommandSite& site, Diagnostic& d, const PlanResult& plan,
                          std::string_view what) {
  if (!plan.nearestReachable) {
    d.hint = std::string(what) + "; pick a target in known free space the robot can reach";
    return;
  }
  const std::string statement = gotoStatement(*plan.nearestReachable);
  d.hint = std::string(what) + "; the nearest reachable free pose is " +
           formatPoint(plan.nearestReachable->x, plan.nearestReachable->y) + ": " + statement;
  if (site.info.name == "goto") {
    std::string args = statement.substr(5, statement.size() - 6); // "x, y, yaw"
    if (auto fix = replaceLiteralArguments(site, args, "Go to the nearest reachable pose")) {
      d.fixes.push_back(*fix);
    }
  }
}

/// A free straight move or turn: the robot sweeps from where it stands to `end`, keeping
/// `clearance` from the known obstacles.
CheckOutcome sweptTo(RuntimeData& data, const Pose2D& end,
                     std::optional<ClearanceMargin> clearance) {
  CheckOutcome out;
  out.path = {data.pose, end};
  out.clearance = clearance;
  data.pose = end;
  return out;
}

} // namespace

CheckOutcome checkStraight(const CommandSite& site, RuntimeData& data, double signedDistance) {
  const Footprint& footprint = site.world.robot.paddedFootprint;
  const SweepResult sweep = sweepStraight(data.map, footprint, data.pose, signedDistance);
  const double distance = std::abs(signedDistance);
  switch (sweep.verdict) {
  case SweepResult::Verdict::Free:
    return sweptTo(data, sweep.end, straightMargin(data.map, footprint, data.pose, signedDistance));
  case SweepResult::Verdict::Collision: {
    std::string message = "'" + site.text + "' collides with an obstacle after " +
                          formatMetres(sweep.safeAmount) + " m at " +
                          formatPoint(sweep.contact.x, sweep.contact.y);
    Diagnostic d = runtimeError(codes::Collision, site.node->range, message, data);
    if (sweep.safeAmount >= 0.01) {
      const std::string safe = safeMetres(sweep.safeAmount);
      d.hint = "the largest safe distance is " + safe + " m: " + site.info.name + " " + safe + ";";
      if (auto fix = replaceLiteralArgument(site, 0, safe, "Drive " + safe + " m instead")) {
        d.fixes.push_back(*fix);
      }
    } else {
      d.hint = "the robot cannot " + site.info.name +
               " here at all; turn first, or use goto "
               "to a free pose";
    }
    return errorOutcomeAt(std::move(d), sweep.contact);
  }
  case SweepResult::Verdict::Unknown: {
    // I*: as far along the line as the known map allows, when that is anywhere; otherwise
    // the nearest reachable known pose toward the end of the motion.
    std::optional<Pose2D> target;
    if (sweep.safeAmount >= 0.05) {
      target = sweep.lastFree;
    } else {
      const PlanResult plan = planPath(data.map, footprint, data.pose, sweep.end, site.budget);
      if (plan.verdict == PlanResult::Verdict::Undecided) {
        return undecidedOutcome(site, data, "a known pose toward the end of the motion", plan);
      }
      target = plan.exploreTarget;
    }
    const std::string reason = "'" + site.text + "' drives into unknown space after " +
                               formatMetres(sweep.safeAmount) + " m of " + formatMetres(distance) +
                               " m";
    if (!target) {
      CheckOutcome out;
      out.verdict = CheckOutcome::Verdict::Explore;
      out.reason = reason + "; no known free pose toward it is reachable";
      return out;
    }
    return exploreOutcome(site, *target, sweep.end, reason);
  }
  case SweepResult::Verdict::OutOfMap:
    break;
  }
  Diagnostic d =
      runtimeError(codes::OutsideMap, site.node->range,
                   "'" + site.text + "' leaves the map after " + formatMetres(sweep.safeAmount) +
                       " m at " + formatPoint(sweep.contact.x, sweep.contact.y),
                   data);
  const std::string safe = safeMetres(sweep.safeAmount);
  d.hint = "drive at most " + safe + " m";
  if (auto fix = replaceLiteralArgument(site, 0, safe, "Drive " + safe + " m instead")) {
    d.fixes.push_back(*fix);
  }
  return errorOutcomeAt(std::move(d), sweep.contact);
}

CheckOutcome checkTurn(const CommandSite& site, RuntimeData& data, double signedDegrees) {
  const Footprint& footprint = site.world.robot.paddedFootprint;
  const SweepResult sweep = sweepRotation(data.map, footprint, data.pose, toRadians(signedDegrees));
  switch (sweep.verdict) {
  case SweepResult::Verdict::Free:
    return sweptTo(data, sweep.end,
                   rotationMargin(data.map, footprint, data.pose, toRadians(signedDegrees)));
  case SweepResult::Verdict::Unknown:
    // The robot sees round itself while it turns; exploring from where it stands reveals
    // the cells the turn needs.
    return exploreOutcome(site, data.pose, sweep.end,
                          "'" + site.text + "' sweeps over unknown cells near " +
                              formatPoint(sweep.contact.x, sweep.contact.y));
  case SweepResult::Verdict::Collision:
  case SweepResult::Verdict::OutOfMap:
    break;
  }
  const bool outside = sweep.verdict == SweepResult::Verdict::OutOfMap;
  Diagnostic d = runtimeError(
      outside ? codes::OutsideMap : codes::Collision, site.node->range,
      "'" + site.text + "' " + (outside ? "swings the robot out of the map" : "hits an obstacle") +
          " after " + degreesText(sweep.safeAmount) + " at " +
          formatPoint(sweep.contact.x, sweep.contact.y),
      data);
  const double safeDegrees = std::floor(std::abs(toDegrees(sweep.safeAmount)));
  if (safeDegrees >= 1) {
    const std::string safe = formatNumber(safeDegrees);
    d.hint = "the robot can turn at most " + safe + "° here: " + site.info.name + " " + safe +
             "; or move away from the obstacle first";
    if (auto fix = replaceLiteralArgument(site, 0, safe, "Turn " + safe + "° instead")) {
      d.fixes.push_back(*fix);
    }
  } else {
    d.hint = "the robot is too close to the obstacle to turn; back away from it first";
  }
  return errorOutcomeAt(std::move(d), sweep.contact);
}

namespace {

CheckOutcome planTo(const CommandSite& site, RuntimeData& data, Pose2D goal, const PlanResult& plan,
                    const std::string& what) {
  switch (plan.verdict) {
  case PlanResult::Verdict::Reachable: {
    CheckOutcome out;
    out.path = plan.path.empty() ? std::vector<Pose2D>{data.pose, goal} : plan.path;
    out.clearance = pathMargin(data.map, site.world.robot.paddedFootprint, out.path);
    data.pose = goal;
    return out;
  }
  case PlanResult::Verdict::GoalUnknown: {
    const std::string reason = what + " lies in unknown space";
    if (plan.exploreTarget) {
      CheckOutcome out = exploreOutcome(site, *plan.exploreTarget, goal, reason);
      out.explore->path = plan.path;
      return out;
    }
    Diagnostic d = runtimeError(
        codes::Unreachable, site.node->range,
        "'" + site.text + "': " + reason + " and no known free pose toward it is reachable", data);
    d.hint = "pick a target the robot can reach through known free space";
    return errorOutcomeAt(std::move(d), Point2{goal.x, goal.y});
  }
  case PlanResult::Verdict::GoalOutsideMap: {
    if (plan.goalPointOnMap) {
      // The point is on the map; the robot standing there is not.
      Diagnostic d =
          runtimeError(codes::OutsideMap, site.node->range,
                       "'" + site.text + "': " + what + " " + formatPoint(goal.x, goal.y) +
                           " is on the map, but the robot's footprint there reaches "
                           "past the map's edge (near " +
                           formatPoint(plan.blockedAt.x, plan.blockedAt.y) + ")",
                       data);
      addNearestPoseRepair(site, d, plan, "keep the target farther from the map's edge");
      return errorOutcomeAt(std::move(d), plan.blockedAt);
    }
    Diagnostic d = runtimeError(codes::OutsideMap, site.node->range,
                                "'" + site.text + "': " + what + " " + formatPoint(goal.x, goal.y) +
                                    " is outside the map",
                                data);
    addNearestPoseRepair(site, d, plan, "keep the target inside the map");
    return errorOutcomeAt(std::move(d), Point2{goal.x, goal.y});
  }
  case PlanResult::Verdict::GoalBlocked: {
    Diagnostic d = runtimeError(codes::TargetBlocked, site.node->range,
                                "'" + site.text + "': the robot does not fit at " + what + " " +
                                    formatPoint(goal.x, goal.y) + ": an obstacle is at " +
                                    formatPoint(plan.blockedAt.x, plan.blockedAt.y),
                                data);
    addNearestPoseRepair(site, d, plan, "the target is not free");
    return errorOutcomeAt(std::move(d), plan.blockedAt);
  }
  case PlanResult::Verdict::Undecided:
    return undecidedOutcome(site, data, what + " " + formatPoint(goal.x, goal.y), plan);
  case PlanResult::Verdict::Unreachable:
    break;
  }
  Diagnostic d = runtimeError(codes::Unreachable, site.node->range,
                              "'" + site.text +
                                  "': no collision-free path through known free "
                                  "space reaches " +
                                  what + " " + formatPoint(goal.x, goal.y),
                              data);
  addNearestPoseRepair(site, d, plan, "the target cannot be reached");
  return errorOutcomeAt(std::move(d), Point2{goal.x, goal.y});
}

} // namespace

CheckOutcome checkGoto(const CommandSite& site, RuntimeData& data) {
  const std::vector<double> v = numberArguments(site);
  const Pose2D goal{v.at(0), v.at(1), toRadians(v.at(2))};
  const PlanResult plan =
      planPath(data.map, site.world.robot.paddedFootprint, data.pose, goal, site.budget);
  return planTo(site, data, goal, plan, "the target");
}

CheckOutcome checkApproach(const CommandSite& site, RuntimeData& data) {
  const WorldObject* object = data.findObject(site.args.at(0).asString());
  if (object == nullptr) {
    return unknownObject(site, data, 0);
  }
  const ApproachResult approach = planApproach(data.map, site.world.robot.paddedFootprint,
                                               data.pose, *object, 0.3, site.budget);
  if (approach.pose && approach.plan.verdict == PlanResult::Verdict::Reachable) {
    return planTo(site, data, *approach.pose, approach.plan, "the stand-off pose");
  }
  const Pose2D goal = approach.pose.value_or(Pose2D{object->x, object->y, 0});
  const std::string what = "a free pose 0.3 m from the " + object->name;
  return planTo(site, data, goal, approach.plan, what);
}

} // namespace rcl::verifier
