// Forward kinematics against closed forms, and the Jacobian against finite differences.

#include "world/kinematic_chain.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <stdexcept>

namespace rcl::verifier {
namespace {

ChainJoint joint(const std::string& name, JointType type, const std::string& parent,
                 const std::string& child, const Eigen::Vector3d& offset,
                 const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ()) {
  ChainJoint j;
  j.name = name;
  j.type = type;
  j.parentLink = parent;
  j.childLink = child;
  j.origin = Eigen::Translation3d(offset) * Eigen::Isometry3d::Identity();
  j.axis = axis;
  if (type == JointType::Revolute) {
    j.limits.lower = -std::numbers::pi;
    j.limits.upper = std::numbers::pi;
  }
  return j;
}

// Two links of length L1, L2 in the xy plane, both joints about z; the tip sits L2 beyond joint 2.
constexpr double kL1 = 0.4;
constexpr double kL2 = 0.3;

KinematicChain planarArm() {
  return KinematicChain("base", "tip",
                        {joint("j1", JointType::Revolute, "base", "link1", Eigen::Vector3d::Zero()),
                         joint("j2", JointType::Revolute, "link1", "link2", {kL1, 0, 0}),
                         joint("tool", JointType::Fixed, "link2", "tip", {kL2, 0, 0})});
}

TEST(KinematicChain, TwoLinkPlanarArmMatchesTheClosedForm) {
  const KinematicChain arm = planarArm();
  ASSERT_EQ(arm.dof(), 2);
  ASSERT_EQ(arm.joints().size(), 3u);
  EXPECT_EQ(arm.variableJoint(1).name, "j2");
  for (const double q1 : {0.0, 0.3, -1.2, 2.5}) {
    for (const double q2 : {0.0, 0.7, -2.0}) {
      const Eigen::Isometry3d tip = arm.fk(Eigen::Vector2d(q1, q2));
      EXPECT_NEAR(tip.translation().x(), kL1 * std::cos(q1) + kL2 * std::cos(q1 + q2), 1e-12);
      EXPECT_NEAR(tip.translation().y(), kL1 * std::sin(q1) + kL2 * std::sin(q1 + q2), 1e-12);
      EXPECT_NEAR(tip.translation().z(), 0.0, 1e-12);
      const Eigen::Matrix3d expected =
          Eigen::AngleAxisd(q1 + q2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      EXPECT_TRUE(tip.linear().isApprox(expected, 1e-12));
    }
  }
}

TEST(KinematicChain, JacobianMatchesFiniteDifferences) {
  const KinematicChain arm(
      "root", "tip",
      {joint("yaw", JointType::Revolute, "root", "a", {0, 0, 0.1}),
       joint("mount", JointType::Fixed, "a", "b", {0.05, 0, 0.02}),
       joint("pitch", JointType::Revolute, "b", "c", {0, 0, 0.05}, Eigen::Vector3d::UnitY()),
       joint("slide", JointType::Prismatic, "c", "d", {0.3, 0, 0}, {1, 0, 0}),
       joint("wrist", JointType::Continuous, "d", "e", {0.1, 0, 0}, {1, 1, 0}),
       joint("tcp", JointType::Fixed, "e", "tip", {0.08, 0.01, 0})});
  ASSERT_EQ(arm.dof(), 4);
  const Eigen::Vector4d q(0.4, -0.3, 0.12, 1.1);
  const KinematicChain::Jacobian jacobian = arm.jacobian(q);
  constexpr double h = 1e-6;
  for (int i = 0; i < arm.dof(); ++i) {
    Eigen::VectorXd plus = q;
    Eigen::VectorXd minus = q;
    plus[i] += h;
    minus[i] -= h;
    const Eigen::Isometry3d a = arm.fk(plus);
    const Eigen::Isometry3d b = arm.fk(minus);
    const Eigen::Vector3d linear = (a.translation() - b.translation()) / (2 * h);
    // Angular velocity from the rotation difference: R(q+h) R(q-h)^T ~ I + [w] 2h.
    const Eigen::AngleAxisd delta(a.linear() * b.linear().transpose());
    const Eigen::Vector3d angular = delta.axis() * delta.angle() / (2 * h);
    EXPECT_TRUE((jacobian.block<3, 1>(0, i).isApprox(linear, 1e-6))) << "column " << i;
    if (angular.norm() > 1e-9) {
      EXPECT_TRUE((jacobian.block<3, 1>(3, i).isApprox(angular, 1e-6))) << "column " << i;
    } else {
      EXPECT_LT((jacobian.block<3, 1>(3, i).norm()), 1e-9);
    }
  }
  // The continuous joint's axis was normalised.
  EXPECT_NEAR(arm.variableJoint(3).axis.norm(), 1.0, 1e-15);
  // linkPoses ends at the tip.
  EXPECT_TRUE(arm.linkPoses(q).back().isApprox(arm.fk(q), 1e-12));
}

TEST(KinematicChain, LimitsAndSizes) {
  const KinematicChain arm = planarArm();
  EXPECT_TRUE(arm.withinLimits(Eigen::Vector2d(0.5, -3.0)));
  EXPECT_FALSE(arm.withinLimits(Eigen::Vector2d(3.5, 0)));
  EXPECT_EQ(arm.clampToLimits(Eigen::Vector2d(3.5, -4)),
            Eigen::Vector2d(std::numbers::pi, -std::numbers::pi));
  EXPECT_EQ(arm.lowerLimits(), Eigen::Vector2d(-std::numbers::pi, -std::numbers::pi));
  EXPECT_THROW((void)arm.fk(Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(KinematicChain("base", "tip",
                              {joint("j1", JointType::Revolute, "elsewhere", "tip", {0, 0, 0})}),
               std::invalid_argument);
  EXPECT_THROW(KinematicChain("base", "tip",
                              {joint("j1", JointType::Revolute, "base", "tip", {0, 0, 0},
                                     Eigen::Vector3d::Zero())}),
               std::invalid_argument);
}

} // namespace
} // namespace rcl::verifier
