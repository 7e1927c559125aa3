// goto on hand-built maps: two rooms joined by a doorway whose width decides the answer.
#include "motion/map_cache.h"
#include "motion/planner.h"
#include "test_maps.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <thread>

namespace rcl::verifier::test {
namespace {

const Pose2D kStart{2, 2, 0};
const Pose2D kGoal{6, 2, 0};

// 8 x 4 m; a wall from x 3.9 to 4.1 with a doorway [y0, y1] (cell boundaries, metres).
OccupancyGrid twoRooms(double y0, double y1) {
  OccupancyGrid map = room(8, 4, kRes);
  fill(map, 3.9, 0, 4.1, y0 - 0.01, OccupancyGrid::kOccupied);
  fill(map, 3.9, y1 + 0.01, 4.1, 4, OccupancyGrid::kOccupied);
  return map;
}

void expectValidPath(const OccupancyGrid& map, const Footprint& footprint, const PlanResult& plan,
                     Pose2D start, Pose2D goal) {
  ASSERT_FALSE(plan.path.empty());
  EXPECT_NEAR(plan.path.front().x, start.x, 1e-9);
  EXPECT_NEAR(plan.path.front().y, start.y, 1e-9);
  EXPECT_NEAR(plan.path.back().x, goal.x, 1e-9);
  EXPECT_NEAR(plan.path.back().y, goal.y, 1e-9);
  EXPECT_NEAR(std::remainder(plan.path.back().yaw - goal.yaw, 2 * std::numbers::pi), 0, 1e-9);
  EXPECT_EQ(pathProblem(map, footprint, plan.path), "");
}

TEST(PlanPath, OpenRoomIsReachableOnTheGrid) {
  const OccupancyGrid map = room(8, 4, kRes);
  const auto plan = planPath(map, kRobot, kStart, {6, 3, 1.0});
  ASSERT_EQ(plan.verdict, V::Reachable) << plan.reason;
  EXPECT_EQ(plan.method, "A*");
  expectValidPath(map, kRobot, plan, kStart, {6, 3, 1.0});
  // Runs of cells are merged: a pose where the path turns, not one per cell.
  EXPECT_LE(plan.path.size(), 12u);
  // A shortest 8-connected path: within the octile bound of the straight line (4.47 m).
  double length = 0;
  for (std::size_t i = 0; i + 1 < plan.path.size(); ++i) {
    length += std::hypot(plan.path[i + 1].x - plan.path[i].x, plan.path[i + 1].y - plan.path[i].y);
  }
  EXPECT_LT(length, 4 + (std::sqrt(2.0) - 1) * 1 + 0.15);
}

TEST(PlanPath, DoorwayWiderThanTheCircumscribedCircle) {
  const OccupancyGrid map = twoRooms(1.5, 2.5); // 1.0 m > 0.71 m
  const auto plan = planPath(map, kRobot, kStart, kGoal);
  ASSERT_EQ(plan.verdict, V::Reachable) << plan.reason;
  EXPECT_EQ(plan.method, "A*");
  expectValidPath(map, kRobot, plan, kStart, kGoal);
}

TEST(PlanPath, DoorwayNarrowerThanTheFootprintIsUnreachable) {
  const OccupancyGrid map = twoRooms(1.8, 2.2); // 0.40 m < 0.45 m
  const auto plan = planPath(map, kRobot, kStart, kGoal);
  ASSERT_EQ(plan.verdict, V::Unreachable) << plan.reason;
  ASSERT_TRUE(plan.nearestReachable.has_value());
  EXPECT_LT(plan.nearestReachable->x, 3.9);
  EXPECT_GT(plan.nearestReachable->x, 3.2); // up against the wall, near the doorway
  EXPECT_EQ(checkPose(map, kRobot, *plan.nearestReachable).verdict, SweepResult::Verdict::Free);
}

TEST(PlanPath, TheNarrowPassageStageAnswersTheSameWhateverRanBefore) {
  // OMPL's generators are seeded from one process-wide sequence; rclc eval plans in parallel
  // threads and the language server plans again and again, so a plan must not depend on how many
  // OMPL calls came before it, in this thread or another.
  const OccupancyGrid map = twoRooms(1.7, 2.3); // 0.6 m: OMPL's stage finds the way
  const auto first = planPath(map, kRobot, kStart, kGoal);
  ASSERT_EQ(first.verdict, V::Reachable) << first.reason;
  ASSERT_EQ(first.method.rfind("OMPL SE2", 0), 0u) << first.method;
  const OccupancyGrid other = twoRooms(1.725, 2.275);
  std::thread elsewhere([&] { planPath(other, kRobot, {2, 1.5, 0.7}, {6, 2.5, -0.3}); });
  elsewhere.join();
  planPath(other, kRobot, kStart, kGoal);
  const auto again = planPath(map, kRobot, kStart, kGoal);
  ASSERT_EQ(again.path.size(), first.path.size());
  for (std::size_t i = 0; i < first.path.size(); ++i) {
    EXPECT_EQ(again.path[i].x, first.path[i].x) << i;
    EXPECT_EQ(again.path[i].y, first.path[i].y) << i;
    EXPECT_EQ(again.path[i].yaw, first.path[i].yaw) << i;
  }
}

TEST(PlanPath, DoorwayBetweenInscribedAndCircumscribedNeedsTheRightYaw) {
  const OccupancyGrid map = twoRooms(1.7, 2.25); // 0.55 m: passable heading east or west only
  const auto plan = planPath(map, kRobot, kStart, kGoal);
  ASSERT_EQ(plan.verdict, V::Reachable) << plan.reason;
  EXPECT_TRUE(isNarrowPassageStage(plan.method)) << plan.method;
  expectValidPath(map, kRobot, plan, kStart, kGoal);
  for (const Pose2D& p : plan.path) {
    if (p.x > 3.8 && p.x < 4.2) {
      EXPECT_LT(std::abs(std::sin(p.yaw)), 0.3) << "crossing the doorway at yaw " << p.yaw;
    }
  }
  // The same doorway across the robot's way: a goal that needs the robot to go through
  // sideways still succeeds, turning before and after.
  const auto sideways =
      planPath(map, kRobot, {2, 2, std::numbers::pi / 2}, {6, 2, std::numbers::pi / 2});
  ASSERT_EQ(sideways.verdict, V::Reachable);
  expectValidPath(map, kRobot, sideways, {2, 2, std::numbers::pi / 2},
                  {6, 2, std::numbers::pi / 2});
  // A disk of 0.6 m diameter cannot pass a 0.55 m doorway at any yaw.
  EXPECT_EQ(planPath(map, disk(0.3), kStart, kGoal).verdict, V::Unreachable);
}

TEST(PlanPath, OccupiedGoalIsBlocked) {
  OccupancyGrid map = twoRooms(1.5, 2.5);
  fill(map, 5.9, 1.9, 6.1, 2.1, OccupancyGrid::kOccupied);
  const auto plan = planPath(map, kRobot, kStart, kGoal);
  ASSERT_EQ(plan.verdict, V::GoalBlocked);
  EXPECT_NEAR(plan.blockedAt.x, 6, 0.15);
  EXPECT_NEAR(plan.blockedAt.y, 2, 0.15);
  ASSERT_TRUE(plan.nearestReachable.has_value());
  EXPECT_LT(std::hypot(plan.nearestReachable->x - 6, plan.nearestReachable->y - 2), 0.6);
  EXPECT_EQ(planPath(map, kRobot, kStart, *plan.nearestReachable).verdict, V::Reachable);
}

TEST(PlanPath, GoalOutsideTheMap) {
  const OccupancyGrid map = room(8, 4, kRes);
  EXPECT_EQ(planPath(map, kRobot, kStart, {9, 2, 0}).verdict, V::GoalOutsideMap);
  EXPECT_EQ(planPath(map, kRobot, kStart, {2, -1, 0}).verdict, V::GoalOutsideMap);
  // On the map, but the footprint would reach past its edge.
  EXPECT_EQ(planPath(map, kRobot, kStart, {7.9, 2, 0}).verdict, V::GoalOutsideMap);
}

TEST(PlanPath, GoalInUnknownSpaceAsksForExploration) {
  OccupancyGrid map = twoRooms(1.5, 2.5);
  fill(map, 4.11, 0, 8, 4, OccupancyGrid::kUnknown);
  const auto plan = planPath(map, kRobot, kStart, kGoal);
  ASSERT_EQ(plan.verdict, V::GoalUnknown) << plan.reason;
  ASSERT_TRUE(plan.exploreTarget.has_value());
  const Pose2D target = *plan.exploreTarget;
  EXPECT_EQ(checkPose(map, kRobot, target).verdict, SweepResult::Verdict::Free);
  EXPECT_EQ(planPath(map, kRobot, kStart, target).verdict, V::Reachable);
  // At the edge of the known space, in the doorway, facing on toward the goal.
  EXPECT_GT(target.x, 3.5);
  EXPECT_LT(target.x, 4.11);
  EXPECT_LT(std::abs(target.yaw), 0.8);
}

TEST(PlanPath, GoalBehindUnknownCellsAsksForExploration) {
  OccupancyGrid map = twoRooms(1.5, 2.5);
  fill(map, 3.9, 1.5, 4.1, 2.5, OccupancyGrid::kUnknown); // the doorway itself is unknown
  const auto plan = planPath(map, kRobot, kStart, kGoal);
  ASSERT_EQ(plan.verdict, V::GoalUnknown) << plan.reason;
  EXPECT_EQ(plan.reason, "the goal is reachable only through unknown cells");
  ASSERT_TRUE(plan.exploreTarget.has_value());
  EXPECT_LT(plan.exploreTarget->x, 3.9);
  EXPECT_GT(plan.exploreTarget->x, 3.0);
}

TEST(PlanPath, GoalWalledInIsUnreachableDespiteUnknownElsewhere) {
  OccupancyGrid map = twoRooms(1.8, 2.2);           // too narrow
  fill(map, 0, 3.5, 2, 4, OccupancyGrid::kUnknown); // unknown, but not on the way
  const auto plan = planPath(map, kRobot, kStart, kGoal);
  EXPECT_EQ(plan.verdict, V::Unreachable) << plan.reason;
}

TEST(PlanPath, StartInCollisionIsReported) {
  OccupancyGrid map = room(8, 4, kRes);
  fill(map, 2.1, 1.9, 2.2, 2.1, OccupancyGrid::kOccupied);
  const auto plan = planPath(map, kRobot, kStart, kGoal);
  EXPECT_EQ(plan.verdict, V::Unreachable);
  EXPECT_EQ(plan.method, "start check");
}

TEST(PlanPath, ACachedMapSeesEveryLaterWrite) {
  motion::clearMapCache();
  OccupancyGrid map = twoRooms(1.5, 2.5);
  ASSERT_EQ(planPath(map, kRobot, kStart, kGoal).verdict, V::Reachable);
  // A copy shares the cells (and so the cache entry) until it is written.
  OccupancyGrid closed = map;
  fill(closed, 3.9, 0, 4.1, 4, OccupancyGrid::kOccupied);
  EXPECT_EQ(planPath(closed, kRobot, kStart, kGoal).verdict, V::Unreachable);
  EXPECT_EQ(planPath(map, kRobot, kStart, kGoal).verdict, V::Reachable);
  // Writing the original in place after it was cached: it copies, the cache sees new cells.
  fill(map, 3.9, 0, 4.1, 4, OccupancyGrid::kOccupied);
  EXPECT_EQ(planPath(map, kRobot, kStart, kGoal).verdict, V::Unreachable);
  fill(map, 3.9, 1.5, 4.1, 2.5, OccupancyGrid::kFree);
  EXPECT_EQ(planPath(map, kRobot, kStart, kGoal).verdict, V::Reachable);
}

TEST(PlanPath, RotatedMapOrigin) {
  // The two rooms in a grid turned by 0.5 rad about a shifted origin.
  const Pose2D origin{1, -2, 0.5};
  OccupancyGrid map = room(8, 4, kRes, OccupancyGrid::kFree, origin);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 78; x < 82; ++x) { // grid x 3.9 .. 4.1
      if (y < 34 || y >= 45) {      // doorway grid y 1.7 .. 2.25
        map.set({x, y}, OccupancyGrid::kOccupied);
      }
    }
  }
  const auto toMap = [&](double gx, double gy, double yaw) {
    const Point2 p = map.gridToWorld({gx / kRes, gy / kRes});
    return Pose2D{p.x, p.y, yaw + origin.yaw};
  };
  const Pose2D start = toMap(2, 2, 0);
  const Pose2D goal = toMap(6, 2, 0);
  const auto plan = planPath(map, kRobot, start, goal);
  ASSERT_EQ(plan.verdict, V::Reachable) << plan.reason;
  EXPECT_TRUE(isNarrowPassageStage(plan.method)) << plan.method;
  expectValidPath(map, kRobot, plan, start, goal);
}

TEST(PlanPath, NonFinitePosesAreRejected) {
  EXPECT_THROW(planPath(room(2, 2, kRes), kRobot, {1, 1, 0}, {NAN, 1, 0}), std::invalid_argument);
}

} // namespace
} // namespace rcl::verifier::test
