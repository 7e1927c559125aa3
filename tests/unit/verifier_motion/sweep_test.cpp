// Sweeps on hand-built maps whose answers follow from the geometry.
#include "motion/sweep.h"
#include "test_maps.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace rcl::verifier::test {
namespace {

using SweepVerdict = SweepResult::Verdict;

// A 6 x 4 m room, free, with a wall from x = 3.0 (its west face) to 3.1; the robot at (1, 2)
// facing east: the wall is 2 m ahead of the base origin.
OccupancyGrid wallAhead() {
  OccupancyGrid map = room(6, 4, kRes);
  fill(map, 3.0, 0, 3.1, 4, OccupancyGrid::kOccupied);
  return map;
}

TEST(SweepStraight, ShortDriveBeforeAWallIsFree) {
  const auto r = sweepStraight(wallAhead(), kRobot, {1, 2, 0}, 1.0);
  EXPECT_EQ(r.verdict, SweepVerdict::Free);
  EXPECT_DOUBLE_EQ(r.safeAmount, 1.0);
  EXPECT_NEAR(r.end.x, 2.0, 1e-12);
  EXPECT_NEAR(r.end.y, 2.0, 1e-12);
}

TEST(SweepStraight, LongDriveStopsShortOfTheWall) {
  const auto r = sweepStraight(wallAhead(), kRobot, {1, 2, 0}, 3.0);
  ASSERT_EQ(r.verdict, SweepVerdict::Collision);
  // Wall 2 m ahead, the footprint reaches 0.275 m forward: contact after 1.725 m. The sweep
  // is conservative by at most a quarter cell step plus an eighth of a cell growth.
  EXPECT_LE(r.safeAmount, 1.725);
  EXPECT_GE(r.safeAmount, 1.725 - 0.25 * kRes - 0.125 * kRes - 1e-9);
  EXPECT_NEAR(r.contact.x, 3.025, 1e-9); // the wall's first column of cells
  EXPECT_NEAR(r.end.x, 4.0, 1e-12);
  EXPECT_NEAR(r.lastFree.x, 1 + r.safeAmount, 1e-9);
  EXPECT_EQ(checkPose(wallAhead(), kRobot, r.lastFree).verdict, SweepVerdict::Free);
}

TEST(SweepStraight, BackwardMeetsAWallBehind) {
  OccupancyGrid map = room(6, 4, kRes);
  fill(map, 0, 0, 0.5, 4, OccupancyGrid::kOccupied); // cells up to x = 0.5
  const auto r = sweepStraight(map, kRobot, {2, 2, 0}, -2.0);
  ASSERT_EQ(r.verdict, SweepVerdict::Collision);
  EXPECT_LE(r.safeAmount, 2 - 0.275 - 0.5);
  EXPECT_GE(r.safeAmount, 2 - 0.275 - 0.5 - 0.02);
  EXPECT_LT(r.contact.x, 0.5);
}

TEST(SweepStraight, UnknownMetFirstMeansExplore) {
  OccupancyGrid map = wallAhead();
  fill(map, 2.5, 0, 2.99, 4, OccupancyGrid::kUnknown); // unknown in front of the wall
  const auto r = sweepStraight(map, kRobot, {1, 2, 0}, 3.0);
  ASSERT_EQ(r.verdict, SweepVerdict::Unknown);
  EXPECT_NEAR(r.safeAmount, 1.5 - 0.275, 0.02);
  EXPECT_NEAR(r.contact.x, 2.525, 1e-9);
}

TEST(SweepStraight, ObstacleBeforeUnknownIsACollision) {
  OccupancyGrid map = room(6, 4, kRes);
  fill(map, 2.5, 1.5, 2.6, 2.5, OccupancyGrid::kOccupied);
  fill(map, 3.0, 0, 6, 4, OccupancyGrid::kUnknown);
  const auto r = sweepStraight(map, kRobot, {1, 2, 0}, 3.0);
  EXPECT_EQ(r.verdict, SweepVerdict::Collision);
  EXPECT_NEAR(r.safeAmount, 1.5 - 0.275, 0.02);
}

TEST(SweepStraight, LeavingTheMapIsOutOfMap) {
  const auto r = sweepStraight(room(6, 4, kRes), kRobot, {1, 2, std::numbers::pi}, 2.0);
  ASSERT_EQ(r.verdict, SweepVerdict::OutOfMap);
  EXPECT_NEAR(r.safeAmount, 1 - 0.275, 0.02);
  EXPECT_LT(r.contact.x, 0);
}

TEST(SweepStraight, ScaleModeValuesAreNotFree) {
  OccupancyGrid map = room(6, 4, kRes);
  fill(map, 2.0, 0, 2.1, 4, 40); // between the thresholds: uncertain
  EXPECT_EQ(sweepStraight(map, kRobot, {1, 2, 0}, 2.0).verdict, SweepVerdict::Unknown);
}

TEST(SweepStraight, RotatedMapGivesTheSameAnswer) {
  // The same wall in a grid whose origin is turned by 90 degrees: grid x runs along map-frame
  // north, so a robot facing north meets the wall 2 m ahead.
  const double q = std::numbers::pi / 2;
  OccupancyGrid map = room(4, 6, kRes, OccupancyGrid::kFree, {4, 0, q});
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 60; x < 62; ++x) {
      map.set({x, y}, OccupancyGrid::kOccupied);
    }
  }
  const Point2 robot = map.gridToWorld({20, 40}); // grid (1 m, 2 m)
  const auto r = sweepStraight(map, kRobot, {robot.x, robot.y, q}, 3.0);
  ASSERT_EQ(r.verdict, SweepVerdict::Collision);
  EXPECT_LE(r.safeAmount, 1.725);
  EXPECT_GE(r.safeAmount, 1.725 - 0.02);
}

TEST(SweepRotation, TurningNextToAWallHitsItWithACorner) {
  OccupancyGrid map = room(4, 4, kRes);
  fill(map, 0, 2.30, 4, 4, OccupancyGrid::kOccupied); // wall face 0.30 m left of the base
  const Pose2D pose{2, 2, 0};
  ASSERT_EQ(checkPose(map, kRobot, pose).verdict, SweepVerdict::Free);
  // The front-left corner (0.275, 0.225) is 0.355 m out at 39.3 degrees; it reaches y = 0.30
  // after asin(0.30 / 0.355) - 39.3 deg = 18.4 deg of turn.
  const double corner = std::hypot(0.275, 0.225);
  const double contact = std::asin(0.30 / corner) - std::atan2(0.225, 0.275);
  const auto left = sweepRotation(map, kRobot, pose, std::numbers::pi / 2);
  ASSERT_EQ(left.verdict, SweepVerdict::Collision);
  EXPECT_LE(left.safeAmount, contact);
  EXPECT_GE(left.safeAmount, contact - 0.08);
  EXPECT_GT(left.contact.y, 2.30);
  // Turning the other way the rear-left corner rises the same: symmetric.
  const auto right = sweepRotation(map, kRobot, pose, -std::numbers::pi / 2);
  ASSERT_EQ(right.verdict, SweepVerdict::Collision);
  EXPECT_NEAR(right.safeAmount, left.safeAmount, 0.02);
  // A small turn that stays clear of the contact angle passes.
  EXPECT_EQ(sweepRotation(map, kRobot, pose, contact - 0.1).verdict, SweepVerdict::Free);
  EXPECT_NEAR(left.end.yaw, std::numbers::pi / 2, 1e-12);
}

TEST(SweepRotation, FullTurnsInOpenSpaceAreFree) {
  const auto r = sweepRotation(room(4, 4, kRes), kRobot, {2, 2, 0.3}, 4 * std::numbers::pi);
  EXPECT_EQ(r.verdict, SweepVerdict::Free);
  EXPECT_DOUBLE_EQ(r.safeAmount, 4 * std::numbers::pi);
  EXPECT_NEAR(r.end.yaw, 0.3 + 4 * std::numbers::pi, 1e-12);
}

TEST(SweepRotation, ADiskTurnsWhereARectangleCannot) {
  OccupancyGrid map = room(4, 4, kRes);
  fill(map, 0, 2.30, 4, 4, OccupancyGrid::kOccupied);
  EXPECT_EQ(sweepRotation(map, disk(0.28), {2, 2, 0}, std::numbers::pi).verdict,
            SweepVerdict::Free);
}

TEST(CheckPose, ReportsTheWorstCellUnderTheFootprint) {
  OccupancyGrid map = room(4, 4, kRes);
  EXPECT_EQ(checkPose(map, kRobot, {2, 2, 0}).verdict, SweepVerdict::Free);
  fill(map, 2.26, 2.0, 2.29, 2.05, OccupancyGrid::kOccupied); // the cell [2.25, 2.30]
  const auto hit = checkPose(map, kRobot, {2, 2, 0});
  EXPECT_EQ(hit.verdict, SweepVerdict::Collision);
  EXPECT_NEAR(hit.contact.x, 2.275, 1e-9);
  // Turned 90 degrees the footprint reaches only its 0.225 m half width along x.
  EXPECT_EQ(checkPose(map, kRobot, {2, 2, std::numbers::pi / 2}).verdict, SweepVerdict::Free);
  EXPECT_EQ(checkPose(map, kRobot, {0.1, 2, 0}).verdict, SweepVerdict::OutOfMap);
}

TEST(Sweep, NonFiniteInputIsRejected) {
  EXPECT_THROW(sweepStraight(room(1, 1, kRes), kRobot, {0.5, 0.5, 0}, NAN), std::invalid_argument);
  EXPECT_THROW(sweepRotation(room(1, 1, kRes), kRobot, {0.5, INFINITY, 0}, 1),
               std::invalid_argument);
}

TEST(Sweep, AnEmptyMapIsOutside) {
  EXPECT_EQ(checkPose(OccupancyGrid(), kRobot, {0, 0, 0}).verdict, SweepVerdict::OutOfMap);
}

} // namespace
} // namespace rcl::verifier::test
