// The arm against the robot itself: the body geometry the loader keeps, the pairs skipped, and
// a check that turns a solution down because the arm passes through the robot.

#include "arm/arm_check.h"
#include "arm/arm_collision.h"
#include "arm_test_support.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

namespace rcl::verifier::test {
namespace {

using Verdict = ArmResult::Verdict;

TEST(SelfCollision, ExampleBodyIsTheBaseBoxAndTheMast) {
  const RobotModel robot = exampleRobot();
  ASSERT_EQ(robot.bodyGeometry.size(), 2u); // wheels, laser and camera have no <collision>
  EXPECT_EQ(robot.bodyGeometry[0].link, "base_link");
  EXPECT_EQ(robot.bodyGeometry[1].link, "mast_link");
  const CollisionShape& mast = robot.bodyGeometry[1].shapes.at(0);
  EXPECT_EQ(mast.type, CollisionShape::Type::Cylinder);
  // mast_joint (-0.15, 0, 0.3) then the cylinder's own origin 0.45 up.
  EXPECT_TRUE(mast.origin.translation().isApprox(Eigen::Vector3d(-0.15, 0, 0.75)));
}

TEST(SelfCollision, HomePoseAndReachedTargetsAreFree) {
  const RobotModel robot = exampleRobot();
  const Eigen::Isometry3d root = armRootInMap(robot, Pose2D{});
  EXPECT_FALSE(findSelfCollision(robot, root, Eigen::VectorXd::Zero(robot.arm.dof())));
  // arm_base_link touches the base top by design (same rigid body), shoulder_link sits on it
  // (one joint apart): neither is reported.
  const ArmResult result =
      checkEndEffector(robot, Pose2D{}, Eigen::Vector3d(0.3, 0.2, 0.5), nullptr);
  ASSERT_EQ(result.verdict, Verdict::Reachable);
  EXPECT_FALSE(findSelfCollision(robot, root, result.q));
}

TEST(SelfCollision, UpperArmSwungBackHitsTheMast) {
  const RobotModel robot = exampleRobot();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.arm.dof());
  q[1] = -1.9; // shoulder lift: the upper arm leans back and down towards the mast
  const auto contact = findSelfCollision(robot, armRootInMap(robot, Pose2D{}), q);
  ASSERT_TRUE(contact);
  EXPECT_EQ(contact->link, "upper_arm_link");
  EXPECT_TRUE(contact->other == "mast_link" || contact->other == "base_link") << contact->other;
}

// The planar arm with a small block fixed to the base right where its upper arm passes on the
// way to a target 0.5 m ahead of the shoulder (its only IK solution).
std::string planarArmWithPost() {
  std::string xml = planarArmUrdf();
  const Eigen::Vector3d upperArmMiddle = (kPlanarShoulder * 2 + Eigen::Vector3d(0.32, 0, 0.24)) / 2;
  const Eigen::Vector3d onBase = Eigen::Vector3d(0.1, 0, 0.5) + upperArmMiddle; // arm_mount
  const std::string post =
      R"(<link name="post_link"><collision><geometry><box size="0.03 0.1 0.03"/></geometry>)"
      R"(</collision></link><joint name="post_joint" type="fixed"><parent link="base_link"/>)"
      R"(<child link="post_link"/><origin xyz=")" +
      std::to_string(onBase.x()) + " 0 " + std::to_string(onBase.z()) + R"("/></joint>)";
  xml.insert(xml.find("</robot>"), post);
  return xml;
}

TEST(SelfCollision, ArmThroughItsOwnBodyIsACollision) {
  const RobotModel robot = robotFromUrdf(planarArmWithPost());
  ASSERT_EQ(robot.bodyGeometry.size(), 2u);
  const Pose2D base{1, 1, 0};
  const Eigen::Vector3d target = toMap(robot, base, kPlanarShoulder + Eigen::Vector3d(0.5, 0, 0));
  const auto empty = emptyTree(0.05);
  const ArmResult result = checkArmTarget(robot, base, target, empty.get());
  ASSERT_EQ(result.verdict, Verdict::Collision);
  EXPECT_EQ(result.blockingLink, "upper_arm_link");
  EXPECT_EQ(result.blockingWith, "post_link");

  // Switched off, or with no OctoMap (the spec's "reach, IK and joint limits only"): reachable.
  ArmCheckOptions options;
  options.selfCollision = false;
  EXPECT_EQ(checkArmTarget(robot, base, target, empty.get(), options).verdict, Verdict::Reachable);
  EXPECT_EQ(checkArmTarget(robot, base, target, nullptr).verdict, Verdict::Reachable);
  // Without the post the same target is free.
  const RobotModel plain = robotFromUrdf(planarArmUrdf());
  EXPECT_EQ(checkArmTarget(plain, base, target, empty.get()).verdict, Verdict::Reachable);
}

} // namespace
} // namespace rcl::verifier::test
