#pragma once
// The arm's workspace bound: a point fixed in the arm root frame (the "shoulder") and a radius
// no tip position can exceed, whatever q. Checked before IK so that a target far away gets a
// clear "out of workspace, 1.23 m from the shoulder, reach 0.78 m" instead of an IK failure.

#include "world/kinematic_chain.h"

#include <Eigen/Core>
#include <string>

namespace rcl::verifier {

struct ReachBound {
  /// Arm root frame. Every joint before it rotates about an axis through it, so it stays put.
  Eigen::Vector3d shoulder = Eigen::Vector3d::Zero();
  /// The movable joint at the shoulder (empty for a chain without movable joints).
  std::string shoulderJoint;
  /// Sum of the rigid distances from the shoulder through the later joint origins to the tip,
  /// plus the longest stroke of each prismatic joint: the triangle inequality along the chain.
  double maxReach = 0;
};

/// The tightest bound of that form: the shoulder is the origin of the last movable joint such
/// that every movable joint before it is revolute (or continuous) with its axis through that
/// origin. For the example robot: the shoulder_lift_joint origin (shoulder_pan's axis passes
/// through it), reach 0.32 + 0.30 + 0.05 + 0.11 = 0.78 m.
ReachBound reachBound(const KinematicChain& arm);

} // namespace rcl::verifier
