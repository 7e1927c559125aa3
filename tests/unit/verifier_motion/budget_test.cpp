// Every search ends (motion/search_budget.h): a narrow doorway that only the lattice decides
// ends Undecided with a small budget and when cancelled, Reachable with the default one; and the
// approach's reuse of an exhaustive search (plan_memo.h) never changes a verdict.
#include "motion/plan_memo.h"
#include "motion/planner.h"
#include "test_maps.h"

#include <gtest/gtest.h>
#include <random>

namespace rcl::verifier::test {
namespace {

// 8 x 4 m; a wall at x 3.9 .. 4.1 with a 0.6 m doorway: narrower than the circumscribed circle
// (0.71 m), wider than the robot (0.45 m), so only the (x, y, yaw) search decides it.
OccupancyGrid narrowDoorway() {
  OccupancyGrid map = room(8, 4, kRes);
  fill(map, 3.9, 0, 4.1, 1.69, OccupancyGrid::kOccupied);
  fill(map, 3.9, 2.31, 4.1, 4, OccupancyGrid::kOccupied);
  return map;
}

TEST(SearchBudget, TheDefaultBudgetDecidesANarrowDoorway) {
  const auto plan = planPath(narrowDoorway(), kRobot, {2, 2, 0}, {6, 2, 0});
  EXPECT_EQ(plan.verdict, V::Reachable) << plan.reason;
}

TEST(SearchBudget, ASmallBudgetEndsUndecidedNotUnreachable) {
  SearchLimits limits;
  limits.latticeStates = 20;
  limits.omplCalls = 0;
  SearchBudget budget({}, limits);
  const auto plan = planPath(narrowDoorway(), kRobot, {2, 2, 0}, {6, 2, 0}, budget);
  EXPECT_EQ(plan.verdict, V::Undecided);
  EXPECT_EQ(plan.reason, "undecided: search budget exhausted (the planner expanded 20 lattice "
                         "states without deciding)");
  EXPECT_EQ(budget.latticeStatesSpent(), 20u);
}

TEST(SearchBudget, ACancellationEndsTheSearchUndecided) {
  SearchLimits limits;
  limits.omplCalls = 0;
  SearchBudget unstopped({}, limits);
  ASSERT_EQ(planPath(narrowDoorway(), kRobot, {2, 2, 0}, {6, 2, 0}, unstopped).verdict,
            V::Reachable);
  ASSERT_GT(unstopped.latticeStatesSpent(), 0u); // the lattice decides it
  std::stop_source stop;
  stop.request_stop(); // a cancelled request
  SearchBudget budget(stop.get_token(), limits);
  const auto plan = planPath(narrowDoorway(), kRobot, {2, 2, 0}, {6, 2, 0}, budget);
  EXPECT_EQ(plan.verdict, V::Undecided) << plan.reason;
  EXPECT_EQ(plan.reason, "undecided: search budget exhausted (the search was cancelled before it "
                         "decided)");
  EXPECT_EQ(budget.latticeStatesSpent(), 0u);
}

TEST(SearchBudget, AnApproachSharesOneBudget) {
  // A table in the middle of the far room: every candidate pose needs the lattice.
  OccupancyGrid map = narrowDoorway();
  fill(map, 5.8, 1.8, 6.2, 2.2, OccupancyGrid::kOccupied);
  const WorldObject table{"table", 6.0, 2.0, 0.0, 0.4, 0.4, 0.7, true};
  SearchLimits limits;
  limits.latticeStates = 20;
  limits.omplCalls = 0;
  SearchBudget budget({}, limits);
  const auto approach = planApproach(map, kRobot, {2, 2, 0}, table, 0.3, budget);
  EXPECT_FALSE(approach.pose);
  EXPECT_EQ(approach.plan.verdict, V::Undecided) << approach.reason;
  EXPECT_EQ(budget.latticeStatesSpent(), 20u);
  // The default budget finds a pose.
  EXPECT_TRUE(planApproach(map, kRobot, {2, 2, 0}, table).pose);
}

// Two rooms joined by a Z-shaped corridor 0.45 m wide in a 1 m thick wall. A 0.7 x 0.4 m robot
// cannot turn its corners, but its inscribed disk (0.2 m) passes: only an exhaustive lattice
// search proves the far room unreachable.
const Footprint kLong = rectangle(0.7, 0.4);

OccupancyGrid zCorridor() {
  OccupancyGrid map = room(6, 4, kRes);
  fill(map, 2.5, 0, 3.5, 4, OccupancyGrid::kOccupied);
  fill(map, 2.5, 1.0, 3.2, 1.45, OccupancyGrid::kFree);
  fill(map, 2.75, 1.0, 3.2, 3.0, OccupancyGrid::kFree);
  fill(map, 2.75, 2.55, 3.5, 3.0, OccupancyGrid::kFree);
  return map;
}

TEST(PlanMemo, ReusingAnExhaustiveSearchNeverChangesAVerdict) {
  const OccupancyGrid map = zCorridor();
  SearchLimits noOmpl;
  noOmpl.omplCalls = 0;
  std::mt19937 rng(404);
  std::uniform_real_distribution<double> y(0.4, 3.6);
  std::uniform_real_distribution<double> yaw(-3, 3);
  int reused = 0;
  int reachable = 0;
  for (int trial = 0; trial < 2; ++trial) {
    const Pose2D start{std::uniform_real_distribution<double>(0.5, 2.0)(rng), y(rng), yaw(rng)};
    if (checkPose(map, kLong, start).verdict != SweepResult::Verdict::Free) {
      continue;
    }
    SearchBudget shared({}, noOmpl);
    motion::PlanMemo memo;
    for (int g = 0; g < 4; ++g) {
      // Goals on both sides of the corridor.
      const double x = g % 2 == 0 ? std::uniform_real_distribution<double>(4.0, 5.5)(rng)
                                  : std::uniform_real_distribution<double>(0.5, 2.0)(rng);
      const Pose2D goal{x, y(rng), yaw(rng)};
      SearchBudget alone({}, noOmpl);
      const PlanResult fresh = planPath(map, kLong, start, goal, alone);
      const bool hadMemo = memo.pessimistic != nullptr;
      const PlanResult withMemo = motion::planPath(map, kLong, start, goal, shared, memo);

      ASSERT_EQ(fresh.verdict, withMemo.verdict)
          << "trial " << trial << " goal " << g << ": " << fresh.reason << " / " << withMemo.reason;
      reused += hadMemo && g % 2 == 0;
      if (fresh.verdict == V::Reachable) {
        ++reachable;
        EXPECT_EQ(pathProblem(map, kLong, withMemo.path), "");
      }
    }
  }
  EXPECT_GT(reused, 0);    // goals beyond the corridor were answered from an earlier search
  EXPECT_GT(reachable, 0); // and the near side stayed reachable
}

} // namespace
} // namespace rcl::verifier::test
