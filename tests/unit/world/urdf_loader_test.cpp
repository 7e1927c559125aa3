// The robot model from URDF: footprint rules, the arm chain, the gripper joint, and every URDF
// error, including hostile input (entity expansion, a file over the cap, a cycle).

#include "test_support.h"
#include "world/urdf_loader.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>

namespace rcl::verifier::test {
namespace {

std::string fixtureText(const std::string& name) {
  std::ifstream in(fixture(name), std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

RobotSpec specFor(const fs::path& urdf) {
  RobotSpec spec;
  spec.urdf = urdf;
  spec.armRoot = "arm_base_link";
  spec.armTip = "tcp_link";
  spec.gripperJoint = "finger_joint";
  spec.specFile = "world.yaml";
  return spec;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) {
    text.replace(at, from.size(), to);
  }
  return text;
}

RobotModel parse(const std::string& xml, const RobotSpec& spec = specFor("robot.urdf")) {
  return parseRobotModel(xml, spec);
}

LoadError parseError(const std::string& xml, const RobotSpec& spec = specFor("robot.urdf")) {
  return expectLoadError([&] { parseRobotModel(xml, spec); });
}

// A URDF whose base has the given <collision> elements, and the fixture's arm.
std::string withBaseCollisions(const std::string& collisions) {
  std::string xml = fixtureText("robot.urdf");
  const std::size_t begin = xml.find("<collision>");
  const std::size_t end = xml.find("</collision>") + std::string("</collision>").size();
  return xml.replace(begin, end - begin, collisions);
}

TEST(UrdfLoader, FixtureFootprintIsTheOffsetBox) {
  const RobotModel robot = loadRobotModel(specFor(fixture("robot.urdf")));
  EXPECT_EQ(robot.name, "test_bot");
  EXPECT_EQ(robot.baseLink, "base_link");
  ASSERT_EQ(robot.footprint.polygons().size(), 1u);
  EXPECT_TRUE(robot.footprint.circles().empty());
  const auto& box = robot.footprint.polygons()[0].vertices;
  ASSERT_EQ(box.size(), 4u);
  EXPECT_TRUE(box[0].isApprox(Eigen::Vector2d(-0.25, -0.2)));
  EXPECT_TRUE(box[1].isApprox(Eigen::Vector2d(0.35, -0.2)));
  EXPECT_TRUE(box[2].isApprox(Eigen::Vector2d(0.35, 0.2)));
  EXPECT_TRUE(box[3].isApprox(Eigen::Vector2d(-0.25, 0.2)));
  EXPECT_NEAR(robot.footprint.boundingRadius(), std::hypot(0.35, 0.2), 1e-12);
  // The default margin pads it by 5 cm.
  EXPECT_DOUBLE_EQ(robot.footprintMargin, 0.05);
  EXPECT_TRUE(robot.paddedFootprint.contains({0.399, 0.0}));
  EXPECT_FALSE(robot.footprint.contains({0.399, 0.0}));
  EXPECT_FALSE(robot.paddedFootprint.contains({0.41, 0.0}));
  EXPECT_DOUBLE_EQ(robot.lidarRange, 4.0);
}

TEST(UrdfLoader, FixtureArmChainAndGripper) {
  const RobotModel robot = loadRobotModel(specFor(fixture("robot.urdf")));
  const KinematicChain& arm = robot.arm;
  EXPECT_EQ(arm.rootLink(), "arm_base_link");
  EXPECT_EQ(arm.tipLink(), "tcp_link");
  ASSERT_EQ(arm.joints().size(), 4u);
  EXPECT_EQ(arm.joints()[0].name, "shoulder_yaw");
  EXPECT_EQ(arm.joints()[1].name, "shoulder_pitch");
  EXPECT_EQ(arm.joints()[2].name, "elbow");
  EXPECT_EQ(arm.joints()[3].name, "tcp_joint");
  EXPECT_EQ(arm.joints()[3].type, JointType::Fixed);
  EXPECT_EQ(arm.joints()[2].type, JointType::Revolute);
  EXPECT_TRUE(arm.joints()[1].axis.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(arm.joints()[2].origin.translation().isApprox(Eigen::Vector3d(0.3, 0, 0)));
  ASSERT_EQ(arm.dof(), 3);
  EXPECT_TRUE(arm.lowerLimits().isApprox(Eigen::Vector3d(-2.9, -1.5, -2.0)));
  EXPECT_TRUE(arm.upperLimits().isApprox(Eigen::Vector3d(2.9, 1.5, 2.0)));
  EXPECT_DOUBLE_EQ(arm.joints()[0].limits.velocity, 1.5);

  EXPECT_TRUE(
      arm.fk(Eigen::Vector3d::Zero()).translation().isApprox(Eigen::Vector3d(0.55, 0, 0.15)));
  EXPECT_TRUE(arm.fk(Eigen::Vector3d(std::numbers::pi / 2, 0, 0))
                  .translation()
                  .isApprox(Eigen::Vector3d(0, 0.55, 0.15), 1e-12));
  const double pitch = 0.4;
  EXPECT_TRUE(
      arm.fk(Eigen::Vector3d(0, pitch, 0))
          .translation()
          .isApprox(Eigen::Vector3d(0.55 * std::cos(pitch), 0, 0.15 - 0.55 * std::sin(pitch)),
                    1e-12));
  EXPECT_TRUE(robot.baseToArmRoot.translation().isApprox(Eigen::Vector3d(0.2, 0, 0.3)));
  EXPECT_TRUE(robot.baseToArmRoot.linear().isIdentity());

  EXPECT_EQ(robot.gripper.name, "finger_joint");
  EXPECT_EQ(robot.gripper.type, JointType::Prismatic);
  EXPECT_DOUBLE_EQ(robot.gripper.limits.lower, 0.0);
  EXPECT_DOUBLE_EQ(robot.gripper.limits.upper, 0.08);
}

TEST(UrdfLoader, SeveralCollisionShapesAreKeptAndHulled) {
  const std::string xml = withBaseCollisions(
      R"(<collision><origin xyz="0 0 0.1" rpy="0 0 0.7853981633974483"/>
           <geometry><box size="0.2 0.2 0.2"/></geometry></collision>
         <collision><origin xyz="0.5 0 0.2"/><geometry><cylinder radius="0.1" length="0.4"/></geometry></collision>
         <collision><origin xyz="-0.4 0.1 0.3"/><geometry><sphere radius="0.05"/></geometry></collision>
         <collision><origin xyz="0 -0.5 0.1" rpy="1.5707963267948966 0 0"/>
           <geometry><cylinder radius="0.1" length="0.4"/></geometry></collision>)");
  const Footprint footprint = parse(xml).footprint;
  ASSERT_EQ(footprint.circles().size(), 2u); // the upright cylinder and the sphere
  EXPECT_TRUE(footprint.circles()[0].center.isApprox(Eigen::Vector2d(0.5, 0)));
  EXPECT_DOUBLE_EQ(footprint.circles()[0].radius, 0.1);
  EXPECT_TRUE(footprint.circles()[1].center.isApprox(Eigen::Vector2d(-0.4, 0.1)));
  ASSERT_EQ(footprint.polygons().size(), 2u);
  // The yawed box is a diamond reaching 0.1 * sqrt(2) along the axes.
  const ConvexPolygon2D& diamond = footprint.polygons()[0];
  EXPECT_EQ(diamond.vertices.size(), 4u);
  EXPECT_TRUE(diamond.contains({0.14, 0}));
  EXPECT_FALSE(diamond.contains({0.1, 0.1}));
  // The cylinder lying along y (rolled 90 degrees) covers 0.4 m in y and 0.2 m in x.
  const ConvexPolygon2D& lying = footprint.polygons()[1];
  EXPECT_TRUE(lying.contains({0.0, -0.69}));
  EXPECT_TRUE(lying.contains({0.099, -0.31}));
  EXPECT_FALSE(lying.contains({0.0, -0.75}));
  // The hull holds all of them.
  EXPECT_TRUE(footprint.hull().contains({0.59, 0}));
  EXPECT_TRUE(footprint.hull().contains({-0.44, 0.1}));
  EXPECT_TRUE(footprint.hull().contains({0.0, -0.69}));
  EXPECT_NEAR(footprint.boundingRadius(), std::hypot(0.1, 0.7), 1e-12);
}

TEST(UrdfLoader, OptionalSpecValuesAreUsed) {
  RobotSpec spec = specFor("robot.urdf");
  spec.footprintMargin = 0.2;
  spec.lidarRange = 8.0;
  spec.armRoot = "shoulder_link";
  const RobotModel robot = parse(fixtureText("robot.urdf"), spec);
  EXPECT_DOUBLE_EQ(robot.footprintMargin, 0.2);
  EXPECT_DOUBLE_EQ(robot.lidarRange, 8.0);
  EXPECT_TRUE(robot.paddedFootprint.contains({0.549, 0}));
  EXPECT_EQ(robot.arm.dof(), 2);
  EXPECT_TRUE(robot.baseToArmRoot.translation().isApprox(Eigen::Vector3d(0.2, 0, 0.4)));
}

TEST(UrdfErrors, NotXml) {
  const LoadError error = parseError("this is not xml <robot");
  EXPECT_EQ(error.file(), "robot.urdf");
  EXPECT_EQ(error.field(), "");
  EXPECT_EQ(error.problem().rfind("not a valid URDF", 0), 0u) << error.what();
  EXPECT_EQ(
      parseError("<robot name='x'><link name='a'></robot>").problem().rfind("not a valid URDF", 0),
      0u);
  EXPECT_EQ(parseError("").problem().rfind("not a valid URDF", 0), 0u);
}

TEST(UrdfErrors, MissingNamedLinksAndJoints) {
  const std::string xml = fixtureText("robot.urdf");
  RobotSpec spec = specFor("robot.urdf");
  spec.baseLink = "base_footprint";
  LoadError error = parseError(xml, spec);
  EXPECT_EQ(error.file(), "world.yaml");
  EXPECT_EQ(error.field(), "robot.base_link");
  EXPECT_EQ(error.problem().rfind("no link 'base_footprint' in robot.urdf (its links: "
                                  "arm_base_link, base_link, finger_link",
                                  0),
            0u)
      << error.what();

  spec = specFor("robot.urdf");
  spec.armRoot = "arm_root";
  error = parseError(xml, spec);
  EXPECT_EQ(error.field(), "robot.arm.root");
  EXPECT_EQ(error.problem().rfind("no link 'arm_root' in robot.urdf", 0), 0u);

  spec = specFor("robot.urdf");
  spec.armTip = "gripper_tip";
  error = parseError(xml, spec);
  EXPECT_EQ(error.field(), "robot.arm.tip");
  EXPECT_EQ(error.problem().rfind("no link 'gripper_tip' in robot.urdf", 0), 0u);

  spec = specFor("robot.urdf");
  spec.gripperJoint = "claw";
  error = parseError(xml, spec);
  EXPECT_EQ(error.field(), "robot.gripper_joint");
  EXPECT_EQ(error.problem(), "no joint 'claw' in robot.urdf (its joints: arm_mount, elbow, "
                             "finger_joint, shoulder_pitch, shoulder_yaw, tcp_joint)");
}

TEST(UrdfErrors, TipNotBelowRoot) {
  RobotSpec spec = specFor("robot.urdf");
  spec.armRoot = "forearm_link";
  spec.armTip = "shoulder_link"; // above the root
  LoadError error = parseError(fixtureText("robot.urdf"), spec);
  EXPECT_EQ(error.field(), "robot.arm.tip");
  EXPECT_EQ(error.problem(), "link 'shoulder_link' is not below arm root 'forearm_link' in "
                             "robot.urdf (from the tip up: shoulder_link -> arm_base_link -> "
                             "base_link)");
  spec.armRoot = "tcp_link";
  spec.armTip = "finger_link"; // a sibling branch
  EXPECT_EQ(parseError(fixtureText("robot.urdf"), spec).field(), "robot.arm.tip");
  spec.armRoot = spec.armTip = "tcp_link";
  EXPECT_EQ(parseError(fixtureText("robot.urdf"), spec).problem(),
            "is the same link as arm.root ('tcp_link'); the arm needs at least one joint "
            "between them");
}

TEST(UrdfErrors, GripperJointWithoutLimits) {
  RobotSpec spec = specFor("robot.urdf");
  spec.gripperJoint = "tcp_joint";
  const LoadError error = parseError(fixtureText("robot.urdf"), spec);
  EXPECT_EQ(error.field(), "robot.gripper_joint");
  EXPECT_EQ(error.problem(), "joint 'tcp_joint' is fixed; the gripper joint must be prismatic or "
                             "revolute, with limits that bound set_grip");
}

TEST(UrdfErrors, UnsupportedJointInTheArm) {
  const std::string xml =
      replaced(fixtureText("robot.urdf"), R"(<joint name="elbow" type="revolute">)",
               R"(<joint name="elbow" type="floating">)");
  const LoadError error = parseError(xml);
  EXPECT_EQ(error.field(), "robot.arm");
  EXPECT_EQ(error.problem(), "joint 'elbow' between arm.root and arm.tip is floating; an arm may "
                             "only hold fixed, revolute, continuous and prismatic joints");
}

TEST(UrdfErrors, BaseWithoutUsableCollision) {
  LoadError error = parseError(withBaseCollisions(""));
  EXPECT_EQ(error.file(), "robot.urdf");
  EXPECT_EQ(error.problem(),
            "link 'base_link' has no <collision> geometry; the base footprint is made from it");
  error = parseError(withBaseCollisions(
      R"(<collision><geometry><mesh filename="package://bot/base.stl"/></geometry></collision>)"));
  EXPECT_EQ(error.problem(), "link 'base_link': mesh collision geometry cannot be used for the "
                             "footprint; give it a box, cylinder or sphere collision");
}

TEST(UrdfErrors, CyclicUrdf) {
  // a -> b -> a has no root link. It is rejected before urdfdom, which would leak the cycle.
  const std::string xml = R"(<robot name="loop"><link name="a"/><link name="b"/>
    <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
    <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>)";
  const LoadError error = parseError(xml);
  EXPECT_EQ(error.file(), "robot.urdf");
  EXPECT_EQ(error.problem(), "not a valid URDF: the joints form a cycle: a -> b -> a");
  // A link that is its own parent.
  const std::string self = R"(<robot name="self"><link name="a"/>
    <joint name="aa" type="fixed"><parent link="a"/><child link="a"/></joint></robot>)";
  EXPECT_EQ(parseError(self).problem(), "not a valid URDF: the joints form a cycle: a -> a");
  // A link with two parents.
  const std::string twoParents =
      replaced(fixtureText("robot.urdf"), "</robot>",
               R"(<joint name="extra" type="fixed"><parent link="base_link"/>
                  <child link="shoulder_link"/></joint></robot>)");
  EXPECT_EQ(parseError(twoParents).problem(),
            "not a valid URDF: link 'shoulder_link' is the child of two joints ('shoulder_yaw' "
            "and 'extra')");
}

TEST(UrdfErrors, PercentIsRefusedBeforeUrdfdomFormatsIt) {
  // urdfdom hands text of the file to console_bridge as a printf format: "%n" in a name it
  // reports crashed it (the URDF fuzzer). The loader refuses it first, naming the line.
  const std::string xml = R"(<robot name="bad">
<link name="a"/>
<joint name="j%n%s" type="fixed"><parent link="a"/><child link="missing%s"/></joint>
</robot>)";
  const LoadError error = parseError(xml);
  EXPECT_EQ(error.file(), "robot.urdf");
  EXPECT_EQ(error.problem(), "not a valid URDF: '%' on line 3 (urdfdom cannot report errors "
                             "about text holding '%'); remove it");
  // In a comment, which never reaches urdfdom, a '%' is harmless.
  const std::string commented =
      replaced(fixtureText("robot.urdf"), "<robot", "<!-- 100% of the arm's reach -->\n<robot");
  EXPECT_EQ(parse(commented).name, parse(fixtureText("robot.urdf")).name);
}

TEST(UrdfErrors, EntityBombIsHarmless) {
  // Billion laughs: TinyXML 1 does not expand user-defined entities, so this must finish at once
  // with a bounded result (an error or a model whose names hold the literal references).
  std::string bomb = "<?xml version=\"1.0\"?>\n<!DOCTYPE lolz [\n <!ENTITY lol \"lol\">\n";
  for (int i = 1; i <= 9; ++i) {
    bomb += " <!ENTITY lol" + std::to_string(i) + " \"";
    for (int k = 0; k < 10; ++k) {
      bomb += "&lol" + (i == 1 ? std::string() : std::to_string(i - 1)) + ";";
    }
    bomb += "\">\n";
  }
  bomb += "]>\n" + fixtureText("robot.urdf").substr(fixtureText("robot.urdf").find("<robot"));
  bomb = replaced(bomb, R"(<robot name="test_bot">)", R"(<robot name="&lol9;">)");
  const auto start = std::chrono::steady_clock::now();
  try {
    const RobotModel robot = parse(bomb);
    EXPECT_LT(robot.name.size(), 100u);
  } catch (const LoadError& error) {
    EXPECT_EQ(error.problem().rfind("not a valid URDF", 0), 0u) << error.what();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(UrdfErrors, FileOverTheCapIsNotParsed) {
  TempDir dir;
  std::string big = fixtureText("robot.urdf");
  big += "<!--" + std::string(kMaxUrdfBytes, 'x') + "-->\n";
  const fs::path file = dir.write("robot.urdf", big);
  const LoadError error = expectLoadError([&] { loadRobotModel(specFor(file)); });
  EXPECT_EQ(error.file(), file.string());
  EXPECT_EQ(error.problem().rfind("file is 16.0 MB, larger than the limit of 16.0 MB", 0), 0u)
      << error.what();
}

TEST(UrdfErrors, MissingUrdfFile) {
  TempDir dir;
  const LoadError error = expectLoadError([&] { loadRobotModel(specFor(dir / "robot.urdf")); });
  EXPECT_EQ(error.problem(), "file not found");
}

TEST(UrdfLoader, NothingReachesStdout) {
  const std::string printed = captureStdout([] {
    EXPECT_THROW(parse("<robot name='x'><link name='a'></robot>"), LoadError);
    EXPECT_THROW(parse("<robot name='r'><joint name='j' type='revolute'><parent link='a'/>"
                       "<child link='b'/></joint></robot>"),
                 LoadError);
    (void)parse(fixtureText("robot.urdf"));
  });
  EXPECT_EQ(printed, "");
}

} // namespace
} // namespace rcl::verifier::test
