// The URDF loader's arm collision geometry (RobotModel::armGeometry): which links count, in
// which frame their shapes move, which are the gripper.

#include "arm_test_support.h"
#include "world/urdf_loader.h"

#include <algorithm>
#include <gtest/gtest.h>

namespace rcl::verifier::test {
namespace {

const ArmLinkGeometry* find(const RobotModel& robot, const std::string& link) {
  for (const ArmLinkGeometry& geometry : robot.armGeometry) {
    if (geometry.link == link) {
      return &geometry;
    }
  }
  return nullptr;
}

int chainIndexOf(const RobotModel& robot, const std::string& childLink) {
  const auto& joints = robot.arm.joints();
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].childLink == childLink) {
      return static_cast<int>(i);
    }
  }
  return -2;
}

TEST(ArmGeometry, ExampleRobotLinksRootToTipWithFingers) {
  const RobotModel robot = exampleRobot();
  std::vector<std::string> links;
  for (const ArmLinkGeometry& geometry : robot.armGeometry) {
    links.push_back(geometry.link);
  }
  // The chain in order (tcp_link has no geometry; the mast and the base hang off base_link, not
  // the arm), then the fingers hanging off gripper_link, in urdfdom's order.
  ASSERT_EQ(links.size(), 8u);
  const std::vector<std::string> chain = {"arm_base_link", "shoulder_link", "upper_arm_link",
                                          "forearm_link",  "wrist_link",    "gripper_link"};
  EXPECT_EQ(std::vector<std::string>(links.begin(), links.begin() + 6), chain);
  std::sort(links.begin() + 6, links.end());
  EXPECT_EQ(links[6], "left_finger_link");
  EXPECT_EQ(links[7], "right_finger_link");
  for (const ArmLinkGeometry& geometry : robot.armGeometry) {
    const bool gripper =
        geometry.link == "gripper_link" || geometry.link.find("finger") != std::string::npos;
    EXPECT_EQ(geometry.gripper, gripper) << geometry.link;
    EXPECT_EQ(geometry.skippedMeshes, 0);
    ASSERT_EQ(geometry.shapes.size(), 1u) << geometry.link;
  }
  EXPECT_EQ(find(robot, "arm_base_link")->chainJoint, -1);
  EXPECT_EQ(find(robot, "upper_arm_link")->chainJoint, chainIndexOf(robot, "upper_arm_link"));
  // Fingers move with gripper_link, the tip's rigid body.
  EXPECT_EQ(find(robot, "left_finger_link")->chainJoint, chainIndexOf(robot, "gripper_link"));

  const CollisionShape& upperArm = find(robot, "upper_arm_link")->shapes[0];
  EXPECT_EQ(upperArm.type, CollisionShape::Type::Cylinder);
  EXPECT_DOUBLE_EQ(upperArm.radius, 0.04);
  EXPECT_DOUBLE_EQ(upperArm.length, 0.32);
  EXPECT_TRUE(upperArm.origin.translation().isApprox(Eigen::Vector3d(0, 0, 0.16)));

  // finger_joint at its upper limit (0.08, open): origin (0, -0.04, 0.04) + 0.08 along y, then
  // the finger's own collision origin (0, 0.0075, 0.04).
  const CollisionShape& left = find(robot, "left_finger_link")->shapes[0];
  EXPECT_EQ(left.type, CollisionShape::Type::Box);
  EXPECT_TRUE(left.size.isApprox(Eigen::Vector3d(0.02, 0.015, 0.08)));
  EXPECT_TRUE(left.origin.translation().isApprox(Eigen::Vector3d(0, 0.0475, 0.08)));
  const CollisionShape& right = find(robot, "right_finger_link")->shapes[0];
  EXPECT_TRUE(right.origin.translation().isApprox(Eigen::Vector3d(0, -0.0475, 0.08)));
}

TEST(ArmGeometry, MeshesAreCountedNotFatalAndTheBaseIsLeftOut) {
  std::string xml = planarArmUrdf();
  const std::string forearmBox = R"(<geometry><box size="0.3 0.04 0.04"/></geometry>)";
  xml.replace(xml.find(forearmBox), forearmBox.size(),
              R"(<geometry><mesh filename="forearm.stl"/></geometry>)");
  const RobotModel robot = robotFromUrdf(xml);
  const ArmLinkGeometry* forearm = find(robot, "forearm_link");
  ASSERT_NE(forearm, nullptr);
  EXPECT_TRUE(forearm->shapes.empty());
  EXPECT_EQ(forearm->skippedMeshes, 1);
  EXPECT_TRUE(forearm->gripper); // the child of the last movable joint
  EXPECT_FALSE(find(robot, "upper_arm_link")->gripper);
  EXPECT_EQ(find(robot, "base_link"), nullptr);
  EXPECT_EQ(find(robot, "arm_base_link"), nullptr); // no <collision>

  // An arm rooted at base_link: the base box stays the footprint's, not an arm link.
  RobotSpec spec;
  spec.urdf = "test.urdf";
  spec.armRoot = "base_link";
  spec.armTip = "tcp_link";
  spec.gripperJoint = "finger_joint";
  const RobotModel fromBase = parseRobotModel(planarArmUrdf(), spec);
  EXPECT_EQ(find(fromBase, "base_link"), nullptr);
  EXPECT_NE(find(fromBase, "upper_arm_link"), nullptr);
}

} // namespace
} // namespace rcl::verifier::test
