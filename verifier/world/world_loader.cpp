#include "world/world_loader.h"

#include "support/number_format.h"
#include "world/file_io.h"
#include "world/load_error.h"
#include "world/map_loader.h"
#include "world/octomap_loader.h"
#include "world/urdf_loader.h"
#include "world/world_objects.h"
#include "world/yaml_fields.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace rcl::verifier {
namespace {

/// A path field: resolved against the world file, and the file must exist.
std::filesystem::path referencedFile(const detail::Fields& fields,
                                     const std::filesystem::path& world, std::string_view key) {
  const YAML::Node node = fields.require(key);
  std::filesystem::path target = detail::resolveRelativeTo(world, fields.text(key));
  detail::requireReferencedFile(world, fields.path(key), target, detail::lineOf(node));
  return target;
}

RobotSpec readRobot(const detail::Fields& top, const std::filesystem::path& worldFile) {
  const detail::Fields robot(top.file(), top.require("robot"), "robot");
  robot.rejectUnknown(
      {"urdf", "base_link", "arm", "gripper_joint", "footprint_margin", "lidar_range"});
  RobotSpec spec;
  spec.urdf = referencedFile(robot, worldFile, "urdf");
  spec.baseLink = robot.textOr("base_link", kDefaultBaseLink);
  const detail::Fields arm(top.file(), robot.require("arm"), "robot.arm");
  arm.rejectUnknown({"root", "tip"});
  spec.armRoot = arm.text("root");
  spec.armTip = arm.text("tip");
  spec.gripperJoint = robot.text("gripper_joint");
  spec.footprintMargin = robot.nonNegativeNumberOr("footprint_margin", kDefaultFootprintMargin);
  if (const auto range = robot.find("lidar_range")) {
    spec.lidarRange =
        detail::toNumber(*range, top.file(), robot.path("lidar_range"), "a positive number");
    if (spec.lidarRange <= 0) {
      robot.fail("lidar_range",
                 "expected a positive number, got " +
                     formatNumber(spec.lidarRange, NumberFormat::yaml()),
                 *range);
    }
  }
  spec.specFile = worldFile;
  spec.fieldPrefix = "robot";
  return spec;
}

Pose2D readStart(const detail::Fields& top) {
  const detail::Fields start(top.file(), top.require("start"), "start");
  start.rejectUnknown({"x", "y", "yaw"});
  const double yawDegrees = start.numberOr("yaw", 0.0);
  const double yaw = std::remainder(yawDegrees * std::numbers::pi / 180.0, 2 * std::numbers::pi);
  return {start.number("x"), start.number("y"), yaw};
}

std::vector<std::string> readUserInputs(const detail::Fields& top) {
  std::vector<std::string> inputs;
  const auto list = top.find("user_inputs");
  if (!list) {
    return inputs;
  }
  if (!list->IsSequence()) {
    top.fail("user_inputs", "expected a list of strings, got " + detail::describe(*list), *list);
  }
  for (std::size_t i = 0; i < list->size(); ++i) {
    const YAML::Node item = (*list)[i];
    if (!item.IsScalar()) {
      throw LoadError(top.file(), "user_inputs[" + std::to_string(i) + "]",
                      "expected a string, got " + detail::describe(item), detail::lineOf(item));
    }
    inputs.push_back(item.Scalar());
  }
  return inputs;
}

void requireStartOnMap(const detail::Fields& top, const OccupancyGrid& map, const Pose2D& start) {
  if (map.worldToCell({start.x, start.y})) {
    return;
  }
  double minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;
  for (const Point2 corner :
       {Point2{0, 0}, Point2{static_cast<double>(map.width()), 0},
        Point2{0, static_cast<double>(map.height())},
        Point2{static_cast<double>(map.width()), static_cast<double>(map.height())}}) {
    const Point2 world = map.gridToWorld(corner);
    minX = std::min(minX, world.x);
    maxX = std::max(maxX, world.x);
    minY = std::min(minY, world.y);
    maxY = std::max(maxY, world.y);
  }
  const auto number = [](double value) { return formatNumber(value, NumberFormat::yaml()); };
  top.fail("start",
           "(" + number(start.x) + ", " + number(start.y) + ") is outside the map, which spans x " +
               number(minX) + " .. " + number(maxX) + ", y " + number(minY) + " .. " + number(maxY),
           top.require("start"));
}

} // namespace

const WorldObject* World::findObject(std::string_view name) const {
  const auto it = std::find_if(objects.begin(), objects.end(),
                               [&](const WorldObject& object) { return object.name == name; });
  return it == objects.end() ? nullptr : &*it;
}

World loadWorld(const std::filesystem::path& worldFile) {
  const std::string file = detail::displayPath(worldFile);
  const YAML::Node root = detail::loadYamlMapping(worldFile, kMaxWorldYamlBytes);
  const detail::Fields top(file, root, "");
  detail::rejectUnknownWorldKeys(top);

  // Every field is checked before any named file is read, so a typo is reported first.
  const std::filesystem::path mapPath = referencedFile(top, worldFile, "map");
  std::optional<std::filesystem::path> truthPath;
  if (top.find("truth")) {
    truthPath = referencedFile(top, worldFile, "truth");
  }
  std::optional<std::filesystem::path> octomapPath;
  if (top.find("octomap")) {
    octomapPath = referencedFile(top, worldFile, "octomap");
  }
  const RobotSpec spec = readRobot(top, worldFile);
  const Pose2D start = readStart(top);
  std::vector<WorldObject> objects = detail::readObjects(top);
  std::vector<std::string> userInputs = readUserInputs(top);

  World world;
  world.file = worldFile;
  world.mapMetadata = loadMapMetadata(mapPath);
  world.map = loadMapImage(world.mapMetadata);
  if (truthPath) {
    world.truthMetadata = loadMapMetadata(*truthPath);
    world.truth = loadMapImage(world.truthMetadata);
    world.hasSeparateTruth = true;
  } else {
    world.truthMetadata = world.mapMetadata;
    world.truth = world.map; // shares the cells until one is written
  }
  requireStartOnMap(top, world.map, start);
  if (octomapPath) {
    world.octomap = loadOctomap(*octomapPath);
  }
  world.robot = loadRobotModel(spec);
  world.start = start;
  world.objects = std::move(objects);
  world.userInputs = std::move(userInputs);
  return world;
}

} // namespace rcl::verifier
