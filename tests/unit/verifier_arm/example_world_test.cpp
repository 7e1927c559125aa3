// The example world in 3-D: every object of rcl-world.yaml as a solid voxel box, written to a
// .bt and read back through the world's OctoMap loader, then the grasps its README promises.
// (The example world itself has no .bt; this is the fixture a generator would write.)

#include "arm/arm_check.h"
#include "arm_test_support.h"
#include "world/octomap_loader.h"
#include "world/world_loader.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <unistd.h>

namespace rcl::verifier::test {
namespace {

namespace fs = std::filesystem;
using Verdict = ArmResult::Verdict;

Eigen::AlignedBox3d boxOf(const WorldObject& object) {
  return objectBox(object.x, object.y, object.z, object.sizeX, object.sizeY, object.sizeZ);
}

class ExampleWorld3D : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    world_ = new World(loadWorld(fs::path(RCL_EXAMPLE_WORLD_DIR) / "rcl-world.yaml"));
    auto tree = emptyTree(0.05);
    for (const WorldObject& object : world_->objects) {
      occupyBox(*tree, boxOf(object));
    }
    const fs::path file =
        fs::temp_directory_path() / ("rcl-arm-test-" + std::to_string(::getpid()) + ".bt");
    ASSERT_TRUE(tree->writeBinary(file.string()));
    octree_ = new std::shared_ptr<const octomap::OcTree>(loadOctomap(file));
    fs::remove(file);
  }
  static void TearDownTestSuite() {
    delete octree_;
    delete world_;
  }

  static ArmResult grasp(const std::string& name, Pose2D base) {
    const WorldObject* object = world_->findObject(name);
    EXPECT_NE(object, nullptr) << name;
    ArmCheckOptions options;
    options.targetBox = boxOf(*object);
    return checkArmTarget(world_->robot, base, object->center(), octree_->get(), options);
  }

  static World* world_;
  static std::shared_ptr<const octomap::OcTree>* octree_;
};

World* ExampleWorld3D::world_ = nullptr;
std::shared_ptr<const octomap::OcTree>* ExampleWorld3D::octree_ = nullptr;

constexpr double kDegree = M_PI / 180;

TEST_F(ExampleWorld3D, TheReadmeGraspsAreFreeAmongTheFurniture) {
  // examples/world/README.md: "the bottle is graspable from (8.1, 2.6, 0), the cup from
  // (9.1, 1.67, 90), the remote from (9.925, 6.9, 90)".
  for (const auto& [name, base] :
       {std::pair{"bottle", Pose2D{8.1, 2.6, 0}}, std::pair{"cup", Pose2D{9.1, 1.67, 90 * kDegree}},
        std::pair{"remote", Pose2D{9.925, 6.9, 90 * kDegree}}}) {
    const ArmResult result = grasp(name, base);
    EXPECT_EQ(result.verdict, Verdict::Reachable)
        << name << ": " << toString(result.verdict) << " " << result.blockingLink << " at "
        << result.collisionPoint.transpose();
    EXPECT_LT((result.tipInMap - world_->findObject(name)->center()).norm(), 1e-3) << name;
  }
}

TEST_F(ExampleWorld3D, TheBottleIsOutOfReachFromTheStart) {
  const ArmResult result = grasp("bottle", world_->start);
  EXPECT_EQ(result.verdict, Verdict::OutOfWorkspace);
  EXPECT_GT(result.distance, 5.0);
}

TEST_F(ExampleWorld3D, ReachingIntoTheCounterCollides) {
  // A point 5 cm inside the kitchen counter's top (x 8.5-11.85, y 0.15-0.75, 0.9 m high) from
  // the free floor north of it: the tip must enter the counter's voxels, and they are not an
  // object being grasped.
  const Pose2D base{10.0, 1.3, -90 * kDegree};
  const Eigen::Vector3d inside(10.0, 0.6, 0.85);
  const Eigen::Vector3d inArmRoot = armRootInMap(world_->robot, base).inverse() * inside;
  const ArmResult result = checkEndEffector(world_->robot, base, inArmRoot, octree_->get());
  ASSERT_EQ(result.verdict, Verdict::Collision);
  EXPECT_FALSE(result.blockingLink.empty());
  EXPECT_LE(result.collisionPoint.y(), 0.75 + 0.05);
}

TEST_F(ExampleWorld3D, MicrobenchmarkArmCheckWithOctomap) {
  constexpr int kRuns = 50;
  const auto start = std::chrono::steady_clock::now();
  int reachable = 0;
  for (int i = 0; i < kRuns; ++i) {
    reachable += grasp("bottle", Pose2D{8.1, 2.6, 0}).verdict == Verdict::Reachable ? 1 : 0;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[ bench    ] checkArmTarget(bottle, example world OctoMap, %zu leaves at 0.05 m): "
              "%.2f ms per check\n",
              (*octree_)->getNumLeafNodes(), 1e3 * seconds / kRuns);
  EXPECT_EQ(reachable, kRuns);
}

} // namespace
} // namespace rcl::verifier::test
