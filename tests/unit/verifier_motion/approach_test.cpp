// approach: a stand-off pose facing an object, on a table in a room.
#include "motion/planner.h"
#include "test_maps.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace rcl::verifier::test {
namespace {

WorldObject box(std::string name, double x, double y, double z, double sx, double sy, double sz) {
  WorldObject o;
  o.name = std::move(name);
  o.x = x;
  o.y = y;
  o.z = z;
  o.sizeX = sx;
  o.sizeY = sy;
  o.sizeZ = sz;
  return o;
}

// A 6 x 4 m room with a 1.2 x 0.8 m table at (4, 2) in an alcove: cabinets north and south
// of it and a wall east, so only its west side is open.
OccupancyGrid kitchen() {
  OccupancyGrid map = room(6, 4, kRes);
  fill(map, 3.4, 1.6, 4.6, 2.4, OccupancyGrid::kOccupied); // the table
  fill(map, 3.2, 2.4, 6, 4, OccupancyGrid::kOccupied);     // cabinets north of it
  fill(map, 3.2, 0, 6, 1.6, OccupancyGrid::kOccupied);     // and south
  fill(map, 4.6, 0, 6, 4, OccupancyGrid::kOccupied);       // a wall east
  return map;
}

TEST(PlanApproach, BottleOnATableIsApproachedFromTheOpenSide) {
  const OccupancyGrid map = kitchen();
  // A bottle 0.065 m inside the table's west edge (x 3.4): its box's west face at 3.43.
  const WorldObject bottle = box("bottle", 3.4 + 0.065, 2.2, 0.75, 0.07, 0.07, 0.25);
  const auto result = planApproach(map, kRobot, {1, 2, 0}, bottle);
  ASSERT_TRUE(result.pose.has_value()) << result.reason;
  EXPECT_EQ(result.plan.verdict, V::Reachable);
  const double face = bottle.x - bottle.sizeX / 2;
  EXPECT_NEAR(result.pose->x, face - 0.3 - 0.275, 1e-9); // footprint front 0.3 m from the box
  EXPECT_NEAR(result.pose->y, 2.2, 1e-9);                // the middle of that side
  EXPECT_NEAR(result.pose->yaw, 0, 1e-9);                // facing east, toward the bottle
  EXPECT_EQ(checkPose(map, kRobot, *result.pose).verdict, SweepResult::Verdict::Free);
  EXPECT_EQ(pathProblem(map, kRobot, result.plan.path), "");
}

TEST(PlanApproach, SlidesAlongASideWhenItsMiddleIsBlocked) {
  OccupancyGrid map = kitchen();
  const WorldObject table = box("table", 4.0, 2.0, 0, 1.2, 0.8, 0.75);
  fill(map, 2.6, 1.95, 2.7, 2.05, OccupancyGrid::kOccupied); // a chair where the middle pose stands
  const auto result = planApproach(map, kRobot, {1, 2, 0}, table);
  ASSERT_TRUE(result.pose.has_value()) << result.reason;
  EXPECT_NEAR(result.pose->x, 3.4 - 0.3 - 0.275, 1e-9);
  EXPECT_GT(std::abs(result.pose->y - 2.0), 0.1); // moved along the side past the chair
  EXPECT_LE(std::abs(result.pose->y - 2.0), 0.4 + 1e-9);
  EXPECT_NEAR(result.pose->yaw, 0, 1e-9);
}

TEST(PlanApproach, NoReachableSideGivesNoPose) {
  OccupancyGrid map = kitchen();
  fill(map, 2.0, 0, 2.2, 4, OccupancyGrid::kOccupied); // a wall between robot and table
  const WorldObject table = box("table", 4.0, 2.0, 0, 1.2, 0.8, 0.75);
  const auto result = planApproach(map, kRobot, {1, 2, 0}, table);
  EXPECT_FALSE(result.pose.has_value());
  EXPECT_EQ(result.plan.verdict, V::Unreachable);
  EXPECT_NE(result.reason.find("'table'"), std::string::npos);
}

TEST(PlanApproach, AnObjectInUnknownSpaceAsksForExploration) {
  OccupancyGrid map = kitchen();
  fill(map, 2.0, 0, 3.39, 4, OccupancyGrid::kUnknown);
  const WorldObject table = box("table", 4.0, 2.0, 0, 1.2, 0.8, 0.75);
  const auto result = planApproach(map, kRobot, {1, 2, 0}, table);
  EXPECT_FALSE(result.pose.has_value());
  ASSERT_EQ(result.plan.verdict, V::GoalUnknown);
  ASSERT_TRUE(result.plan.exploreTarget.has_value());
  EXPECT_LT(result.plan.exploreTarget->x, 2.0);
}

} // namespace
} // namespace rcl::verifier::test
