// set_grip against the gripper joint's limits.

#include "arm/arm_check.h"
#include "arm_test_support.h"

#include <gtest/gtest.h>
#include <limits>

namespace rcl::verifier::test {
namespace {

TEST(GripCheck, ExampleFingerJointLimits) {
  const RobotModel robot = exampleRobot();
  for (const double width : {0.0, 0.04, 0.08}) {
    const GripResult result = checkGrip(robot, width);
    EXPECT_TRUE(result.ok) << width;
    EXPECT_DOUBLE_EQ(result.lower, 0.0);
    EXPECT_DOUBLE_EQ(result.upper, 0.08);
    EXPECT_EQ(result.description, "finger_joint allows 0 to 0.08 m");
  }
  // Beyond either limit, and the generic static range's top (0.8).
  for (const double width : {-0.001, 0.0801, 0.081, 0.8, std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity()}) {
    EXPECT_FALSE(checkGrip(robot, width).ok) << width;
  }
}

TEST(GripCheck, RevoluteGripperSpeaksRadians) {
  std::string xml = planarArmUrdf();
  const std::string finger = R"(<joint name="finger_joint" type="prismatic">)";
  xml.replace(xml.find(finger), finger.size(), R"(<joint name="finger_joint" type="revolute">)");
  const RobotModel robot = robotFromUrdf(xml);
  const GripResult result = checkGrip(robot, 0.05);
  EXPECT_TRUE(result.ok);
  EXPECT_EQ(result.description, "finger_joint allows 0 to 0.05 rad");
  EXPECT_FALSE(checkGrip(robot, 0.06).ok);
}

} // namespace
} // namespace rcl::verifier::test
