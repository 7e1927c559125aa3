#include "motion/ompl_stage.h"

#include "motion/grid_frame.h"
#include "motion/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace rcl::verifier::motion {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

bool free(const SweepResult& r) {
  return r.verdict == SweepResult::Verdict::Free;
}

/// OMPL logs to stdout by default, which is the language server's protocol stream. Set once,
/// before any planner exists.
void silenceOmplOnce() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
}

/// OMPL seeds every planner's and sampler's generator from one process-wide sequence, so a
/// call's answer would depend on how many generators earlier calls made, in any thread (rclc
/// eval verifies programs in parallel; the language server verifies again and again). Each call
/// restarts that sequence under this lock instead, so the same question gets the same answer
/// whatever ran before it. The calls are rare (narrow passages only) and poll cancellation, so
/// serializing them costs little.
std::mutex& omplSeedLock() {
  static std::mutex lock;
  return lock;
}
constexpr std::uint_fast32_t kOmplSeed = 20261214;

/// The map's extent in the map frame (the grid may be rotated by its origin's yaw).
void mapBounds(const OccupancyGrid& map, double& minX, double& maxX, double& minY, double& maxY) {
  const Point2 corners[] = {map.gridToWorld({0, 0}), map.gridToWorld({double(map.width()), 0}),
                            map.gridToWorld({0, double(map.height())}),
                            map.gridToWorld({double(map.width()), double(map.height())})};
  minX = maxX = corners[0].x;
  minY = maxY = corners[0].y;
  for (const Point2& c : corners) {
    minX = std::min(minX, c.x);
    maxX = std::max(maxX, c.x);
    minY = std::min(minY, c.y);
    maxY = std::max(maxY, c.y);
  }
}

Pose2D poseOf(const ob::State* state) {
  const auto* s = state->as<ob::SE2StateSpace::StateType>();
  return {s->getX(), s->getY(), s->getYaw()};
}

} // namespace

std::optional<std::vector<Pose2D>> omplSe2Path(const OccupancyGrid& map, const Footprint& footprint,
                                               const OmplClearance& fields, Pose2D start,
                                               Pose2D goal, unsigned iterations,
                                               const std::stop_token& stop) {
  silenceOmplOnce();
  const std::lock_guard seeded(omplSeedLock());
  ompl::RNG::setSeed(kOmplSeed);
  auto space = std::make_shared<ob::SE2StateSpace>();
  double minX, maxX, minY, maxY;
  mapBounds(map, minX, maxX, minY, maxY);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, minX);
  bounds.setHigh(0, maxX);
  bounds.setLow(1, minY);
  bounds.setHigh(1, maxY);
  space->setBounds(bounds);

  og::SimpleSetup setup(space);
  // Most states RRT-Connect samples lie far from any obstacle or deep inside one: the cell's
  // clearance decides those (a point is within half a cell diagonal of its cell's centre);
  // the exact footprint test decides the rest. Only a proposal either way: every leg of a
  // path found is re-checked by the sweeps below.
  constexpr double kHalfDiagonal = 0.70711;
  const Clearance& clearance = fields.clearance;
  setup.setStateValidityChecker([&](const ob::State* state) {
    const Pose2D pose = poseOf(state);
    const Point2 g = map.worldToGrid({pose.x, pose.y});
    const Cell cell{static_cast<int>(std::floor(g.x)), static_cast<int>(std::floor(g.y))};
    if (map.contains(cell) && !clearance.value.empty()) {
      const std::uint32_t value = clearance.value[map.index(cell)];
      const double d = std::sqrt(static_cast<double>(value)) / 2; // cells
      if (value >= clearance.cap || d > fields.outerCells + kHalfDiagonal) {
        return true;
      }
      if (d + kHalfDiagonal < fields.innerCells) {
        return false;
      }
    }
    return free(checkPose(map, footprint, pose));
  });
  // OMPL's own edge checks sample at a quarter cell; the sweeps re-check every leg exactly.
  const double extent = std::max(maxX - minX, maxY - minY);
  setup.getSpaceInformation()->setStateValidityCheckingResolution(
      std::clamp(map.resolution() / 4 / std::max(extent, 1e-9), 1e-5, 0.05));
  setup.setPlanner(std::make_shared<og::RRTConnect>(setup.getSpaceInformation()));

  ob::ScopedState<ob::SE2StateSpace> from(space), to(space);
  from->setXY(start.x, start.y);
  from->setYaw(wrapAngle(start.yaw));
  to->setXY(goal.x, goal.y);
  to->setYaw(wrapAngle(goal.yaw));
  setup.setStartAndGoalStates(from, to);
  // RRT-Connect needs a valid start and goal. With an invalid goal it finds nothing, but only
  // after OMPL's nextGoal has slept a millisecond per condition check while waiting for a valid
  // one: 4000 iterations were four seconds of wall time for no answer (an approach tries many
  // candidate poses). Deciding it here gives the same answer at once.
  const ob::SpaceInformationPtr& si = setup.getSpaceInformation();
  if (!si->satisfiesBounds(from.get()) || !si->isValid(from.get()) ||
      !si->satisfiesBounds(to.get()) || !si->isValid(to.get())) {
    return std::nullopt;
  }

  // RRT-Connect evaluates the condition once per iteration: an iteration count, not a clock,
  // so the same call gives the same answer on any machine; the cancellation is polled every 64.
  unsigned done = 0;
  const ob::PlannerTerminationCondition condition([&] {
    ++done;
    return done > iterations || (done % 64 == 0 && stop.stop_requested());
  });
  if (setup.solve(condition) != ob::PlannerStatus::EXACT_SOLUTION) {
    return std::nullopt;
  }
  og::PathGeometric& found = setup.getSolutionPath();
  // The planner's motion model: at each waypoint turn in place, then drive at that yaw. Each
  // piece must pass the sweeps, or the lattice decides instead.
  std::vector<Pose2D> path{start};
  Pose2D at = start;
  for (std::size_t i = 1; i < found.getStateCount(); ++i) {
    const Pose2D next = i + 1 == found.getStateCount() ? goal : poseOf(found.getState(i));
    const double turn = turnBetween(at.yaw, next.yaw);
    if (std::abs(turn) > 1e-12) {
      if (!free(sweepRotation(map, footprint, at, turn))) {
        return std::nullopt;
      }
      at.yaw = next.yaw;
      path.push_back(at);
    }
    if (std::hypot(next.x - at.x, next.y - at.y) > 1e-12) {
      if (!free(sweepSegment(map, footprint, at, {next.x, next.y}))) {
        return std::nullopt;
      }
      at = Pose2D{next.x, next.y, at.yaw};
      path.push_back(at);
    }
  }
  return path;
}

} // namespace rcl::verifier::motion
