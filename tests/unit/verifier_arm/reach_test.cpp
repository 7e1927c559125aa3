// The workspace bound: where the shoulder is and how far the tip can get from it.

#include "arm/reach.h"
#include "arm_test_support.h"

#include <cmath>
#include <gtest/gtest.h>

namespace rcl::verifier::test {
namespace {

TEST(ReachBound, ExampleRobotMeasuresFromTheShoulderLiftAxis) {
  const ReachBound bound = reachBound(exampleRobot().arm);
  // examples/world/README.md: reach 0.32 + 0.30 + 0.05 + 0.11 = 0.78 m from the
  // shoulder_lift_joint axis, 0.14 m above arm_base_link.
  EXPECT_EQ(bound.shoulderJoint, "shoulder_lift_joint");
  EXPECT_TRUE(bound.shoulder.isApprox(Eigen::Vector3d(0, 0, 0.14)));
  EXPECT_NEAR(bound.maxReach, 0.78, 1e-12);
}

TEST(ReachBound, PlanarArm) {
  const ReachBound bound = reachBound(robotFromUrdf(planarArmUrdf()).arm);
  EXPECT_EQ(bound.shoulderJoint, "shoulder_pitch");
  EXPECT_TRUE(bound.shoulder.isApprox(kPlanarShoulder));
  EXPECT_NEAR(bound.maxReach, kPlanarUpperArm + kPlanarForearm, 1e-12);
}

TEST(ReachBound, AnOffsetShoulderStaysAtTheFirstJoint) {
  // The pitch joint 0.05 m to the side of the pan axis swings round it: the bound must then be
  // measured from the pan joint and include that offset.
  std::string xml = planarArmUrdf();
  const std::string pitchOrigin = R"(<origin xyz="0 0 0.1"/>)";
  xml.replace(xml.find(pitchOrigin), pitchOrigin.size(), R"(<origin xyz="0 0.05 0.1"/>)");
  const ReachBound bound = reachBound(robotFromUrdf(xml).arm);
  EXPECT_EQ(bound.shoulderJoint, "pan");
  EXPECT_TRUE(bound.shoulder.isZero());
  EXPECT_NEAR(bound.maxReach, std::hypot(0.05, 0.1) + 0.7, 1e-12);
}

TEST(ReachBound, PrismaticStrokeCounts) {
  // The elbow made a telescope: 0.4 m plus up to 0.2 m along x.
  std::string xml = planarArmUrdf();
  const std::string elbow = R"(<joint name="elbow" type="revolute">)";
  xml.replace(xml.find(elbow), elbow.size(), R"(<joint name="elbow" type="prismatic">)");
  const std::string axis = R"(<axis xyz="0 1 0"/><limit lower="0" upper="2.5")";
  xml.replace(xml.find(axis), axis.size(), R"(<axis xyz="1 0 0"/><limit lower="0" upper="0.2")");
  const ReachBound bound = reachBound(robotFromUrdf(xml).arm);
  EXPECT_EQ(bound.shoulderJoint, "shoulder_pitch");
  EXPECT_NEAR(bound.maxReach, 0.4 + 0.2 + 0.3, 1e-12);
}

} // namespace
} // namespace rcl::verifier::test
