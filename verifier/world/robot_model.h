#pragma once
// What the verifier knows about the robot, from its URDF and the world file's `robot:` section.

#include "world/footprint.h"
#include "world/kinematic_chain.h"

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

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

/// A primitive URDF <collision> shape. Meshes are not kept (see ArmLinkGeometry::skippedMeshes).
struct CollisionShape {
  enum class Type : std::uint8_t { Box, Cylinder, Sphere };
  Type type = Type::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero(); // box: full edge lengths, metres
  double radius = 0;                              // cylinder, sphere
  double length = 0;                              // cylinder, along its own z axis
  /// The shape's pose in the frame it moves with (ArmLinkGeometry::chainJoint).
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
};

/// The collision shapes of one link that moves with the arm, for arm-vs-OctoMap checks.
/// Links in the chain are listed, and links hanging off them that are not in the chain: through
/// fixed joints, or through the gripper joint posed at its upper limit (jaws open, as before a
/// grasp). Other movable side joints are not followed. base_link is never listed: the footprint
/// check covers it.
struct ArmLinkGeometry {
  std::string link; // the URDF link, named in a collision report
  /// The frame the shapes move with: -1 the arm root, else the child link of
  /// arm.joints()[chainJoint] (KinematicChain::linkPoses order).
  int chainJoint = -1;
  /// Rigidly attached to the tip: moves with the last movable joint (or is a finger). A grasp
  /// may touch its object with these links (arm_check.h).
  bool gripper = false;
  std::vector<CollisionShape> shapes;
  int skippedMeshes = 0; // <collision> meshes left out: the check cannot see them
};

/// The collision shapes of a link rigid with the base (base_link and what is fixed to it, such
/// as a mast, but not the arm), in the base_link frame: what the arm must not run into.
struct BodyGeometry {
  std::string link;
  std::vector<CollisionShape> shapes; // origins in the base_link frame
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
  /// Collision geometry of the arm's links, root to tip; links without shapes are left out.
  std::vector<ArmLinkGeometry> armGeometry;
  /// base_link and the links fixed to it that are not the arm, for arm self-collision checks.
  std::vector<BodyGeometry> bodyGeometry;
};

} // namespace rcl::verifier
