#include "arm/arm_collision.h"

#include <cmath>
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <memory>
#include <octomap/OcTree.h>
#include <vector>

namespace rcl::verifier {
namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometry<double>>;

// A gripper link may meet many voxels of its own object before one that matters; FCL stops
// collecting at this many, so it bounds the work and a gripper in a wall still shows up.
constexpr std::size_t kGripperContacts = 4096;

Geometry fclShape(const CollisionShape& shape) {
  switch (shape.type) {
  case CollisionShape::Type::Box:
    return std::make_shared<fcl::Box<double>>(shape.size.x(), shape.size.y(), shape.size.z());
  case CollisionShape::Type::Cylinder: // URDF and FCL both centre it, axis along z
    return std::make_shared<fcl::Cylinder<double>>(shape.radius, shape.length);
  case CollisionShape::Type::Sphere:
    return std::make_shared<fcl::Sphere<double>>(shape.radius);
  }
  return nullptr;
}

/// One shape where it is at some q, with the rigid group it moves with: 0 for the body and the
/// arm root, then one more per movable joint passed.
struct PosedShape {
  const std::string* link;
  int group;
  Geometry geometry;
  Eigen::Isometry3d pose;
};

std::vector<PosedShape> posedShapes(const RobotModel& robot, const Eigen::Isometry3d& armRootInMap,
                                    const Eigen::VectorXd& q) {
  std::vector<PosedShape> shapes;
  const Eigen::Isometry3d baseInMap = armRootInMap * robot.baseToArmRoot.inverse();
  for (const BodyGeometry& body : robot.bodyGeometry) {
    for (const CollisionShape& shape : body.shapes) {
      if (Geometry geometry = fclShape(shape)) {
        shapes.push_back({&body.link, 0, std::move(geometry), baseInMap * shape.origin});
      }
    }
  }
  const std::vector<Eigen::Isometry3d> linkPoses = robot.arm.linkPoses(q);
  std::vector<int> groupAfter; // groupAfter[j]: the group of joints()[j]'s child link
  int group = 0;
  for (const ChainJoint& joint : robot.arm.joints()) {
    group += joint.movable() ? 1 : 0;
    groupAfter.push_back(group);
  }
  for (const ArmLinkGeometry& link : robot.armGeometry) {
    const auto index = static_cast<std::size_t>(link.chainJoint);
    const Eigen::Isometry3d frame =
        armRootInMap * (link.chainJoint < 0 ? Eigen::Isometry3d::Identity() : linkPoses.at(index));
    const int linkGroup = link.chainJoint < 0 ? 0 : groupAfter.at(index);
    for (const CollisionShape& shape : link.shapes) {
      if (Geometry geometry = fclShape(shape)) {
        shapes.push_back({&link.link, linkGroup, std::move(geometry), frame * shape.origin});
      }
    }
  }
  return shapes;
}

bool overlap(const PosedShape& a, const PosedShape& b, Eigen::Vector3d* point) {
  const fcl::CollisionObject<double> first(a.geometry, a.pose);
  const fcl::CollisionObject<double> second(b.geometry, b.pose);
  fcl::CollisionRequest<double> request(1, point != nullptr);
  fcl::CollisionResult<double> result;
  fcl::collide(&first, &second, request, result);
  if (!result.isCollision()) {
    return false;
  }
  if (point != nullptr) {
    *point = result.numContacts() > 0
                 ? result.getContact(0).pos
                 : Eigen::Vector3d((a.pose.translation() + b.pose.translation()) / 2);
  }
  return true;
}

} // namespace

std::optional<ArmContact> findSelfCollision(const RobotModel& robot,
                                            const Eigen::Isometry3d& armRootInMap,
                                            const Eigen::VectorXd& q) {
  const std::vector<PosedShape> now = posedShapes(robot, armRootInMap, q);
  std::vector<PosedShape> home; // posed only when a pair collides
  for (std::size_t i = 0; i < now.size(); ++i) {
    for (std::size_t j = i + 1; j < now.size(); ++j) {
      if (std::abs(now[i].group - now[j].group) < 2) {
        continue;
      }
      Eigen::Vector3d point;
      if (!overlap(now[i], now[j], &point)) {
        continue;
      }
      if (home.empty()) {
        home = posedShapes(robot, armRootInMap,
                           robot.arm.clampToLimits(Eigen::VectorXd::Zero(robot.arm.dof())));
      }
      if (overlap(home[i], home[j], nullptr)) {
        continue;
      }
      const bool iLater = now[i].group > now[j].group;
      return ArmContact{*(iLater ? now[i] : now[j]).link, point, *(iLater ? now[j] : now[i]).link};
    }
  }
  return std::nullopt;
}

std::optional<ArmContact> findArmCollision(const RobotModel& robot,
                                           const Eigen::Isometry3d& armRootInMap,
                                           const Eigen::VectorXd& q, const octomap::OcTree& octree,
                                           const GraspRegion* grasp) {
  // fcl::OcTree wants shared ownership; the caller keeps the tree alive for this call.
  const std::shared_ptr<const octomap::OcTree> borrowed(&octree, [](const octomap::OcTree*) {});
  fcl::CollisionObject<double> tree(std::make_shared<fcl::OcTree<double>>(borrowed));
  const std::vector<Eigen::Isometry3d> linkPoses = robot.arm.linkPoses(q);
  for (const ArmLinkGeometry& link : robot.armGeometry) {
    const Eigen::Isometry3d frame =
        armRootInMap * (link.chainJoint < 0
                            ? Eigen::Isometry3d::Identity()
                            : linkPoses.at(static_cast<std::size_t>(link.chainJoint)));
    const bool filtered = grasp != nullptr && link.gripper;
    for (const CollisionShape& shape : link.shapes) {
      const Geometry geometry = fclShape(shape);
      if (geometry == nullptr) {
        continue;
      }
      fcl::CollisionObject<double> body(geometry, frame * shape.origin);
      fcl::CollisionRequest<double> request(filtered ? kGripperContacts : 1, true);
      fcl::CollisionResult<double> result;
      fcl::collide(&body, &tree, request, result);
      for (std::size_t i = 0; i < result.numContacts(); ++i) {
        const Eigen::Vector3d point = result.getContact(i).pos;
        if (!filtered || !grasp->contains(point)) {
          return ArmContact{link.link, point, {}}; // the OctoMap: no robot link
        }
      }
    }
  }
  return std::nullopt;
}

} // namespace rcl::verifier
