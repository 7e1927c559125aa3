#pragma once
// The arm checks of the runtime verifier (spec section 8): grasp/place targets, set_end points
// and set_grip widths against the robot model, and base poses from which a target is in reach.
//
// Frames: the map frame is the world's (x east, y north, z up, floor at z = 0); the base stands
// on the floor at a Pose2D; the arm root is robot.baseToArmRoot on the base. A target is reached
// when the tip link's origin is within IkOptions::tolerance (1 mm) of it; the tip's orientation
// is free (position-only IK, ik_solver.h).
//
// Order of the checks: workspace bound (reach.h), then IK within the joint limits over several
// deterministic seeds, then, with an OctoMap, the arm links at the IK solution against it. A
// solution that collides does not end the search: the next seeds may find one that does not.
//
// Grasping touches the object: for a target (not for set_end) the gripper links
// (ArmLinkGeometry::gripper: rigid on the tip, and the fingers) may touch occupied voxels
// within `targetClearance` of the target and, when `targetBox` is given, inside the object's
// box grown by one voxel on every side (which takes in the top layer of what it stands on).
// Every other link counts every voxel.

#include "arm/ik_solver.h"
#include "world/pose2d.h"
#include "world/robot_model.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace octomap {
class OcTree;
}

namespace rcl::verifier {

/// Radius around a grasp/place target in which the gripper links may touch voxels, metres.
inline constexpr double kTargetClearance = 0.10;

struct ArmResult {
  enum class Verdict { Reachable, OutOfWorkspace, IkFailed, Collision };
  Verdict verdict = Verdict::IkFailed;
  Eigen::VectorXd q;        // the IK solution (Reachable / Collision); IkFailed: the best attempt
  double distance = 0;      // distance from the shoulder (reach.h) to the target, metres
  double maxReach = 0;      // the chain's reach bound, metres
  double positionError = 0; // best IK residual
  std::string blockingLink; // Collision: the arm link that hits the OctoMap (or blockingWith)
  Eigen::Vector3d collisionPoint = Eigen::Vector3d::Zero(); // Collision: map frame
  // For messages and the robot state after the step:
  /// Collision with the robot itself: the link blockingLink hits (base_link, a mast, another
  /// arm link). Empty when the OctoMap is what blocks.
  std::string blockingWith;
  std::string shoulderJoint; // where `distance` is measured from
  Eigen::Vector3d shoulderInMap = Eigen::Vector3d::Zero();
  Eigen::Vector3d targetInArmRoot = Eigen::Vector3d::Zero();
  Eigen::Vector3d tipInMap = Eigen::Vector3d::Zero(); // fk(q) in the map frame
  int solutionsTried = 0; // converged IK solutions checked against the OctoMap
};

std::string_view toString(ArmResult::Verdict verdict);

struct ArmCheckOptions {
  IkOptions ik;
  double targetClearance = kTargetClearance;
  /// The grasped/placed object's box (map frame, axis-aligned as WorldObject is).
  std::optional<Eigen::AlignedBox3d> targetBox;
  /// The arm against the robot's own body and links (arm_collision.h), checked with the
  /// OctoMap: with no OctoMap the spec limits arm checks to reach, IK and joint limits.
  bool selfCollision = true;
};

/// The box of a detected object, for ArmCheckOptions::targetBox.
Eigen::AlignedBox3d objectBox(double x, double y, double z, double sizeX, double sizeY,
                              double sizeZ);

/// target in the MAP frame (grasp/place: the object's box centre, WorldObject::center()); base
/// = robot pose on the floor. octree null: no arm collision check.
ArmResult checkArmTarget(const RobotModel& robot, Pose2D base, const Eigen::Vector3d& targetInMap,
                         const octomap::OcTree* octree);
ArmResult checkArmTarget(const RobotModel& robot, Pose2D base, const Eigen::Vector3d& targetInMap,
                         const octomap::OcTree* octree, const ArmCheckOptions& options);

/// set_end x, y, z: target in the arm root link frame. Nothing is exempt from collision: the tip
/// is meant to be moved into free space.
ArmResult checkEndEffector(const RobotModel& robot, Pose2D base,
                           const Eigen::Vector3d& targetInArmRoot, const octomap::OcTree* octree);
/// targetClearance and targetBox do not apply to set_end.
ArmResult checkEndEffector(const RobotModel& robot, Pose2D base,
                           const Eigen::Vector3d& targetInArmRoot, const octomap::OcTree* octree,
                           const ArmCheckOptions& options);

/// Base poses (map frame), best first, from which checkArmTarget would be Reachable ignoring
/// obstacles: a ring of `count` poses facing the target, the shoulder at a comfortable 75 % of
/// the reach from it (60 % or 90 % where that fails IK), the first with the base west of the
/// target facing east, then counter-clockwise round it. Fewer when some angle has no reachable
/// distance; none when the target's height is out of reach. The caller filters them against
/// the map (footprint) and the OctoMap.
std::vector<Pose2D> candidateBasePoses(const RobotModel& robot, const Eigen::Vector3d& targetInMap,
                                       int count = 16);

/// set_grip: whether a width (metres; radians for a revolute gripper joint) lies within the
/// URDF gripper joint's limits.
struct GripResult {
  bool ok = false;
  double lower = 0;
  double upper = 0;
  std::string description; // "finger_joint allows 0 to 0.08 m"
};
GripResult checkGrip(const RobotModel& robot, double width);

/// The map-frame pose of the base and of the arm root for a base pose.
Eigen::Isometry3d baseInMap(Pose2D base);
Eigen::Isometry3d armRootInMap(const RobotModel& robot, Pose2D base);

} // namespace rcl::verifier
