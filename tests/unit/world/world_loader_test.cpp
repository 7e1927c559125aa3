// World files: all fields, only the required ones, and each error naming file, field, problem.

#include "test_support.h"
#include "world/world_loader.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <octomap/OcTree.h>

namespace rcl::verifier::test {
namespace {

TEST(WorldLoader, OnlyTheRequiredFields) {
  const World world = loadWorld(fixture("world_minimal.yaml"));
  EXPECT_EQ(world.map.width(), 8);
  EXPECT_EQ(world.map.height(), 6);
  EXPECT_DOUBLE_EQ(world.map.resolution(), 0.5);
  EXPECT_DOUBLE_EQ(world.map.origin().x, -1.0);
  EXPECT_EQ(world.map.at({3, 2}), OccupancyGrid::kOccupied); // the pillar
  EXPECT_EQ(world.map.at({5, 4}), OccupancyGrid::kUnknown);  // the unexplored corner
  EXPECT_EQ(world.map.at({1, 1}), OccupancyGrid::kFree);
  // truth defaults to the map and shares its cells.
  EXPECT_FALSE(world.hasSeparateTruth);
  EXPECT_TRUE(world.truth.sharesCellsWith(world.map));
  EXPECT_EQ(world.truthMetadata.image, world.mapMetadata.image);
  EXPECT_EQ(world.octomap, nullptr);
  EXPECT_EQ(world.robot.baseLink, "base_link");
  EXPECT_DOUBLE_EQ(world.robot.footprintMargin, kDefaultFootprintMargin);
  EXPECT_DOUBLE_EQ(world.robot.lidarRange, kDefaultLidarRange);
  EXPECT_EQ(world.robot.arm.dof(), 3);
  EXPECT_DOUBLE_EQ(world.start.x, 0.0);
  EXPECT_DOUBLE_EQ(world.start.y, 0.0);
  EXPECT_DOUBLE_EQ(world.start.yaw, 0.0);
  EXPECT_TRUE(world.objects.empty());
  EXPECT_TRUE(world.userInputs.empty());
  EXPECT_EQ(world.findObject("bottle"), nullptr);
}

class WorldFiles : public ::testing::Test {
protected:
  void SetUp() override {
    for (const char* name :
         {"house.yaml", "house.pgm", "house_truth.yaml", "house_truth.pgm", "robot.urdf"}) {
      fs::copy_file(fixture(name), dir_ / name);
    }
  }
  fs::path worldFile(const std::string& yaml) { return dir_.write("world.yaml", yaml); }
  LoadError errorFor(const std::string& yaml) {
    const fs::path file = worldFile(yaml);
    return expectLoadError([&] { loadWorld(file); });
  }
  // A valid world with one line replaced (or removed when `to` is empty).
  static std::string minimal(const std::string& from = "", const std::string& to = "") {
    std::string yaml = "map: house.yaml\n"
                       "robot:\n"
                       "  urdf: robot.urdf\n"
                       "  arm: {root: arm_base_link, tip: tcp_link}\n"
                       "  gripper_joint: finger_joint\n"
                       "start: {x: 0.0, y: 0.0}\n";
    if (!from.empty()) {
      const std::size_t at = yaml.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      yaml.replace(at, from.size(), to);
    }
    return yaml;
  }
  TempDir dir_;
};

TEST_F(WorldFiles, EveryField) {
  octomap::OcTree tree(0.1);
  tree.updateNode(octomap::point3d(1.0f, 0.5f, 0.8f), true);
  ASSERT_TRUE(tree.writeBinary((dir_ / "house.bt").string()));
  const World world = loadWorld(worldFile(R"(map: house.yaml
truth: house_truth.yaml
octomap: house.bt
robot:
  urdf: robot.urdf
  base_link: base_link
  arm: {root: arm_base_link, tip: tcp_link}
  gripper_joint: finger_joint
  footprint_margin: 0.1
  lidar_range: 6.5
start: {x: 0.5, y: 0.25, yaw: 90}
objects:
  - {name: bottle, x: 1.2, y: 0.5, z: 0.75, size: [0.07, 0.07, 0.25]}
  - {name: table,  x: 1.4, y: 0.5, z: 0.0,  size: [1.2, 0.8, 0.75]}
  - {name: remote, x: 2.0, y: 1.5, z: 0.45, size: [0.05, 0.15, 0.02], visible: false}
user_inputs: ["bring me the bottle", "thanks"]
)"));
  EXPECT_TRUE(world.hasSeparateTruth);
  EXPECT_FALSE(world.truth.sharesCellsWith(world.map));
  EXPECT_EQ(world.map.at({6, 4}), OccupancyGrid::kUnknown);
  EXPECT_EQ(world.truth.at({6, 4}), OccupancyGrid::kOccupied); // revealed obstacle
  EXPECT_EQ(world.truth.at({5, 4}), OccupancyGrid::kFree);
  ASSERT_NE(world.octomap, nullptr);
  EXPECT_DOUBLE_EQ(world.octomap->getResolution(), 0.1);
  const octomap::OcTreeNode* node = world.octomap->search(1.0, 0.5, 0.8);
  ASSERT_NE(node, nullptr);
  EXPECT_TRUE(world.octomap->isNodeOccupied(node));
  EXPECT_DOUBLE_EQ(world.robot.footprintMargin, 0.1);
  EXPECT_DOUBLE_EQ(world.robot.lidarRange, 6.5);
  EXPECT_TRUE(world.robot.paddedFootprint.contains({0.449, 0}));
  EXPECT_DOUBLE_EQ(world.start.x, 0.5);
  EXPECT_DOUBLE_EQ(world.start.y, 0.25);
  EXPECT_NEAR(world.start.yaw, std::numbers::pi / 2, 1e-15);
  ASSERT_EQ(world.objects.size(), 3u);
  const WorldObject& bottle = world.objects[0];
  EXPECT_EQ(bottle.name, "bottle");
  EXPECT_DOUBLE_EQ(bottle.x, 1.2);
  EXPECT_DOUBLE_EQ(bottle.z, 0.75);
  EXPECT_DOUBLE_EQ(bottle.sizeZ, 0.25);
  EXPECT_TRUE(bottle.visible);
  EXPECT_TRUE(bottle.center().isApprox(Eigen::Vector3d(1.2, 0.5, 0.875)));
  ASSERT_NE(world.findObject("remote"), nullptr);
  EXPECT_FALSE(world.findObject("remote")->visible);
  EXPECT_EQ(world.userInputs, (std::vector<std::string>{"bring me the bottle", "thanks"}));
}

TEST_F(WorldFiles, StartYawInDegreesIsNormalised) {
  const World world =
      loadWorld(worldFile(minimal("{x: 0.0, y: 0.0}", "{x: 0.0, y: 0.0, yaw: 270}")));
  EXPECT_NEAR(world.start.yaw, -std::numbers::pi / 2, 1e-12);
}

TEST_F(WorldFiles, RequiredFieldsMissing) {
  LoadError error = errorFor(minimal("map: house.yaml\n", ""));
  EXPECT_EQ(error.file(), (dir_ / "world.yaml").string());
  EXPECT_EQ(error.field(), "map");
  EXPECT_EQ(error.problem(), "required field is missing");
  EXPECT_EQ(errorFor(minimal("  urdf: robot.urdf\n", "")).field(), "robot.urdf");
  EXPECT_EQ(errorFor(minimal("  arm: {root: arm_base_link, tip: tcp_link}\n", "")).field(),
            "robot.arm");
  EXPECT_EQ(errorFor(minimal("tip: tcp_link", "")).field(), "robot.arm.tip");
  EXPECT_EQ(errorFor(minimal("  gripper_joint: finger_joint\n", "")).field(),
            "robot.gripper_joint");
  EXPECT_EQ(errorFor(minimal("start: {x: 0.0, y: 0.0}\n", "")).field(), "start");
  EXPECT_EQ(errorFor(minimal("{x: 0.0, y: 0.0}", "{x: 0.0}")).field(), "start.y");
}

TEST_F(WorldFiles, WrongTypes) {
  LoadError error = errorFor(minimal("{x: 0.0, y: 0.0}", "{x: left, y: 0.0}"));
  EXPECT_EQ(error.field(), "start.x");
  EXPECT_EQ(error.problem(), "expected a number, got 'left'");
  EXPECT_EQ(std::string(error.what()),
            (dir_ / "world.yaml").string() + ": field 'start.x': expected a number, got 'left'");
  error = errorFor(minimal("start: {x: 0.0, y: 0.0}", "start: [0, 0]"));
  EXPECT_EQ(error.field(), "start");
  EXPECT_EQ(error.problem(), "expected a mapping of fields, got a list of 2");
  error = errorFor(minimal("map: house.yaml", "map: [house.yaml]"));
  EXPECT_EQ(error.problem(), "expected a name or path, got a list of 1");
  error = errorFor(minimal("  gripper_joint: finger_joint\n",
                           "  gripper_joint: finger_joint\n  footprint_margin: -0.1\n"));
  EXPECT_EQ(error.field(), "robot.footprint_margin");
  EXPECT_EQ(error.problem(), "expected a number >= 0, got -0.1");
  error = errorFor(minimal("  gripper_joint: finger_joint\n",
                           "  gripper_joint: finger_joint\n  lidar_range: 0\n"));
  EXPECT_EQ(error.field(), "robot.lidar_range");
  EXPECT_EQ(error.problem(), "expected a positive number, got 0");
  error = errorFor(minimal() + "user_inputs: [[nested]]\n");
  EXPECT_EQ(error.field(), "user_inputs[0]");
  EXPECT_EQ(error.problem(), "expected a string, got a list of 1");
  error = errorFor(minimal() + "objects: {name: bottle}\n");
  EXPECT_EQ(error.field(), "objects");
  EXPECT_EQ(error.problem(), "expected a list of objects, got a mapping");
}

TEST_F(WorldFiles, UnknownFieldsAreErrors) {
  LoadError error = errorFor(minimal() + "objets: []\n");
  EXPECT_EQ(error.field(), "objets");
  EXPECT_EQ(error.problem(), "unknown field (expected one of: map, truth, octomap, robot, start, "
                             "objects, user_inputs)");
  error = errorFor(minimal() + "objects:\n  - {name: cup, x: 1, y: 1, z: 0, size: [1, 1, 1], "
                               "vissible: false}\n");
  EXPECT_EQ(error.field(), "objects[0].vissible");
}

TEST_F(WorldFiles, ObjectErrors) {
  const std::string cup = "  - {name: cup, x: 1, y: 1, z: 0, size: [0.1, 0.1, 0.1]}\n";
  LoadError error = errorFor(minimal() + "objects:\n" + cup +
                             "  - {name: plate, x: 1, y: 1, z: 0, size: [0.1, 0.1]}\n");
  EXPECT_EQ(error.field(), "objects[1].size");
  EXPECT_EQ(error.problem(), "expected a list of 3 numbers [sx, sy, sz], got a list of 2");
  error =
      errorFor(minimal() + "objects:\n  - {name: cup, x: 1, y: 1, z: 0, size: [0.1, 0, 0.1]}\n");
  EXPECT_EQ(error.field(), "objects[0].size");
  EXPECT_EQ(error.problem(), "sizes must be positive, got [0.1, 0, 0.1]");
  error = errorFor(minimal() + "objects:\n  - {name: cup, x: 1, y: 1, z: 0, size: [0.1, -2, 1]}\n");
  EXPECT_EQ(error.problem(), "sizes must be positive, got [0.1, -2, 1]");
  error = errorFor(minimal() + "objects:\n" + cup + cup);
  EXPECT_EQ(error.field(), "objects[1].name");
  EXPECT_EQ(error.problem(), "duplicate object name 'cup' (also objects[0])");
  error = errorFor(minimal() + "objects:\n  - {name: cup, x: 1, y: 1, size: [1, 1, 1]}\n");
  EXPECT_EQ(error.field(), "objects[0].z");
  EXPECT_EQ(error.problem(), "required field is missing");
}

TEST_F(WorldFiles, ReferencedFilesMustExist) {
  LoadError error = errorFor(minimal("map: house.yaml", "map: hose.yaml"));
  EXPECT_EQ(error.file(), (dir_ / "world.yaml").string());
  EXPECT_EQ(error.field(), "map");
  EXPECT_EQ(error.problem(), "'" + (dir_ / "hose.yaml").string() + "': file not found");
  EXPECT_EQ(error.line(), 1);
  error = errorFor(minimal() + "octomap: missing.bt\n");
  EXPECT_EQ(error.field(), "octomap");
  fs::create_directory(dir_ / "maps");
  error = errorFor(minimal("map: house.yaml", "map: maps"));
  EXPECT_EQ(error.problem(), "'" + (dir_ / "maps").string() + "': is a directory, not a file");
}

TEST_F(WorldFiles, ErrorsInsideNamedFilesNameThoseFiles) {
  // A bad map YAML: the error names the map file and its field.
  dir_.write("house.yaml", "image: house.pgm\nresolution: abc\norigin: [0, 0, 0]\n"
                           "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  LoadError error = errorFor(minimal());
  EXPECT_EQ(error.file(), (dir_ / "house.yaml").string());
  EXPECT_EQ(error.field(), "resolution");
  // A link the URDF lacks: the error names the world file's field.
  fs::copy_file(fixture("house.yaml"), dir_ / "house.yaml", fs::copy_options::overwrite_existing);
  error = errorFor(minimal("tip: tcp_link", "tip: tool0"));
  EXPECT_EQ(error.file(), (dir_ / "world.yaml").string());
  EXPECT_EQ(error.field(), "robot.arm.tip");
  EXPECT_EQ(error.problem().rfind("no link 'tool0' in " + (dir_ / "robot.urdf").string(), 0), 0u)
      << error.what();
  // A corrupt octomap.
  dir_.write("house.bt", "# Octomap OcTree binary file\nsize 10\nres 0.1\ndata\n\xff");
  error = errorFor(minimal() + "octomap: house.bt\n");
  EXPECT_EQ(error.file(), (dir_ / "house.bt").string());
}

TEST_F(WorldFiles, StartMustBeOnTheMap) {
  const LoadError error = errorFor(minimal("{x: 0.0, y: 0.0}", "{x: 10.0, y: 0.0}"));
  EXPECT_EQ(error.field(), "start");
  EXPECT_EQ(error.problem(), "(10, 0) is outside the map, which spans x -1 .. 3, y -1 .. 2");
}

TEST_F(WorldFiles, AFailedLoadLeavesNothingBehind) {
  World world = loadWorld(worldFile(minimal()));
  const fs::path bad = worldFile(minimal("tip: tcp_link", "tip: nowhere"));
  EXPECT_THROW(world = loadWorld(bad), LoadError);
  EXPECT_EQ(world.robot.arm.tipLink(), "tcp_link");
  EXPECT_EQ(world.map.width(), 8);
}

TEST_F(WorldFiles, NothingReachesStdout) {
  const std::string printed = captureStdout([&] {
    (void)loadWorld(worldFile(minimal()));
    EXPECT_THROW((void)loadWorld(worldFile(minimal("tip: tcp_link", "tip: nowhere"))), LoadError);
    dir_.write("robot.urdf", "<robot name='broken'><link name='a'></robot>");
    EXPECT_THROW((void)loadWorld(worldFile(minimal())), LoadError);
  });
  EXPECT_EQ(printed, "");
}

} // namespace
} // namespace rcl::verifier::test
