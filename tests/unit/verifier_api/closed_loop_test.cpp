// The closed loop through the API: how it ends, and many loops at once over one World (what
// `rclc eval` does): each thread gets exactly what a loop alone gets.
#include "api/closed_loop.h"
#include "api/verification_json.h"
#include "motion/sweep.h"
#include "runtime_fixture.h"
#include "world/world_loader.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <thread>

namespace rcl::verifier::test {
namespace {

TEST(ClosedLoop, ExploringPastTheRoundLimitIsStuck) {
  World world = roomWorld();
  world.truth = world.map; // the unknown part is free in truth
  fill(world.map, 5.0, 0.1, 9.9, 4.9, OccupancyGrid::kUnknown);
  auto c = compile("slam;\ngoto 8, 2.5, 90;\n");
  LoopOptions options;
  options.maxRounds = 1;
  const LoopReport report = runClosedLoop(*c, world, options);
  EXPECT_EQ(report.status, LoopStatus::Stuck);
  EXPECT_EQ(report.reason, "the round limit (1) was reached");
  ASSERT_EQ(report.rounds.size(), 1u);
  EXPECT_FALSE(report.rounds[0].result.explore.empty());
  EXPECT_EQ(report.collisions, 0u);
}

TEST(ClosedLoop, ARuntimeErrorEndsTheLoopWithIt) {
  const World world = roomWorld();
  auto c = compile("forward 1;\nforward 20;\n");
  const LoopReport report = runClosedLoop(*c, world);
  EXPECT_EQ(report.status, LoopStatus::Error);
  EXPECT_EQ(report.reason, "the verifier found an error");
  ASSERT_EQ(report.diagnostics.size(), 1u);
  EXPECT_EQ(report.diagnostics[0].code, "R001");
}

TEST(ClosedLoop, ACancelledLoopThrows) {
  const World world = roomWorld();
  auto c = compile("forward 1;\n");
  std::stop_source stop;
  stop.request_stop();
  LoopOptions options;
  options.verify.stop = stop.get_token();
  EXPECT_THROW(runClosedLoop(*c, world, options), VerificationCancelled);
}

// The room with a box in the truth map only, 5 m ahead of the start, where the start map shows
// free floor: beyond the LiDAR's 4 m at the start.
World roomWithMovedBox() {
  World world = roomWorld();
  world.truth = world.map;
  fill(world.truth, 6.0, 2.2, 6.6, 2.8, OccupancyGrid::kOccupied);
  world.hasSeparateTruth = true;
  return world;
}

std::vector<std::string> allSaid(const LoopReport& report) {
  std::vector<std::string> said;
  for (const LoopRound& round : report.rounds) {
    said.insert(said.end(), round.execution.said.begin(), round.execution.said.end());
  }
  return said;
}

// Every pose the simulated robot passed is free on the truth map (the exact sweep geometry).
void expectNeverInsideTheTruth(const World& world, const LoopReport& report) {
  for (const LoopRound& round : report.rounds) {
    for (const Pose2D& p : round.execution.trajectory) {
      EXPECT_EQ(checkPose(world.truth, world.robot.paddedFootprint, p, Belief::Optimistic).verdict,
                SweepResult::Verdict::Free)
          << "at (" << p.x << ", " << p.y << ")";
    }
  }
}

TEST(ClosedLoop, FurnitureMovedIntoFreeSpaceStopsTheMotionAndTheLoopPlansAround) {
  const World world = roomWithMovedBox();
  auto c = compile("slam;\ngoto 8.5, 2.5, 0;\nsay \"there\";\n");
  const LoopReport report = runClosedLoop(*c, world);
  EXPECT_EQ(report.status, LoopStatus::Complete) << report.reason;
  EXPECT_EQ(report.collisions, 0u) << "a changed environment is no soundness failure";
  ASSERT_GE(report.rounds.size(), 2u);
  EXPECT_EQ(report.environmentChanges, report.rounds.size() - 1)
      << "a stop ends every round but the last";
  const std::optional<EnvironmentChange>& stop = report.rounds[0].execution.environmentChange;
  ASSERT_TRUE(stop.has_value());
  EXPECT_EQ(stop->step, std::optional<size_t>(1)); // the goto, verified step 1 after slam
  EXPECT_GE(stop->obstacle.x, 6.0);
  EXPECT_LE(stop->obstacle.x, 6.6);
  EXPECT_LT(stop->stoppedAt.x, 6.0);
  EXPECT_GT(stop->driven, 4.0);
  EXPECT_GT(stop->cellsSeen, 0u);
  const std::string message = describeEnvironmentChange(c->source(), *stop, 1);
  EXPECT_EQ(message.rfind("environment changed at line 2 (round 1): `goto 8.5, 2.5, 0` stopped "
                          "after ",
                          0),
            0u)
      << message;
  EXPECT_NE(message.find(", an obstacle the map showed as free at ("), std::string::npos)
      << message;
  EXPECT_TRUE(message.ends_with("; re-verifying on the updated map")) << message;
  // The stop's map has the box: the next pass planned around it.
  EXPECT_EQ(report.final.map.at(*report.final.map.worldToCell({6.05, 2.5})),
            OccupancyGrid::kOccupied);
  // What came after the stopped motion ran once, after the re-verification.
  EXPECT_EQ(allSaid(report), std::vector<std::string>{"there"});
  EXPECT_NEAR(report.final.pose.x, 8.5, 1e-9);
  EXPECT_NEAR(report.final.pose.y, 2.5, 1e-9);
  expectNeverInsideTheTruth(world, report);
}

TEST(ClosedLoop, ADriveIntoMovedFurnitureStopsAndIsThenRefused) {
  const World world = roomWithMovedBox();
  auto c = compile("forward 7;\nsay \"there\";\n");
  const LoopReport report = runClosedLoop(*c, world);
  EXPECT_EQ(report.status, LoopStatus::Error);
  EXPECT_EQ(report.collisions, 0u);
  EXPECT_EQ(report.environmentChanges, 1u);
  ASSERT_EQ(report.rounds.size(), 2u);
  ASSERT_EQ(report.diagnostics.size(), 1u);
  EXPECT_EQ(report.diagnostics[0].code, "R001"); // verified again from where it stopped
  EXPECT_TRUE(allSaid(report).empty());
  expectNeverInsideTheTruth(world, report);
}

TEST(ClosedLoop, AStopInsideALoopGoesOnFromThatIteration) {
  const World world = roomWithMovedBox();
  auto c = compile("slam;\nfor x in [3, 7, 8.5]:\n    goto x, 2.5, 0;\n    say \"at\";\n");
  const LoopReport report = runClosedLoop(*c, world);
  EXPECT_EQ(report.status, LoopStatus::Complete) << report.reason;
  EXPECT_EQ(report.collisions, 0u);
  ASSERT_GE(report.rounds.size(), 2u);
  const std::optional<EnvironmentChange>& stop = report.rounds[0].execution.environmentChange;
  ASSERT_TRUE(stop.has_value());
  // slam, binding 3, goto, say, binding 7, goto: the second iteration's goto stopped.
  EXPECT_EQ(stop->step, std::optional<size_t>(5));
  // Not from the loop's start: the rest of the second iteration, then the third.
  ASSERT_FALSE(report.rounds[1].result.verified.empty());
  EXPECT_EQ(verifiedLines(*c, report.rounds[1].result).front(), 3u);
  EXPECT_EQ(allSaid(report), (std::vector<std::string>{"at", "at", "at"}));
  EXPECT_NEAR(report.final.pose.x, 8.5, 1e-9);
  expectNeverInsideTheTruth(world, report);
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ClosedLoop, LoopsInParallelThreadsOverOneWorldAgreeWithOneAlone) {
  const World world = loadWorld(RCL_EXAMPLE_WORLD);
  std::vector<std::string> programs;
  for (const char* name :
       {"fetch_bottle.rcl", "drive_into_hidden_box.rcl", "wave_hello.rcl", "look_for_cup.rcl"}) {
    programs.push_back(readFile(std::filesystem::path(RCL_EXAMPLE_PROGRAMS) / name));
  }
  const auto loopJson = [&](const std::string& text) {
    const Compilation c(SourceText("p.rcl", text));
    return jsonText(closedLoopJson(c, runClosedLoop(c, world)));
  };
  std::vector<std::string> alone;
  for (const std::string& p : programs) {
    alone.push_back(loopJson(p));
  }
  // Every program twice, all at once.
  std::vector<std::string> together(2 * programs.size());
  std::vector<std::thread> threads;
  for (size_t i = 0; i < together.size(); ++i) {
    threads.emplace_back([&, i] { together[i] = loopJson(programs[i % programs.size()]); });
  }
  for (std::thread& t : threads) {
    t.join();
  }
  for (size_t i = 0; i < together.size(); ++i) {
    EXPECT_EQ(together[i], alone[i % programs.size()]) << "program " << i % programs.size();
  }
}

} // namespace
} // namespace rcl::verifier::test
