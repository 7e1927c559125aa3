// End-to-end on the example world (examples/world/README.md gives every number used here).
#include "motion/planner.h"
#include "motion/sweep.h"
#include "test_maps.h"
#include "world/world_loader.h"

#include <gtest/gtest.h>

namespace rcl::verifier::test {
namespace {

using PV = PlanResult::Verdict;
using SV = SweepResult::Verdict;

const World& house() {
  static const World world = loadWorld(RCL_EXAMPLE_WORLD);
  return world;
}

const Footprint& robot() {
  return house().robot.paddedFootprint;
}

TEST(ExampleWorld, TheStartPoseIsKnownFree) {
  EXPECT_EQ(checkPose(house().map, robot(), house().start).verdict, SV::Free);
}

TEST(ExampleWorld, DrivingEastMeetsUnknownThenTheHiddenBox) {
  // README: forward 5.1 from the start meets unknown cells after 3.24 m and, on the truth
  // map, the hidden box after 4.04 m.
  const auto onMap = sweepStraight(house().map, robot(), house().start, 5.1);
  EXPECT_EQ(onMap.verdict, SV::Unknown);
  EXPECT_NEAR(onMap.safeAmount, 3.24, 0.05);
  const auto onTruth = sweepStraight(house().truth, robot(), house().start, 5.1);
  EXPECT_EQ(onTruth.verdict, SV::Collision);
  EXPECT_NEAR(onTruth.safeAmount, 4.04, 0.05);
  EXPECT_NEAR(onTruth.contact.x, 7.325, 0.03); // the box spans x 7.30 .. 7.70
}

TEST(ExampleWorld, KitchenTableSideIsReachableOnceKnown) {
  const Pose2D tableSide{8.1, 2.6, 0}; // README: the bottle is graspable from here
  const auto known = planPath(house().truth, robot(), house().start, tableSide);
  ASSERT_EQ(known.verdict, PV::Reachable) << known.reason;
  EXPECT_EQ(pathProblem(house().truth, robot(), known.path), "");
  // On the start map the kitchen table is unknown: explore first, through doorway 1.
  const auto start = planPath(house().map, robot(), house().start, tableSide);
  ASSERT_EQ(start.verdict, PV::GoalUnknown) << start.reason;
  ASSERT_TRUE(start.exploreTarget.has_value());
  EXPECT_EQ(checkPose(house().map, robot(), *start.exploreTarget).verdict, SV::Free);
  EXPECT_EQ(planPath(house().map, robot(), house().start, *start.exploreTarget).verdict,
            PV::Reachable);
  EXPECT_GT(start.exploreTarget->x, 5.0); // at doorway 1 (x 6.0 - 6.1) or past it
}

TEST(ExampleWorld, NarrowDoorwayPassesOnlyHeadingEastOrWest) {
  // Doorway 3 is 0.55 m: wider than the padded footprint (0.45 m), narrower than its
  // circumscribed circle (0.71 m). README: goto 3.8, 6.225, 0 then 5.3, 6.225, 0 is free.
  const auto through = planPath(house().truth, robot(), {3.8, 6.225, 0}, {5.3, 6.225, 0});
  ASSERT_EQ(through.verdict, PV::Reachable) << through.reason;
  EXPECT_TRUE(isNarrowPassageStage(through.method)) << through.method;
  EXPECT_EQ(pathProblem(house().truth, robot(), through.path), "");
  // A robot 0.59 m wide (0.12 m more margin each side) cannot enter the bedroom at all:
  // doorway 3 is its only way in.
  const Footprint wide = house().robot.footprint.inflated(0.12);
  ASSERT_EQ(checkPose(house().truth, wide, house().start).verdict, SV::Free);
  const auto bedroom = planPath(house().truth, wide, house().start, {6.5, 6.2, 0});
  EXPECT_EQ(bedroom.verdict, PV::Unreachable) << bedroom.reason;
  // The hint is the reachable pose nearest the goal as the crow flies: here the kitchen,
  // behind the wall south of the bedroom (y 4.40 - 4.55).
  ASSERT_TRUE(bedroom.nearestReachable.has_value());
  EXPECT_LT(bedroom.nearestReachable->y, 4.40);
  EXPECT_EQ(planPath(house().truth, wide, house().start, *bedroom.nearestReachable).verdict,
            PV::Reachable);
}

TEST(ExampleWorld, BedroomFromTheStartThroughTwoDoorways) {
  const auto plan = planPath(house().truth, robot(), house().start, {6.5, 6.2, 0});
  ASSERT_EQ(plan.verdict, PV::Reachable) << plan.reason;
  EXPECT_EQ(pathProblem(house().truth, robot(), plan.path), "");
}

TEST(ExampleWorld, ApproachTheBottleFromTheWest) {
  const WorldObject* bottle = house().findObject("bottle");
  ASSERT_NE(bottle, nullptr);
  // README: after approach "bottle" the base stands at about (8.1, 2.6, 0).
  const auto known = planApproach(house().truth, robot(), house().start, *bottle);
  ASSERT_TRUE(known.pose.has_value()) << known.reason;
  EXPECT_NEAR(known.pose->x, 8.1, 0.05);
  EXPECT_NEAR(known.pose->y, 2.6, 0.05);
  EXPECT_NEAR(known.pose->yaw, 0, 1e-9);
  const auto start = planApproach(house().map, robot(), house().start, *bottle);
  EXPECT_FALSE(start.pose.has_value());
  EXPECT_EQ(start.plan.verdict, PV::GoalUnknown);
}

} // namespace
} // namespace rcl::verifier::test
