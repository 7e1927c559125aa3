#include "arm/reach.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rcl::verifier {
namespace {

/// Distance from `point` to the line through `origin` along the unit `axis`.
double distanceToAxis(const Eigen::Vector3d& point, const Eigen::Vector3d& origin,
                      const Eigen::Vector3d& axis) {
  const Eigen::Vector3d offset = point - origin;
  return (offset - axis * axis.dot(offset)).norm();
}

// A joint frame origin closer than this to an axis counts as on it (URDF origins are written
// with a few decimals).
constexpr double kOnAxisTolerance = 1e-6;

} // namespace

ReachBound reachBound(const KinematicChain& arm) {
  // The movable joints' frames at q = 0, in the arm root frame. The rigid link between two
  // consecutive joint origins keeps its length whatever q is, so the distances between them
  // bound the reach.
  struct JointFrame {
    Eigen::Vector3d origin;
    Eigen::Vector3d axis;
    const ChainJoint* joint;
  };
  std::vector<JointFrame> frames;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (const ChainJoint& joint : arm.joints()) {
    pose = pose * joint.origin;
    if (joint.movable()) {
      frames.push_back({pose.translation(), pose.linear() * joint.axis, &joint});
    }
  }
  const Eigen::Vector3d tip = pose.translation();

  ReachBound bound;
  bound.shoulder = tip;
  if (frames.empty()) {
    return bound; // a rigid chain reaches exactly its tip
  }
  std::size_t shoulder = 0;
  for (std::size_t k = 1; k < frames.size(); ++k) {
    const bool fixedByEarlierJoints = std::all_of(
        frames.begin(), frames.begin() + static_cast<std::ptrdiff_t>(k), [&](const JointFrame& f) {
          return f.joint->type != JointType::Prismatic &&
                 distanceToAxis(frames[k].origin, f.origin, f.axis) < kOnAxisTolerance;
        });
    if (!fixedByEarlierJoints) {
      break;
    }
    shoulder = k;
  }
  bound.shoulder = frames[shoulder].origin;
  bound.shoulderJoint = frames[shoulder].joint->name;
  for (std::size_t k = shoulder; k < frames.size(); ++k) {
    const Eigen::Vector3d next = k + 1 < frames.size() ? frames[k + 1].origin : tip;
    bound.maxReach += (next - frames[k].origin).norm();
    if (frames[k].joint->type == JointType::Prismatic) {
      const JointLimits& limits = frames[k].joint->limits;
      bound.maxReach += std::max(std::abs(limits.lower), std::abs(limits.upper));
    }
  }
  return bound;
}

} // namespace rcl::verifier
