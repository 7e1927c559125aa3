#include "arm_test_support.h"

#include "arm/arm_check.h"
#include "world/urdf_loader.h"

#include <cmath>
#include <octomap/OcTree.h>

namespace rcl::verifier::test {
namespace {

RobotSpec armSpec(const std::filesystem::path& urdf) {
  RobotSpec spec;
  spec.urdf = urdf;
  spec.armRoot = "arm_base_link";
  spec.armTip = "tcp_link";
  spec.gripperJoint = "finger_joint";
  return spec;
}

} // namespace

RobotModel exampleRobot() {
  return loadRobotModel(armSpec(std::filesystem::path(RCL_EXAMPLE_WORLD_DIR) / "robot.urdf"));
}

RobotModel robotFromUrdf(const std::string& xml) {
  return parseRobotModel(xml, armSpec("test.urdf"));
}

std::string planarArmUrdf() {
  return R"(<?xml version="1.0"?>
<robot name="planar_arm">
  <link name="base_link">
    <collision><origin xyz="0 0 0.2"/><geometry><box size="0.4 0.3 0.4"/></geometry></collision>
  </link>
  <link name="arm_base_link"/>
  <joint name="arm_mount" type="fixed">
    <parent link="base_link"/><child link="arm_base_link"/><origin xyz="0.1 0 0.5"/>
  </joint>
  <link name="shoulder_link"/>
  <joint name="pan" type="revolute">
    <parent link="arm_base_link"/><child link="shoulder_link"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="upper_arm_link">
    <collision><origin xyz="0.2 0 0"/><geometry><box size="0.4 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="shoulder_pitch" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <link name="forearm_link">
    <collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/><origin xyz="0.4 0 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="2.5" effort="1" velocity="1"/>
  </joint>
  <link name="tcp_link"/>
  <joint name="tcp_joint" type="fixed">
    <parent link="forearm_link"/><child link="tcp_link"/><origin xyz="0.3 0 0"/>
  </joint>
  <link name="finger_link"/>
  <joint name="finger_joint" type="prismatic">
    <parent link="forearm_link"/><child link="finger_link"/><origin xyz="0.3 0 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.05" effort="1" velocity="0.1"/>
  </joint>
</robot>
)";
}

std::unique_ptr<octomap::OcTree> emptyTree(double resolution) {
  return std::make_unique<octomap::OcTree>(resolution);
}

void occupy(octomap::OcTree& tree, const Eigen::Vector3d& point) {
  tree.updateNode(octomap::point3d(static_cast<float>(point.x()), static_cast<float>(point.y()),
                                   static_cast<float>(point.z())),
                  true);
}

void occupyBox(octomap::OcTree& tree, const Eigen::AlignedBox3d& box) {
  // Half-voxel steps through the closed box reach every voxel it overlaps.
  const double step = tree.getResolution() / 2;
  const Eigen::Vector3d size = box.sizes();
  const auto steps = [&](double extent) { return static_cast<int>(std::ceil(extent / step)); };
  for (int i = 0; i <= steps(size.x()); ++i) {
    for (int j = 0; j <= steps(size.y()); ++j) {
      for (int k = 0; k <= steps(size.z()); ++k) {
        const Eigen::Vector3d point = box.min() + Eigen::Vector3d(i, j, k) * step;
        occupy(tree, point.cwiseMin(box.max()));
      }
    }
  }
}

Eigen::Vector3d toMap(const RobotModel& robot, Pose2D base, const Eigen::Vector3d& point) {
  return armRootInMap(robot, base) * point;
}

} // namespace rcl::verifier::test
