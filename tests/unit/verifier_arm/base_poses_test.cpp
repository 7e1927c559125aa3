// candidateBasePoses: each pose faces the target and reaches it, best first.

#include "arm/arm_check.h"
#include "arm/reach.h"
#include "arm_test_support.h"

#include <cmath>
#include <gtest/gtest.h>

namespace rcl::verifier::test {
namespace {

void expectRingReaches(const RobotModel& robot, const Eigen::Vector3d& target, int count) {
  const std::vector<Pose2D> poses = candidateBasePoses(robot, target, count);
  ASSERT_EQ(static_cast<int>(poses.size()), count);
  const ReachBound bound = reachBound(robot.arm);
  for (const Pose2D& pose : poses) {
    const ArmResult result = checkArmTarget(robot, pose, target, nullptr);
    EXPECT_EQ(result.verdict, ArmResult::Verdict::Reachable)
        << pose.x << ", " << pose.y << ", " << pose.yaw;
    // Facing it: the target lies straight ahead of the arm root in the base's direction.
    EXPECT_NEAR(result.targetInArmRoot.y(), 0, 1e-9);
    EXPECT_GT(result.targetInArmRoot.x(), 0);
    // At a comfortable share of the reach, not at its edge.
    EXPECT_GE(result.distance, 0.59 * bound.maxReach);
    EXPECT_LE(result.distance, 0.91 * bound.maxReach);
  }
}

TEST(BasePoses, ExampleRobotAroundTheBottle) {
  const RobotModel robot = exampleRobot();
  const Eigen::Vector3d bottle(8.7, 2.6, 0.875);
  expectRingReaches(robot, bottle, 16);
  const std::vector<Pose2D> poses = candidateBasePoses(robot, bottle, 4);
  ASSERT_EQ(poses.size(), 4u);
  // Best first: west of the target facing east, then counter-clockwise.
  EXPECT_LT(poses[0].x, bottle.x());
  EXPECT_NEAR(poses[0].y, bottle.y(), 1e-9);
  EXPECT_NEAR(poses[0].yaw, 0, 1e-12);
  EXPECT_LT(poses[1].y, bottle.y()); // south of it, facing north
  EXPECT_NEAR(poses[1].yaw, M_PI / 2, 1e-12);
}

TEST(BasePoses, ExampleRobotFloorAndShoulderHeight) {
  const RobotModel robot = exampleRobot();
  expectRingReaches(robot, Eigen::Vector3d(1, 1, 0.44), 8); // level with the shoulder
  expectRingReaches(robot, Eigen::Vector3d(1, 1, 0.05), 8); // near the floor
}

TEST(BasePoses, PlanarArm) {
  expectRingReaches(robotFromUrdf(planarArmUrdf()), Eigen::Vector3d(-2, 3, 0.8), 12);
}

TEST(BasePoses, NoneWhenTheHeightIsOutOfReach) {
  const RobotModel robot = exampleRobot();
  EXPECT_TRUE(candidateBasePoses(robot, Eigen::Vector3d(1, 1, 2.5)).empty());
  EXPECT_TRUE(candidateBasePoses(robot, Eigen::Vector3d(1, 1, 0.5), 0).empty());
}

} // namespace
} // namespace rcl::verifier::test
