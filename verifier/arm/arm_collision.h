#pragma once
// The arm links at a configuration against an OctoMap, with FCL (fcl::OcTree over the
// octomap::OcTree). FCL stays inside arm_collision.cpp: it costs seconds per including file.

#include "world/robot_model.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

namespace octomap {
class OcTree;
}

namespace rcl::verifier {

/// Where the gripper links may touch occupied voxels (arm_check.h says why).
struct GraspRegion {
  Eigen::Vector3d center = Eigen::Vector3d::Zero(); // map frame
  double radius = 0;
  std::optional<Eigen::AlignedBox3d> box; // already grown by a voxel
  bool contains(const Eigen::Vector3d& point) const {
    return (point - center).norm() <= radius || (box && box->contains(point));
  }
};

struct ArmContact {
  std::string link;      // ArmLinkGeometry::link
  Eigen::Vector3d point; // map frame, FCL's contact point
  std::string other;     // self-collision: the robot's own link it hits; empty for the OctoMap
};

/// The first link (robot.armGeometry order, root to tip) whose shapes overlap an occupied voxel
/// at q, or nothing. Voxels FCL reports inside `grasp` are skipped for gripper links only.
/// Unknown space is not an obstacle here (the OctoMap holds what was seen occupied).
std::optional<ArmContact> findArmCollision(const RobotModel& robot,
                                           const Eigen::Isometry3d& armRootInMap,
                                           const Eigen::VectorXd& q, const octomap::OcTree& octree,
                                           const GraspRegion* grasp);

/// The arm against the robot itself at q: arm links against the body (RobotModel::bodyGeometry)
/// and against each other. Pairs that cannot collide are skipped: links moving together, links
/// one movable joint apart (a joint's two links touch by design), and pairs that already
/// overlap at the home pose (q = 0 clamped to the limits), which URDFs draw as mounted — the
/// rule MoveIt's setup assistant uses to build its allowed-collision matrix. `link` is the one
/// farther along the chain.
std::optional<ArmContact> findSelfCollision(const RobotModel& robot,
                                            const Eigen::Isometry3d& armRootInMap,
                                            const Eigen::VectorXd& q);

} // namespace rcl::verifier
