#include "world/urdf_loader.h"

#include "support/enum_names.h"
#include "world/file_io.h"
#include "world/load_error.h"

#include <algorithm>
#include <cmath>
#include <console_bridge/console.h>
#include <map>
#include <mutex>
#include <numbers>
#include <optional>
#include <set>
#include <urdf_parser/urdf_parser.h>

namespace rcl::verifier {
namespace {

using urdf::JointConstSharedPtr;
using urdf::LinkConstSharedPtr;

/// Collects console_bridge messages while installed, so urdfdom prints nothing. console_bridge
/// has one global handler; the mutex keeps concurrent loads from swapping it under each other.
class ConsoleCapture final : public console_bridge::OutputHandler {
public:
  ConsoleCapture() : lock_(mutex()) { console_bridge::useOutputHandler(this); }
  ~ConsoleCapture() override { console_bridge::restorePreviousOutputHandler(); }
  ConsoleCapture(const ConsoleCapture&) = delete;
  ConsoleCapture& operator=(const ConsoleCapture&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN && messages_.size() < 8) {
      messages_.push_back(text);
    }
  }

  std::string joined() const {
    std::string text;
    for (const std::string& message : messages_) {
      text += (text.empty() ? "" : "; ") + message;
    }
    return text;
  }

private:
  static std::mutex& mutex() {
    static std::mutex instance;
    return instance;
  }
  std::lock_guard<std::mutex> lock_;
  std::vector<std::string> messages_;
};

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Quaterniond rotation(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  if (rotation.norm() < 1e-12) {
    rotation = Eigen::Quaterniond::Identity();
  }
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = rotation.normalized().toRotationMatrix();
  transform.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return transform;
}

/// A urdf::Joint's type as the URDF file writes it ("revolute").
std::string typeName(decltype(urdf::Joint::type) type) {
  static constexpr std::string_view kNames[] = {"unknown",  "revolute", "continuous", "prismatic",
                                                "floating", "planar",   "fixed"};
  return std::string(enumName<urdf::Joint::FIXED>(type, kNames));
}

template <typename Map> std::string listNames(const Map& items) {
  constexpr std::size_t kShown = 12;
  std::string text;
  std::size_t count = 0;
  for (const auto& item : items) {
    if (count++ == kShown) {
      text += ", ...";
      break;
    }
    text += (text.empty() ? "" : ", ") + item.first;
  }
  return text.empty() ? "none" : text;
}

class Builder {
public:
  Builder(const urdf::ModelInterface& model, const RobotSpec& spec)
      : model_(model), spec_(spec), urdfName_(detail::displayPath(spec.urdf)),
        specName_(spec.specFile.empty() ? urdfName_ : detail::displayPath(spec.specFile)) {}

  RobotModel build() {
    RobotModel robot;
    robot.name = model_.getName();
    robot.baseLink = spec_.baseLink;
    const LinkConstSharedPtr base = requireLink(spec_.baseLink, "base_link");
    robot.footprint = footprintOf(*base);
    robot.footprintMargin = spec_.footprintMargin;
    robot.paddedFootprint = robot.footprint.inflated(spec_.footprintMargin);
    robot.lidarRange = spec_.lidarRange;
    robot.arm = armChain();
    robot.baseToArmRoot =
        poseInTree(*base).inverse() * poseInTree(*requireLink(spec_.armRoot, "arm.root"));
    robot.gripper = gripper();
    robot.armGeometry = armGeometry(robot.arm);
    robot.bodyGeometry = bodyGeometry(*base, robot.arm);
    return robot;
  }

private:
  [[noreturn]] void failField(const std::string& field, const std::string& problem) const {
    const std::string path = spec_.fieldPrefix.empty() ? field : spec_.fieldPrefix + "." + field;
    throw LoadError(specName_, path, problem);
  }
  [[noreturn]] void failUrdf(const std::string& problem) const {
    throw LoadError(urdfName_, "", problem);
  }

  LinkConstSharedPtr requireLink(const std::string& name, const std::string& field) const {
    LinkConstSharedPtr link = model_.getLink(name);
    if (link == nullptr) {
      failField(field, "no link '" + name + "' in " + urdfName_ +
                           " (its links: " + listNames(model_.links_) + ")");
    }
    return link;
  }

  /// The link's pose relative to the URDF's root link, all joints at zero.
  Eigen::Isometry3d poseInTree(const urdf::Link& link) const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    const urdf::Link* current = &link;
    // urdfdom guarantees a tree; the bound only guards against a malformed one.
    for (std::size_t steps = 0; current->parent_joint != nullptr; ++steps) {
      if (steps > model_.links_.size()) {
        failUrdf("the links do not form a tree (a cycle through '" + link.name + "')");
      }
      pose = toIsometry(current->parent_joint->parent_to_joint_origin_transform) * pose;
      const LinkConstSharedPtr parent = model_.getLink(current->parent_joint->parent_link_name);
      if (parent == nullptr) {
        break;
      }
      current = parent.get();
    }
    return pose;
  }

  Footprint footprintOf(const urdf::Link& base) const {
    std::vector<urdf::CollisionSharedPtr> elements = base.collision_array;
    if (elements.empty() && base.collision != nullptr) {
      elements.push_back(base.collision);
    }
    if (elements.empty()) {
      failUrdf("link '" + base.name +
               "' has no <collision> geometry; the base footprint is made from it");
    }
    std::vector<Circle2D> circles;
    std::vector<ConvexPolygon2D> polygons;
    for (const urdf::CollisionSharedPtr& element : elements) {
      if (element == nullptr || element->geometry == nullptr) {
        failUrdf("link '" + base.name + "' has a <collision> without geometry");
      }
      const Eigen::Isometry3d origin = toIsometry(element->origin);
      const urdf::Geometry& geometry = *element->geometry;
      switch (geometry.type) {
      case urdf::Geometry::SPHERE: {
        const double radius = static_cast<const urdf::Sphere&>(geometry).radius;
        requirePositive(base, "sphere radius", radius);
        circles.push_back({origin.translation().head<2>(), radius});
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
        requirePositive(base, "cylinder radius", cylinder.radius);
        requirePositive(base, "cylinder length", cylinder.length);
        if (std::abs(origin.linear()(2, 2)) > 1 - 1e-9) { // standing upright
          circles.push_back({origin.translation().head<2>(), cylinder.radius});
        } else {
          polygons.push_back(
              projectBox(origin, {2 * cylinder.radius, 2 * cylinder.radius, cylinder.length}));
        }
        break;
      }
      case urdf::Geometry::BOX: {
        const urdf::Vector3& dim = static_cast<const urdf::Box&>(geometry).dim;
        requirePositive(base, "box size", std::min({dim.x, dim.y, dim.z}));
        polygons.push_back(projectBox(origin, {dim.x, dim.y, dim.z}));
        break;
      }
      default:
        failUrdf("link '" + base.name +
                 "': mesh collision geometry cannot be used for the footprint; give it a box, "
                 "cylinder or sphere collision");
      }
    }
    return Footprint(std::move(circles), std::move(polygons));
  }

  void requirePositive(const urdf::Link& base, const char* what, double value) const {
    if (!(value > 0) || !std::isfinite(value)) {
      failUrdf("link '" + base.name + "': " + what + " must be positive");
    }
  }

  static ConvexPolygon2D projectBox(const Eigen::Isometry3d& origin, const Eigen::Vector3d& size) {
    std::vector<Eigen::Vector2d> corners;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d corner((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(),
                                   (i & 4 ? 0.5 : -0.5) * size.z());
      corners.push_back((origin * corner).head<2>());
    }
    return convexHull(std::move(corners));
  }

  KinematicChain armChain() const {
    const LinkConstSharedPtr root = requireLink(spec_.armRoot, "arm.root");
    const LinkConstSharedPtr tip = requireLink(spec_.armTip, "arm.tip");
    if (root == tip) {
      failField("arm.tip", "is the same link as arm.root ('" + spec_.armRoot +
                               "'); the arm needs at least one joint between them");
    }
    std::vector<JointConstSharedPtr> upward;
    std::string ancestors;
    for (const urdf::Link* link = tip.get(); link != root.get();) {
      if (link->parent_joint == nullptr || upward.size() > model_.joints_.size()) {
        failField("arm.tip", "link '" + spec_.armTip + "' is not below arm root '" + spec_.armRoot +
                                 "' in " + urdfName_ + " (from the tip up: " + spec_.armTip +
                                 ancestors + ")");
      }
      upward.push_back(link->parent_joint);
      const LinkConstSharedPtr parent = model_.getLink(link->parent_joint->parent_link_name);
      if (parent == nullptr) {
        failUrdf("joint '" + link->parent_joint->name + "' names a missing parent link");
      }
      link = parent.get();
      ancestors += " -> " + link->name;
    }
    std::vector<ChainJoint> joints;
    for (auto it = upward.rbegin(); it != upward.rend(); ++it) {
      joints.push_back(chainJoint(**it));
    }
    try {
      return KinematicChain(spec_.armRoot, spec_.armTip, std::move(joints));
    } catch (const std::invalid_argument& error) {
      failUrdf(error.what());
    }
  }

  ChainJoint chainJoint(const urdf::Joint& joint) const {
    ChainJoint out;
    out.name = joint.name;
    out.parentLink = joint.parent_link_name;
    out.childLink = joint.child_link_name;
    out.origin = toIsometry(joint.parent_to_joint_origin_transform);
    out.axis = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
    switch (joint.type) {
    case urdf::Joint::FIXED:
      out.type = JointType::Fixed;
      return out;
    case urdf::Joint::REVOLUTE:
      out.type = JointType::Revolute;
      break;
    case urdf::Joint::CONTINUOUS:
      out.type = JointType::Continuous;
      break;
    case urdf::Joint::PRISMATIC:
      out.type = JointType::Prismatic;
      break;
    default:
      failField("arm", "joint '" + joint.name + "' between arm.root and arm.tip is " +
                           typeName(joint.type) +
                           "; an arm may only hold fixed, revolute, continuous and prismatic "
                           "joints");
    }
    if (!(out.axis.norm() > 1e-12)) {
      failUrdf("joint '" + joint.name + "' has a zero axis");
    }
    out.limits = limitsOf(joint);
    return out;
  }

  JointLimits limitsOf(const urdf::Joint& joint) const {
    JointLimits limits;
    if (joint.limits != nullptr) {
      limits.velocity = joint.limits->velocity;
      limits.effort = joint.limits->effort;
    }
    if (joint.type == urdf::Joint::CONTINUOUS) {
      return limits; // unbounded
    }
    if (joint.limits == nullptr) {
      failUrdf("joint '" + joint.name + "' has no <limit>");
    }
    limits.lower = joint.limits->lower;
    limits.upper = joint.limits->upper;
    if (!std::isfinite(limits.lower) || !std::isfinite(limits.upper) ||
        limits.lower > limits.upper) {
      failUrdf("joint '" + joint.name + "' has limits lower=" + std::to_string(limits.lower) +
               " > upper=" + std::to_string(limits.upper));
    }
    return limits;
  }

  GripperJoint gripper() const {
    const JointConstSharedPtr joint = model_.getJoint(spec_.gripperJoint);
    if (joint == nullptr) {
      failField("gripper_joint", "no joint '" + spec_.gripperJoint + "' in " + urdfName_ +
                                     " (its joints: " + listNames(model_.joints_) + ")");
    }
    if (joint->type != urdf::Joint::PRISMATIC && joint->type != urdf::Joint::REVOLUTE) {
      failField("gripper_joint", "joint '" + spec_.gripperJoint + "' is " + typeName(joint->type) +
                                     "; the gripper joint must be prismatic or revolute, with "
                                     "limits that bound set_grip");
    }
    GripperJoint gripper;
    gripper.name = joint->name;
    gripper.type =
        joint->type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
    gripper.limits = limitsOf(*joint);
    return gripper;
  }

  /// Every link that moves with the arm and has collision shapes (ArmLinkGeometry in
  /// robot_model.h says which links count). Unlike the footprint, this never fails: a mesh or a
  /// degenerate shape on an arm link is left out, so URDFs that loaded before still load.
  std::vector<ArmLinkGeometry> armGeometry(const KinematicChain& arm) const {
    const std::vector<ChainJoint>& joints = arm.joints();
    int lastMovable = -1;
    std::set<std::string> chainLinks{arm.rootLink()};
    for (std::size_t i = 0; i < joints.size(); ++i) {
      chainLinks.insert(joints[i].childLink);
      if (joints[i].movable()) {
        lastMovable = static_cast<int>(i);
      }
    }
    std::vector<ArmLinkGeometry> out;
    for (int frame = -1; frame < static_cast<int>(joints.size()); ++frame) {
      const std::string& name = frame < 0 ? arm.rootLink() : joints[frame].childLink;
      const LinkConstSharedPtr link = model_.getLink(name);
      if (link != nullptr) {
        addLinkGeometry(*link, frame, frame >= lastMovable, Eigen::Isometry3d::Identity(),
                        chainLinks, out);
      }
    }
    return out;
  }

  void addLinkGeometry(const urdf::Link& link, int frame, bool gripperLink,
                       const Eigen::Isometry3d& offset, const std::set<std::string>& chainLinks,
                       std::vector<ArmLinkGeometry>& out) const {
    if (link.name == spec_.baseLink) {
      return; // the footprint check's job; its subtree (mast, sensors) is not the arm's
    }
    ArmLinkGeometry geometry;
    geometry.link = link.name;
    geometry.chainJoint = frame;
    geometry.gripper = gripperLink;
    geometry.skippedMeshes = addCollisionShapes(link, offset, geometry.shapes);
    if (!geometry.shapes.empty() || geometry.skippedMeshes > 0) {
      out.push_back(std::move(geometry));
    }
    for (const urdf::JointSharedPtr& joint : link.child_joints) {
      if (joint == nullptr || chainLinks.count(joint->child_link_name) != 0) {
        continue; // chain links are visited in chain order, each in its own frame
      }
      const LinkConstSharedPtr child = model_.getLink(joint->child_link_name);
      if (child == nullptr) {
        continue;
      }
      Eigen::Isometry3d childOffset = offset * toIsometry(joint->parent_to_joint_origin_transform);
      if (joint->name == spec_.gripperJoint && joint->limits != nullptr &&
          std::isfinite(joint->limits->upper)) {
        // Open jaws: the widest the fingers get on the way to a grasp.
        Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
        if (axis.norm() > 1e-12) {
          axis.normalize();
          if (joint->type == urdf::Joint::PRISMATIC) {
            childOffset.translate(axis * joint->limits->upper);
          } else {
            childOffset.rotate(Eigen::AngleAxisd(joint->limits->upper, axis));
          }
        }
      } else if (joint->type != urdf::Joint::FIXED) {
        continue;
      }
      addLinkGeometry(*child, frame, gripperLink, childOffset, chainLinks, out);
    }
  }

  /// base_link's shapes and those of the links fixed to it, down to (not into) the arm. Like
  /// armGeometry, never fails: meshes and degenerate shapes are left out.
  std::vector<BodyGeometry> bodyGeometry(const urdf::Link& base, const KinematicChain& arm) const {
    std::set<std::string> armLinks{arm.rootLink()};
    for (const ChainJoint& joint : arm.joints()) {
      armLinks.insert(joint.childLink);
    }
    std::vector<BodyGeometry> out;
    addBodyGeometry(base, Eigen::Isometry3d::Identity(), armLinks, out);
    return out;
  }

  void addBodyGeometry(const urdf::Link& link, const Eigen::Isometry3d& pose,
                       const std::set<std::string>& armLinks,
                       std::vector<BodyGeometry>& out) const {
    BodyGeometry geometry;
    geometry.link = link.name;
    addCollisionShapes(link, pose, geometry.shapes); // meshes: not part of the footprint check
    if (!geometry.shapes.empty()) {
      out.push_back(std::move(geometry));
    }
    for (const urdf::JointSharedPtr& joint : link.child_joints) {
      if (joint == nullptr || joint->type != urdf::Joint::FIXED ||
          armLinks.count(joint->child_link_name) != 0) {
        continue; // wheels and other moving parts are left out; the arm is checked as the arm
      }
      if (const LinkConstSharedPtr child = model_.getLink(joint->child_link_name)) {
        addBodyGeometry(*child, pose * toIsometry(joint->parent_to_joint_origin_transform),
                        armLinks, out);
      }
    }
  }

  /// The link's <collision> elements as primitive shapes placed by `pose`, appended to
  /// `shapes`; gives how many were meshes, which are left out (degenerate shapes are too).
  static int addCollisionShapes(const urdf::Link& link, const Eigen::Isometry3d& pose,
                                std::vector<CollisionShape>& shapes) {
    std::vector<urdf::CollisionSharedPtr> elements = link.collision_array;
    if (elements.empty() && link.collision != nullptr) {
      elements.push_back(link.collision);
    }
    int meshes = 0;
    for (const urdf::CollisionSharedPtr& element : elements) {
      if (element == nullptr || element->geometry == nullptr) {
        continue;
      }
      if (std::optional<CollisionShape> shape = primitiveShape(*element->geometry)) {
        shape->origin = pose * toIsometry(element->origin);
        shapes.push_back(*shape);
      } else if (element->geometry->type == urdf::Geometry::MESH) {
        ++meshes;
      }
    }
    return meshes;
  }

  static std::optional<CollisionShape> primitiveShape(const urdf::Geometry& geometry) {
    const auto positive = [](double value) { return value > 0 && std::isfinite(value); };
    CollisionShape shape;
    switch (geometry.type) {
    case urdf::Geometry::SPHERE:
      shape.type = CollisionShape::Type::Sphere;
      shape.radius = static_cast<const urdf::Sphere&>(geometry).radius;
      return positive(shape.radius) ? std::optional(shape) : std::nullopt;
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      shape.type = CollisionShape::Type::Cylinder;
      shape.radius = cylinder.radius;
      shape.length = cylinder.length;
      return positive(shape.radius) && positive(shape.length) ? std::optional(shape) : std::nullopt;
    }
    case urdf::Geometry::BOX: {
      const urdf::Vector3& dim = static_cast<const urdf::Box&>(geometry).dim;
      shape.type = CollisionShape::Type::Box;
      shape.size = Eigen::Vector3d(dim.x, dim.y, dim.z);
      return positive(dim.x) && positive(dim.y) && positive(dim.z) ? std::optional(shape)
                                                                   : std::nullopt;
    }
    default:
      return std::nullopt;
    }
  }

  const urdf::ModelInterface& model_;
  const RobotSpec& spec_;
  std::string urdfName_;
  std::string specName_;
};

/// Rejects a link with two parents and a cycle of joints before urdfdom sees them: urdfdom
/// reports a cycle only as "no root link" and leaks the links of the cycle (their shared
/// pointers refer to each other). Returns the problem, or empty when the tree looks sound or the
/// XML is too broken to tell (urdfdom then reports it).
std::string jointTreeProblem(const std::string& xml) {
  TiXmlDocument document;
  document.Parse(xml.c_str());
  const TiXmlElement* robot = document.Error() ? nullptr : document.FirstChildElement("robot");
  if (robot == nullptr) {
    return {};
  }
  std::map<std::string, std::pair<std::string, std::string>> parentOf; // child -> (parent, joint)
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const TiXmlElement* parent = joint->FirstChildElement("parent");
    const TiXmlElement* child = joint->FirstChildElement("child");
    const char* name = joint->Attribute("name");
    const char* parentLink = parent != nullptr ? parent->Attribute("link") : nullptr;
    const char* childLink = child != nullptr ? child->Attribute("link") : nullptr;
    if (name == nullptr || parentLink == nullptr || childLink == nullptr) {
      continue; // urdfdom names the missing part
    }
    const auto [it, inserted] = parentOf.emplace(childLink, std::make_pair(parentLink, name));
    if (!inserted) {
      return "link '" + std::string(childLink) + "' is the child of two joints ('" +
             it->second.second + "' and '" + name + "')";
    }
  }
  for (const auto& [start, unused] : parentOf) {
    std::string path = start;
    std::string link = start;
    for (std::size_t steps = 0; steps <= parentOf.size(); ++steps) {
      const auto up = parentOf.find(link);
      if (up == parentOf.end()) {
        break;
      }
      link = up->second.first;
      path += " -> " + link;
      if (link == start) {
        return "the joints form a cycle: " + path;
      }
    }
  }
  return {};
}

/// The offset of the first '%' outside `<!-- ... -->`, or npos.
size_t percentOutsideComments(std::string_view xml) {
  size_t from = 0;
  while (true) {
    const size_t percent = xml.find('%', from);
    const size_t comment = xml.find("<!--", from);
    if (percent == std::string_view::npos || comment == std::string_view::npos ||
        percent < comment) {
      return percent;
    }
    const size_t end = xml.find("-->", comment + 4);
    if (end == std::string_view::npos) {
      return percent; // an unclosed comment: TinyXML fails on it anyway
    }
    from = end + 3;
  }
}

} // namespace

RobotModel parseRobotModel(std::string_view urdfXml, const RobotSpec& spec) {
  const std::string file = detail::displayPath(spec.urdf);
  if (urdfXml.size() > kMaxUrdfBytes) {
    throw LoadError(file, "",
                    "file is " + detail::formatBytes(urdfXml.size()) +
                        ", larger than the limit of " + detail::formatBytes(kMaxUrdfBytes));
  }
  const std::string xml(urdfXml);
  // urdfdom passes some text of the file to console_bridge as a printf format: a '%' there makes
  // it read arguments that do not exist (the URDF fuzzer crashed it so). Refused before parsing;
  // a comment never reaches urdfdom (TinyXML drops it), so a '%' inside one is harmless.
  if (const size_t percent = percentOutsideComments(xml); percent != std::string::npos) {
    const auto line = 1 + std::count(xml.begin(), xml.begin() + static_cast<long>(percent), '\n');
    throw LoadError(file, "",
                    "not a valid URDF: '%' on line " + std::to_string(line) +
                        " (urdfdom cannot report errors about text holding '%'); "
                        "remove it");
  }
  if (const std::string problem = jointTreeProblem(xml); !problem.empty()) {
    throw LoadError(file, "", "not a valid URDF: " + problem);
  }
  urdf::ModelInterfaceSharedPtr model;
  std::string messages;
  {
    ConsoleCapture capture;
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& error) {
      model.reset();
      messages = error.what();
    }
    if (messages.empty()) {
      messages = capture.joined();
    }
  }
  if (model == nullptr) {
    throw LoadError(file, "",
                    "not a valid URDF" + (messages.empty() ? std::string() : ": " + messages));
  }
  return Builder(*model, spec).build();
}

RobotModel loadRobotModel(const RobotSpec& spec) {
  return parseRobotModel(detail::readFileCapped(spec.urdf, kMaxUrdfBytes), spec);
}

} // namespace rcl::verifier
