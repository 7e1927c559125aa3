// Arm links against an OctoMap: an obstacle on a link makes a Collision naming it, the same
// target without it passes, and the grasped object (and what it stands on) does not count.

#include "arm/arm_check.h"
#include "arm_test_support.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

namespace rcl::verifier::test {
namespace {

using Verdict = ArmResult::Verdict;

// The planar arm's single solution for a target 0.5 m ahead of the shoulder (3-4-5 triangle):
// the elbow 0.32 ahead and 0.24 above the shoulder, the forearm going down to the target.
const Eigen::Vector3d kTargetAhead = kPlanarShoulder + Eigen::Vector3d(0.5, 0, 0);
const Eigen::Vector3d kElbow = kPlanarShoulder + Eigen::Vector3d(0.32, 0, 0.24);
const Eigen::Vector3d kUpperArmMiddle = (kPlanarShoulder + kElbow) / 2;
const Eigen::Vector3d kForearmMiddle = (kElbow + kTargetAhead) / 2;

constexpr Pose2D kBase{2.0, 1.0, 0.7};

TEST(ArmCollision, VoxelOnTheUpperArmBlocksAndIsNamed) {
  const RobotModel robot = robotFromUrdf(planarArmUrdf());
  const Eigen::Vector3d target = toMap(robot, kBase, kTargetAhead);
  auto tree = emptyTree(0.02);
  ASSERT_EQ(checkArmTarget(robot, kBase, target, tree.get()).verdict, Verdict::Reachable);

  const Eigen::Vector3d obstacle = toMap(robot, kBase, kUpperArmMiddle);
  occupy(*tree, obstacle);
  const ArmResult result = checkArmTarget(robot, kBase, target, tree.get());
  ASSERT_EQ(result.verdict, Verdict::Collision);
  EXPECT_EQ(result.blockingLink, "upper_arm_link");
  EXPECT_LT((result.collisionPoint - obstacle).norm(), 0.03) << result.collisionPoint.transpose();
  EXPECT_GE(result.solutionsTried, 1);
  // The reported pose is a real solution, blocked only by the obstacle.
  EXPECT_LT(result.positionError, 1e-3);
  EXPECT_TRUE(robot.arm.withinLimits(result.q, 0));
  // Without the OctoMap the same target passes.
  EXPECT_EQ(checkArmTarget(robot, kBase, target, nullptr).verdict, Verdict::Reachable);
}

TEST(ArmCollision, VoxelsBesideTheArmDoNotBlock) {
  const RobotModel robot = robotFromUrdf(planarArmUrdf());
  const Eigen::Vector3d target = toMap(robot, kBase, kTargetAhead);
  auto tree = emptyTree(0.02);
  // 10 cm to the side of the upper and fore arm, and a floor far below.
  occupy(*tree, toMap(robot, kBase, kUpperArmMiddle + Eigen::Vector3d(0, 0.1, 0)));
  occupy(*tree, toMap(robot, kBase, kForearmMiddle + Eigen::Vector3d(0, -0.1, 0)));
  occupyBox(*tree,
            Eigen::AlignedBox3d(Eigen::Vector3d(1.5, 0.5, 0), Eigen::Vector3d(2.5, 1.5, 0.02)));
  EXPECT_EQ(checkArmTarget(robot, kBase, target, tree.get()).verdict, Verdict::Reachable);
}

TEST(ArmCollision, TheTipMayTouchItsTargetButSetEndMayNot) {
  const RobotModel robot = robotFromUrdf(planarArmUrdf());
  const Eigen::Vector3d target = toMap(robot, kBase, kTargetAhead);
  auto tree = emptyTree(0.02);
  occupy(*tree, target); // the object being grasped, under the tip
  EXPECT_EQ(checkArmTarget(robot, kBase, target, tree.get()).verdict, Verdict::Reachable);

  // set_end moves the tip into that voxel: a collision of the tip's link.
  const ArmResult setEnd = checkEndEffector(robot, kBase, kTargetAhead, tree.get());
  ASSERT_EQ(setEnd.verdict, Verdict::Collision);
  EXPECT_EQ(setEnd.blockingLink, "forearm_link");

  // Without the clearance the grasp is blocked too.
  ArmCheckOptions strict;
  strict.targetClearance = 0;
  const ArmResult result = checkArmTarget(robot, kBase, target, tree.get(), strict);
  ASSERT_EQ(result.verdict, Verdict::Collision);
  EXPECT_EQ(result.blockingLink, "forearm_link");
}

TEST(ArmCollision, TheGripperLinkFarFromTheTargetStillCounts) {
  // The forearm is the gripper's rigid body here, but its middle is 0.15 m from the target,
  // outside the 0.10 m clearance.
  const RobotModel robot = robotFromUrdf(planarArmUrdf());
  const Eigen::Vector3d target = toMap(robot, kBase, kTargetAhead);
  auto tree = emptyTree(0.02);
  occupy(*tree, toMap(robot, kBase, kForearmMiddle));
  const ArmResult result = checkArmTarget(robot, kBase, target, tree.get());
  ASSERT_EQ(result.verdict, Verdict::Collision);
  EXPECT_EQ(result.blockingLink, "forearm_link");
}

// The kitchen scene of the example world as voxels: the table's top layer and the bottle.
const Eigen::AlignedBox3d kBottleBox = objectBox(8.7, 2.6, 0.75, 0.07, 0.07, 0.25);
const Eigen::AlignedBox3d kTableTop(Eigen::Vector3d(8.6, 2.2, 0.70),
                                    Eigen::Vector3d(9.8, 3.0, 0.75));

std::unique_ptr<octomap::OcTree> kitchen() {
  auto tree = emptyTree(0.05);
  occupyBox(*tree, kTableTop);
  occupyBox(*tree, kBottleBox);
  return tree;
}

TEST(ArmCollision, ExampleRobotGraspsTheBottleOffTheTable) {
  const RobotModel robot = exampleRobot();
  const auto tree = kitchen();
  const Eigen::Vector3d bottle = kBottleBox.center();
  ArmCheckOptions options;
  options.targetBox = kBottleBox;
  const ArmResult result = checkArmTarget(robot, kBottleBase, bottle, tree.get(), options);
  ASSERT_EQ(result.verdict, Verdict::Reachable)
      << toString(result.verdict) << " " << result.blockingLink << " at "
      << result.collisionPoint.transpose();
  EXPECT_LT((result.tipInMap - bottle).norm(), 1e-3);

  // Exempting nothing, the fingers close on bottle voxels: the gripper is what collides.
  ArmCheckOptions strict;
  strict.targetClearance = 0;
  const ArmResult blocked = checkArmTarget(robot, kBottleBase, bottle, tree.get(), strict);
  ASSERT_EQ(blocked.verdict, Verdict::Collision);
  const ArmLinkGeometry* link = nullptr;
  for (const ArmLinkGeometry& geometry : robot.armGeometry) {
    link = geometry.link == blocked.blockingLink ? &geometry : link;
  }
  ASSERT_NE(link, nullptr) << blocked.blockingLink;
  EXPECT_TRUE(link->gripper) << blocked.blockingLink;
}

TEST(ArmCollision, ExampleRobotBlockedByAWallBeforeTheTable) {
  // A wall of voxels between the shoulder (x 8.22) and the bottle (x 8.7), too tall and wide to
  // reach round with a 0.78 m arm: every IK solution crosses it.
  const RobotModel robot = exampleRobot();
  auto tree = kitchen();
  const Eigen::AlignedBox3d wall(Eigen::Vector3d(8.43, 1.9, 0.3), Eigen::Vector3d(8.47, 3.3, 1.7));
  occupyBox(*tree, wall);
  ArmCheckOptions options;
  options.targetBox = kBottleBox;
  const ArmResult result =
      checkArmTarget(robot, kBottleBase, kBottleBox.center(), tree.get(), options);
  ASSERT_EQ(result.verdict, Verdict::Collision);
  const std::vector<std::string> arm = {"upper_arm_link", "forearm_link",     "wrist_link",
                                        "gripper_link",   "left_finger_link", "right_finger_link"};
  EXPECT_NE(std::find(arm.begin(), arm.end(), result.blockingLink), arm.end())
      << result.blockingLink;
  EXPECT_NEAR(result.collisionPoint.x(), 8.45, 0.06) << result.collisionPoint.transpose();
  EXPECT_GT(result.solutionsTried, 1); // other solutions were tried before giving up
}

} // namespace
} // namespace rcl::verifier::test
