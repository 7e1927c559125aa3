// Clearance margins through the verifier: each verified motion records its margin to the known
// obstacles (motion/clearance_margin.h), the verification JSON and the closed loop's JSON show
// it (docs/verification-json.md), and the smallest is found per pass and per loop.
#include "api/clearance.h"
#include "api/verification_json.h"
#include "runtime_fixture.h"
#include "support/number_format.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace rcl::verifier::test {
namespace {

/// How far the padded footprint reaches to the left of the base origin (+y at yaw 0).
double leftReach(const Footprint& footprint) {
  double reach = 0;
  for (const ConvexPolygon2D& p : footprint.polygons()) {
    for (const auto& v : p.vertices) {
      reach = std::max(reach, v.y());
    }
  }
  for (const Circle2D& c : footprint.circles()) {
    reach = std::max(reach, c.center.y() + c.radius);
  }
  return reach;
}

/// The room with a wall whose south face is y = 3.0 m, 0.5 m north of the robot's start line.
World roomWithWall() {
  World world = roomWorld();
  fill(world.map, 0.1, 3.0, 9.9, 3.1, OccupancyGrid::kOccupied);
  world.truth = world.map;
  return world;
}

TEST(Clearance, ForwardAlongAWallRecordsItsSideDistance) {
  const World world = roomWithWall();
  auto c = compile("forward 2;\n");
  const VerificationResult r = verifyCompiled(*c, world);
  ASSERT_EQ(r.status, VerificationStatus::Complete);
  ASSERT_EQ(r.verified.size(), 1u);
  ASSERT_TRUE(r.verified[0].clearance);
  const double expected = 0.5 - leftReach(world.robot.paddedFootprint);
  EXPECT_NEAR(r.verified[0].clearance->distance, expected, 1e-9);
  EXPECT_NEAR(r.verified[0].clearance->obstacle.y, 3.0, 1e-9);
  const auto best = smallestClearance(r);
  ASSERT_TRUE(best);
  EXPECT_EQ(best->step, &r.verified[0]);
}

TEST(Clearance, TurnInPlaceReachesTheFootprintsRadius) {
  const World world = roomWithWall();
  auto c = compile("turnleft 90;\n");
  const VerificationResult r = verifyCompiled(*c, world);
  ASSERT_EQ(r.verified.size(), 1u);
  ASSERT_TRUE(r.verified[0].clearance);
  // A quarter turn to the left swings the front-left corner through north.
  EXPECT_NEAR(r.verified[0].clearance->distance, 0.5 - world.robot.paddedFootprint.boundingRadius(),
              1e-9);
}

TEST(Clearance, GotoRecordsItsPathsSmallestMargin) {
  const World world = roomWithWall();
  auto c = compile("slam;\ngoto 5, 2.5, 90;\n");
  const VerificationResult r = verifyCompiled(*c, world);
  ASSERT_EQ(r.status, VerificationStatus::Complete);
  ASSERT_EQ(r.verified.size(), 2u);
  EXPECT_FALSE(r.verified[0].clearance) << "slam is no motion";
  const VerifiedStep& step = r.verified[1];
  ASSERT_TRUE(step.clearance);
  const auto again = pathMargin(world.map, world.robot.paddedFootprint, step.path);
  ASSERT_TRUE(again);
  EXPECT_DOUBLE_EQ(step.clearance->distance, again->distance);
  // Free, and no more than the straight line along y = 2.5 keeps before the final turn.
  EXPECT_GT(step.clearance->distance, 0);
  EXPECT_LE(step.clearance->distance, 0.5 - leftReach(world.robot.paddedFootprint) + 1e-9);
}

TEST(Clearance, OpenSpaceAndStepsThatAreNotMotionsHaveNone) {
  World world = roomWorld();
  world.start = Pose2D{3, 2.5, 0}; // every wall more than 1 m from the robot's drive
  auto c = compile("x = 1;\nforward 2;\nsay \"done\";\n");
  const VerificationResult r = verifyCompiled(*c, world);
  ASSERT_EQ(r.verified.size(), 3u);
  for (const VerifiedStep& step : r.verified) {
    EXPECT_FALSE(step.clearance);
  }
  EXPECT_FALSE(smallestClearance(r));
  EXPECT_TRUE(verifiedAMotion(r));
  EXPECT_EQ(clearanceText(c->source(), smallestClearance(r)), "no known obstacle within 1 m");
  const nlohmann::ordered_json j = verificationJson(*c, r);
  ASSERT_EQ(j["clearance"].size(), 1u); // the one motion
  EXPECT_EQ(j["clearance"][0]["line"], 2);
  EXPECT_TRUE(j["clearance"][0]["metres"].is_null());
  EXPECT_FALSE(j["clearance"][0].contains("at"));
  EXPECT_TRUE(j["minClearance"].is_null());
}

TEST(Clearance, VerificationJsonListsEveryMotionRoundedDown) {
  const World world = roomWithWall();
  auto c = compile("forward 1;\nsay \"hi\";\nturnleft 90;\n");
  const VerificationResult r = verifyCompiled(*c, world);
  const nlohmann::ordered_json j = verificationJson(*c, r);
  const double side = 0.5 - leftReach(world.robot.paddedFootprint);
  const double turn = 0.5 - world.robot.paddedFootprint.boundingRadius();
  ASSERT_EQ(j["clearance"].size(), 2u);
  EXPECT_EQ(j["clearance"][0]["line"], 1);
  EXPECT_EQ(j["clearance"][0]["metres"], std::floor(side * 1000 + 1e-9) / 1000);
  EXPECT_EQ(j["clearance"][0]["at"]["y"], 3.0);
  EXPECT_EQ(j["clearance"][1]["line"], 3);
  EXPECT_EQ(j["clearance"][1]["metres"], std::floor(turn * 1000 + 1e-9) / 1000);
  EXPECT_LE(j["clearance"][1]["metres"].get<double>(), turn);
  EXPECT_EQ(j["minClearance"], j["clearance"][1]["metres"]);
  EXPECT_EQ(clearanceText(c->source(), smallestClearance(r)),
            formatNumber(std::floor(turn * 1000 + 1e-9) / 1000, NumberFormat::decimals(3)) +
                " m to a known obstacle (line 3)");
}

TEST(Clearance, ClosedLoopJsonHasEachRoundsMotionsAndTheSmallest) {
  World world = roomWithWall();
  auto c = compile("forward 1;\nobjs = get_objects();\nif \"cup\" in objs:\n    turnleft 90;\n"
                   "else:\n    turnright 90;\n");
  const LoopReport report = runClosedLoop(*c, world);
  ASSERT_EQ(report.status, LoopStatus::Complete) << report.reason;
  ASSERT_GE(report.rounds.size(), 2u);
  const nlohmann::ordered_json j = closedLoopJson(*c, report);
  for (std::size_t i = 0; i < report.rounds.size(); ++i) {
    EXPECT_EQ(j["rounds"][i]["clearance"],
              verificationJson(*c, report.rounds[i].result)["clearance"])
        << "round " << i + 1;
  }
  const double turn = 0.5 - world.robot.paddedFootprint.boundingRadius();
  EXPECT_EQ(j["minClearance"], std::floor(turn * 1000 + 1e-9) / 1000);
  const auto best = smallestClearance(report);
  ASSERT_TRUE(best);
  EXPECT_EQ(best->round, report.rounds.size() - 1);
  EXPECT_EQ(clearanceText(c->source(), best, true),
            formatNumber(std::floor(turn * 1000 + 1e-9) / 1000, NumberFormat::decimals(3)) +
                " m to a known obstacle (line 6, round " + std::to_string(report.rounds.size()) +
                ")");
}

} // namespace
} // namespace rcl::verifier::test
