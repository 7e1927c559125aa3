#pragma once
// What the verifier knows about the robot, from its URDF and the world file's `robot:` section.

#include "world/footprint.h"
#include "world/kinematic_chain.h"

#include <Eigen/Geometry>
#include <filesystem>
#include <string>

namespace rcl::verifier {

/// Defaults for the optional `robot:` fields of a world file.
inline constexpr const char* kDefaultBaseLink = "base_link"; // REP 105
inline constexpr double kDefaultFootprintMargin = 0.05;      // metres
inline constexpr double kDefaultLidarRange = 4.0;            // metres

/// Largest URDF accepted; checked before parsing.
inline constexpr std::uintmax_t kMaxUrdfBytes = 16u << 20;

/// Which parts of a URDF make up the robot (the world file's `robot:` section).
struct RobotSpec {
  std::filesystem::path urdf;
  std::string baseLink = kDefaultBaseLink;
  std::string armRoot;
  std::string armTip;
  std::string gripperJoint;
  double footprintMargin = kDefaultFootprintMargin;
  double lidarRange = kDefaultLidarRange;
  /// The file that named the links and joints, for errors such as "world.yaml: field
  /// 'robot.arm.tip': no link 'tcp' in robot.urdf". Empty: errors name the URDF.
  std::filesystem::path specFile;
  std::string fieldPrefix = "robot";
};

struct GripperJoint {
  std::string name;
  JointType type = JointType::Prismatic; // revolute or prismatic
  JointLimits limits;                    // bounds set_grip (metres for a prismatic finger)
};

struct RobotModel {
  std::string name; // <robot name="...">
  std::string baseLink;
  /// base_link's collision geometry on the floor, base_link frame, without the margin.
  Footprint footprint;
  /// footprint.inflated(footprintMargin): what motion checks sweep.
  Footprint paddedFootprint;
  double footprintMargin = kDefaultFootprintMargin;
  double lidarRange = kDefaultLidarRange;
  /// The arm from robot.arm.root to robot.arm.tip.
  KinematicChain arm;
  /// The arm root's pose in the base_link frame, any joints between them at zero.
  Eigen::Isometry3d baseToArmRoot = Eigen::Isometry3d::Identity();
  GripperJoint gripper;
};

} // namespace rcl::verifier
