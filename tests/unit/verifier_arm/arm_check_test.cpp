// checkArmTarget / checkEndEffector without obstacles: reachable, out of workspace, IK failed,
// on the example robot at the poses its world README gives and on the planar test arm.

#include "arm/arm_check.h"
#include "arm_test_support.h"

#include <cmath>
#include <gtest/gtest.h>

namespace rcl::verifier::test {
namespace {

using Verdict = ArmResult::Verdict;

// examples/world/README.md: the arm base sits 0.12 m ahead of the base centre, 0.30 m up; the
// shoulder-lift axis is 0.14 m above it; reach 0.78 m.
const Eigen::Vector3d kExampleShoulderOnBase(0.12, 0, 0.44);
constexpr double kExampleReach = 0.78;
// The bottle on the kitchen table (rcl-world.yaml): box centre, the point grasp targets.
const Eigen::Vector3d kBottle(8.7, 2.6, 0.75 + 0.25 / 2);
// "the bottle is graspable from (8.1, 2.6, 0)".

void expectReached(const RobotModel& robot, Pose2D base, const Eigen::Vector3d& targetInMap,
                   const ArmResult& result) {
  ASSERT_EQ(result.verdict, Verdict::Reachable) << toString(result.verdict);
  ASSERT_EQ(result.q.size(), robot.arm.dof());
  EXPECT_TRUE(robot.arm.withinLimits(result.q, 0)) << result.q.transpose();
  const Eigen::Vector3d tip = armRootInMap(robot, base) * robot.arm.fk(result.q).translation();
  EXPECT_LT((tip - targetInMap).norm(), 1e-3) << tip.transpose();
  EXPECT_LT(result.positionError, 1e-3);
  EXPECT_LT((result.tipInMap - tip).norm(), 1e-12);
}

TEST(ArmCheck, ExampleRobotReachesTheBottleFromTheReadmePose) {
  const RobotModel robot = exampleRobot();
  const ArmResult result = checkArmTarget(robot, kBottleBase, kBottle, nullptr);
  expectReached(robot, kBottleBase, kBottle, result);
  const Eigen::Vector3d shoulder =
      Eigen::Vector3d(kBottleBase.x, kBottleBase.y, 0) + kExampleShoulderOnBase;
  EXPECT_NEAR(result.distance, (kBottle - shoulder).norm(), 1e-9);
  EXPECT_NEAR(result.maxReach, kExampleReach, 1e-12);
  EXPECT_EQ(result.shoulderJoint, "shoulder_lift_joint");
  EXPECT_TRUE(result.shoulderInMap.isApprox(shoulder, 1e-12));
}

TEST(ArmCheck, BaseYawRotatesTheTarget) {
  // Facing north from south of the bottle, 0.48 m short of it: the same arm problem turned
  // by 90 degrees.
  const RobotModel robot = exampleRobot();
  const Pose2D base{8.7, 2.6 - 0.6, M_PI / 2};
  const ArmResult result = checkArmTarget(robot, base, kBottle, nullptr);
  expectReached(robot, base, kBottle, result);
  EXPECT_TRUE(result.targetInArmRoot.isApprox(Eigen::Vector3d(0.48, 0, 0.575), 1e-9))
      << result.targetInArmRoot.transpose();
}

TEST(ArmCheck, ObjectJustBeyondReachIsOutOfWorkspace) {
  const RobotModel robot = exampleRobot();
  const Pose2D base{3.0, 2.0, 0.3};
  const Eigen::Vector3d shoulder = baseInMap(base) * kExampleShoulderOnBase;
  const Eigen::Vector3d direction = Eigen::Vector3d(1, 0.5, 0.4).normalized();
  const Eigen::Vector3d target = shoulder + (kExampleReach + 0.1) * direction;
  const ArmResult result = checkArmTarget(robot, base, target, nullptr);
  EXPECT_EQ(result.verdict, Verdict::OutOfWorkspace);
  EXPECT_NEAR(result.distance, kExampleReach + 0.1, 1e-9);
  EXPECT_NEAR(result.maxReach, kExampleReach, 1e-12);
  EXPECT_EQ(result.q.size(), 0); // no IK was run

  // The same direction 3 cm inside the bound is reached.
  const Eigen::Vector3d inside = shoulder + (kExampleReach - 0.03) * direction;
  expectReached(robot, base, inside, checkArmTarget(robot, base, inside, nullptr));
}

TEST(ArmCheck, NonFiniteTargetIsOutOfWorkspaceNotACrash) {
  const RobotModel robot = exampleRobot();
  const Eigen::Vector3d nan(std::nan(""), 0, 0.5);
  EXPECT_EQ(checkArmTarget(robot, Pose2D{}, nan, nullptr).verdict, Verdict::OutOfWorkspace);
  EXPECT_EQ(checkEndEffector(robot, Pose2D{}, Eigen::Vector3d(0.3, HUGE_VAL, 0.5), nullptr).verdict,
            Verdict::OutOfWorkspace);
  EXPECT_TRUE(candidateBasePoses(robot, nan).empty());
}

TEST(ArmCheck, BottleFromTheStartPoseIsOutOfWorkspace) {
  const RobotModel robot = exampleRobot();
  const Pose2D start{3.0, 2.0, 0};
  const ArmResult result = checkArmTarget(robot, start, kBottle, nullptr);
  EXPECT_EQ(result.verdict, Verdict::OutOfWorkspace);
  EXPECT_NEAR(result.distance,
              (kBottle - (Eigen::Vector3d(3, 2, 0) + kExampleShoulderOnBase)).norm(), 1e-9);
}

TEST(ArmCheck, InsideTheBoundButPastTheJointLimitsIsIkFailed) {
  const RobotModel robot = robotFromUrdf(planarArmUrdf());
  const Pose2D base{1, 1, 0};
  // 0.5 m behind the shoulder: inside the 0.7 m bound, but the pan turns only +-1 rad and the
  // elbow bends only one way, so the tip never gets behind the shoulder.
  const Eigen::Vector3d behind = toMap(robot, base, kPlanarShoulder + Eigen::Vector3d(-0.5, 0, 0));
  const ArmResult result = checkArmTarget(robot, base, behind, nullptr);
  EXPECT_EQ(result.verdict, Verdict::IkFailed);
  EXPECT_NEAR(result.distance, 0.5, 1e-9);
  EXPECT_NEAR(result.maxReach, 0.7, 1e-12);
  EXPECT_GT(result.positionError, 0.1);
  EXPECT_TRUE(robot.arm.withinLimits(result.q, 0)); // the best attempt, inside the limits

  // Too close to the shoulder for a 0.4 / 0.3 m arm (inner hole of the workspace): 5 cm.
  const Eigen::Vector3d close = toMap(robot, base, kPlanarShoulder + Eigen::Vector3d(0.05, 0, 0));
  EXPECT_EQ(checkArmTarget(robot, base, close, nullptr).verdict, Verdict::IkFailed);

  // Ahead of it, the same distance is fine.
  const Eigen::Vector3d ahead = toMap(robot, base, kPlanarShoulder + Eigen::Vector3d(0.5, 0, 0));
  expectReached(robot, base, ahead, checkArmTarget(robot, base, ahead, nullptr));
}

TEST(ArmCheck, PlanarArmSolutionMatchesTheClosedForm) {
  // A 3-4-5 triangle: target 0.5 m ahead of the shoulder, upper arm 0.4, forearm 0.3, so the
  // elbow is square and the upper arm rises atan(0.3/0.4)... measured from the target line:
  // cos(a) = 0.4 / 0.5.
  const RobotModel robot = robotFromUrdf(planarArmUrdf());
  const Pose2D base{0, 0, 0};
  const Eigen::Vector3d target = toMap(robot, base, kPlanarShoulder + Eigen::Vector3d(0.5, 0, 0));
  const ArmResult result = checkArmTarget(robot, base, target, nullptr);
  expectReached(robot, base, target, result);
  EXPECT_NEAR(result.q[0], 0, 1e-3);
  EXPECT_NEAR(result.q[1], -std::acos(0.8), 1e-3); // negative pitch lifts the upper arm
  EXPECT_NEAR(result.q[2], M_PI / 2, 1e-3);
}

TEST(ArmCheck, SetEndTargetsAreInTheArmRootFrame) {
  const RobotModel robot = exampleRobot();
  const Pose2D base{5, 1, 2.0}; // the base pose moves nothing in the arm root frame
  // The set_end points of the example programs (examples/world/README.md).
  for (const Eigen::Vector3d& point :
       {Eigen::Vector3d(0.3, 0.2, 0.5), Eigen::Vector3d(0.3, -0.2, 0.5),
        Eigen::Vector3d(0.25, 0, 0.35)}) {
    const ArmResult result = checkEndEffector(robot, base, point, nullptr);
    ASSERT_EQ(result.verdict, Verdict::Reachable) << point.transpose();
    EXPECT_LT((robot.arm.fk(result.q).translation() - point).norm(), 1e-3);
    EXPECT_TRUE(robot.arm.withinLimits(result.q, 0));
  }
  const ArmResult far = checkEndEffector(robot, base, Eigen::Vector3d(0, 0, 1.2), nullptr);
  EXPECT_EQ(far.verdict, Verdict::OutOfWorkspace);
  EXPECT_NEAR(far.distance, 1.2 - 0.14, 1e-9);
}

} // namespace
} // namespace rcl::verifier::test
