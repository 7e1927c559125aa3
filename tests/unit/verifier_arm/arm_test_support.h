#pragma once
// Robots and OctoMaps for the arm tests: the example robot, a small planar arm whose IK has one
// solution (so a test can put an obstacle exactly on a link), and voxel writers.

#include "world/pose2d.h"
#include "world/robot_model.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>

namespace octomap {
class OcTree;
}

namespace rcl::verifier::test {

/// Where the example world's bottle is grasped from: the base pose in front of its table.
constexpr Pose2D kBottleBase{8.1, 2.6, 0};

/// examples/world/robot.urdf, as the example world names its parts.
RobotModel exampleRobot();

/// A RobotModel from URDF text, arm arm_base_link -> tcp_link, gripper finger_joint.
RobotModel robotFromUrdf(const std::string& xml);

/// A 3-DoF arm: pan (z, +-1 rad) at the arm root, shoulder pitch (y, +-1.5 rad) 0.1 m above it,
/// a 0.4 m upper arm along x, an elbow (y) bending only downwards ([0, 2.5] rad), a 0.3 m
/// forearm to tcp_link. Each link is a box along its length. The arm root is 0.5 m up on the
/// base, 0.1 m ahead of its centre. Reach 0.7 m from the shoulder pitch joint, and one IK
/// solution for any reachable point ahead of the shoulder (the elbow cannot flip).
std::string planarArmUrdf();
inline constexpr double kPlanarUpperArm = 0.4;
inline constexpr double kPlanarForearm = 0.3;
/// The shoulder (shoulder_pitch origin) in the arm root frame.
inline const Eigen::Vector3d kPlanarShoulder{0, 0, 0.1};

/// An empty OcTree with the given voxel size.
std::unique_ptr<octomap::OcTree> emptyTree(double resolution);
/// Marks the voxel holding `point` occupied.
void occupy(octomap::OcTree& tree, const Eigen::Vector3d& point);
/// Marks every voxel that overlaps the box occupied.
void occupyBox(octomap::OcTree& tree, const Eigen::AlignedBox3d& box);

/// `point` in the arm root frame, in the map frame for that base pose.
Eigen::Vector3d toMap(const RobotModel& robot, Pose2D base, const Eigen::Vector3d& point);

} // namespace rcl::verifier::test
