// The closed loop never collides (issue 15): seeded random worlds and programs (scenario.h) run
// through verify -> execute on the truth map -> resume, and the simulator's collision oracle, the
// same exact geometry the verifier proves motions with, must never fire.
//
//   verifier_soundness_tests                      the CI share: kDefaultCount scenarios
//   verifier_soundness_tests --count 5000         thousands, locally
//   RCL_SOUNDNESS_COUNT=5000 ctest -R soundness   the same through ctest
//   verifier_soundness_tests --seed 1234 --count 1  one scenario again
//
// A failing scenario prints its seed, what it was, and a folder holding its world and program,
// ready for `rclc run program.rcl --world world.yaml`.
//
// What counts:
//  - every collision on the truth map is a verifier soundness failure. The generator also moves
//    furniture into space the start map shows free: driving into that is a changed environment,
//    which the simulator must stop for short of it (counted apart, never a collision) before
//    the loop verifies again on the updated map;
//  - at the end of every round the robot stands where its own map says it fits (a verified
//    motion never leaves it at a pose its next check would refuse at 0 m).
#include "api/closed_loop.h"
#include "motion/sweep.h"
#include "pipeline/compilation.h"
#include "scenario.h"
#include "world/world_loader.h"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <iostream>
#include <map>
#include <stop_token>
#include <string>

namespace rcl::verifier::test {
namespace {

constexpr std::uint64_t kDefaultCount = 300;

std::uint64_t gCount = kDefaultCount;
std::uint64_t gFirstSeed = 1;
bool gKeep = false;

struct LoopOutcome {
  std::string status; // complete, error, stuck (undecided: stuck, reason "undecided: ...")
  std::string reason;
  std::size_t rounds = 0;
  std::vector<std::string> collisions;        // verifier soundness failures
  std::vector<std::string> invariantFailures; // the robot left where it does not fit
  std::vector<std::string> diagnosticCodes;   // runtime errors met
  std::size_t environmentChanges = 0;         // stops short of moved furniture
};

// The closed loop of `rclc run` and `rclc eval` (verifier/api/closed_loop.h), and what this
// test asks of it.
LoopOutcome closedLoop(const Compilation& compilation, const World& world, int maxRounds,
                       const SearchLimits& limits = {}, std::stop_token stop = {}) {
  LoopOptions options;
  options.maxRounds = maxRounds;
  options.verify.search = limits;
  options.verify.stop = std::move(stop);
  const LoopReport report = runClosedLoop(compilation, world, options);
  LoopOutcome out;
  out.status = std::string(toString(report.status));
  out.reason = report.reason;
  out.rounds = report.rounds.size();
  out.environmentChanges = report.environmentChanges;
  for (std::size_t r = 0; r < report.rounds.size(); ++r) {
    const LoopRound& round = report.rounds[r];
    for (const Diagnostic& d : round.result.diagnostics) {
      if (d.severity != Severity::Info) {
        out.diagnosticCodes.push_back(d.code);
      }
    }
    for (const std::string& collision : round.execution.collisions) {
      out.collisions.push_back("round " + std::to_string(r + 1) + ": " + collision);
    }
    // Where each round leaves the robot, it fits on the map as the robot knows it at the end
    // (revealed cells are the truth's, so a pose proved free stays free). After a collision
    // the pose is past an obstacle: the invariant only says more before one.
    if (out.collisions.empty() && !round.execution.trajectory.empty()) {
      const Pose2D at = round.execution.trajectory.back();
      const SweepResult here =
          checkPose(report.final.map, world.robot.paddedFootprint, at, Belief::Pessimistic);
      if (here.verdict != SweepResult::Verdict::Free) {
        out.invariantFailures.push_back("after round " + std::to_string(r + 1) +
                                        " the robot stands at (" + std::to_string(at.x) + ", " +
                                        std::to_string(at.y) + ") where its own map says " +
                                        std::string(toString(here.verdict)));
      }
    }
  }
  return out;
}

bool undecided(const LoopOutcome& outcome) {
  return outcome.status == "stuck" && outcome.reason.rfind("undecided: ", 0) == 0;
}

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::filesystem::path exampleUrdf() {
  return std::filesystem::path(RCL_EXAMPLE_WORLD).parent_path() / "robot.urdf";
}

TEST(Soundness, RandomWorldsAndProgramsNeverCollide) {
  std::map<std::string, int> statuses;
  std::map<std::string, int> codes;
  std::size_t rounds = 0;
  std::size_t environmentChanges = 0;
  int failures = 0;
  const auto began = std::chrono::steady_clock::now();
  for (std::uint64_t seed = gFirstSeed; seed < gFirstSeed + gCount; ++seed) {
    const Scenario scenario = generateScenario(seed);
    const auto dir =
        std::filesystem::temp_directory_path() / ("rcl-soundness-" + std::to_string(seed));
    const auto worldFile = writeScenario(scenario, dir, exampleUrdf());
    const World world = loadWorld(worldFile);
    const Compilation compilation(SourceText((dir / "program.rcl").string(), scenario.program));
    ASSERT_FALSE(compilation.hasErrors()) << "seed " << seed << ": the generated program "
                                          << "does not compile:\n"
                                          << scenario.program;
    const LoopOutcome outcome = closedLoop(compilation, world, 20);
    ++statuses[outcome.status];
    for (const std::string& code : outcome.diagnosticCodes) {
      ++codes[code];
    }
    rounds += outcome.rounds;
    environmentChanges += outcome.environmentChanges;
    const bool failed = !outcome.collisions.empty() || !outcome.invariantFailures.empty();
    if (failed) {
      ++failures;
      std::string what;
      for (const std::string& c : outcome.collisions) {
        what += "\n  collision: " + c;
      }
      for (const std::string& c : outcome.invariantFailures) {
        what += "\n  " + c;
      }
      ADD_FAILURE() << "seed " << seed << " (" << scenario.summary << "):" << what
                    << "\n  reproduce: rclc run " << (dir / "program.rcl").string() << " --world "
                    << worldFile.string() << "\n  or: verifier_soundness_tests"
                    << " --seed " << seed << " --count 1";
    }
    if (!failed && !gKeep) {
      std::filesystem::remove_all(dir);
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  std::cout << "scenarios " << gCount << " (seeds " << gFirstSeed << ".." << gFirstSeed + gCount - 1
            << "), " << rounds << " rounds, " << seconds << " s; soundness failures " << failures
            << "; stops for a changed environment " << environmentChanges << "\n  status:";
  for (const auto& [s, n] : statuses) {
    std::cout << " " << s << " " << n;
  }
  std::cout << "\n  runtime errors:";
  for (const auto& [c, n] : codes) {
    std::cout << " " << c << " " << n;
  }
  std::cout << "\n";
  // The scenarios exercise what they are meant to: programs complete, fail, and get stuck.
  if (gCount >= 100) {
    EXPECT_GT(statuses["complete"], 0);
    EXPECT_GT(statuses["error"], 0);
    EXPECT_GT(environmentChanges, 0u) << "no scenario drove toward moved furniture";
  }
}

// tests/data/verifier/approach-never-returns: `rclc run` did not return in 10 minutes (an
// approach whose 84 candidate poses each searched the whole lattice). It must end with a
// verdict. Its wall-clock time is not asserted (the machine is shared); its work is.
// About twice what the bug world's closed loop spends today (8 rounds: 693 866 lattice states,
// 144 jump points, 6 OMPL calls; TheApproachNeverReturnsWorldIsBoundedInWork prints them). One
// command's budget alone is 4 000 000 lattice states.
constexpr std::size_t kBugWorldLatticeStates = 1'400'000;
constexpr std::size_t kBugWorldJumpPoints = 300;
constexpr std::size_t kBugWorldOmplCalls = 12;

struct BugWorld {
  std::filesystem::path dir =
      std::filesystem::path(RCL_TEST_DATA) / "verifier" / "approach-never-returns";
  World world = loadWorld(dir / "world.yaml");
  Compilation compilation{
      SourceText((dir / "program.rcl").string(), readText(dir / "program.rcl"))};
};

// The worst case, bounded in work (expansions), never in wall-clock time: the whole closed loop
// of the bug world, every round and command, against what it spends today with room to spare.
// Before the shared budget and the memo the approach alone expanded more than 84 exhaustive
// lattice searches; a change that makes this fail brings the hang back.
TEST(BugWorlds, TheApproachNeverReturnsWorldIsBoundedInWork) {
  const BugWorld bug;
  SearchWork work;
  SearchLimits limits;
  limits.tally = &work;
  ASSERT_FALSE(bug.compilation.hasErrors());
  const LoopOutcome outcome = closedLoop(bug.compilation, bug.world, 20, limits);
  EXPECT_TRUE(outcome.collisions.empty());
  EXPECT_TRUE(outcome.invariantFailures.empty());
  // A verdict, not the round limit or "undecided".
  EXPECT_TRUE(outcome.status == "complete" || outcome.status == "error")
      << outcome.status << ": " << outcome.reason;
  std::cout << "approach-never-returns: " << outcome.rounds << " rounds, " << work.latticeStates
            << " lattice states, " << work.jumpPoints << " jump points, " << work.omplCalls
            << " OMPL calls\n";
  EXPECT_LE(work.latticeStates, kBugWorldLatticeStates);
  EXPECT_LE(work.jumpPoints, kBugWorldJumpPoints);
  EXPECT_LE(work.omplCalls, kBugWorldOmplCalls);
}

TEST(BugWorlds, WithASmallBudgetTheApproachEndsUndecided) {
  const BugWorld bug;
  SearchLimits limits;
  limits.latticeStates = 2000;
  limits.omplCalls = 0;
  const LoopOutcome outcome = closedLoop(bug.compilation, bug.world, 20, limits);
  EXPECT_TRUE(undecided(outcome)) << outcome.status << ": " << outcome.reason;
  EXPECT_NE(outcome.reason.find("approach \"desk_2\""), std::string::npos) << outcome.reason;
  ASSERT_FALSE(outcome.diagnosticCodes.empty());
  EXPECT_EQ(outcome.diagnosticCodes.back(), "R102");
}

TEST(BugWorlds, ACancelledLoopStopsInsideTheSearch) {
  const BugWorld bug;
  std::stop_source stop;
  stop.request_stop(); // a cancelled request: no verdict at all
  EXPECT_THROW(closedLoop(bug.compilation, bug.world, 20, {}, stop.get_token()),
               VerificationCancelled);
}

} // namespace
} // namespace rcl::verifier::test

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  if (const char* count = std::getenv("RCL_SOUNDNESS_COUNT"); count != nullptr && *count != 0) {
    rcl::verifier::test::gCount = std::strtoull(count, nullptr, 10);
  }
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--count" && i + 1 < argc) {
      rcl::verifier::test::gCount = std::strtoull(argv[++i], nullptr, 10);
    } else if (arg == "--seed" && i + 1 < argc) {
      rcl::verifier::test::gFirstSeed = std::strtoull(argv[++i], nullptr, 10);
    } else if (arg == "--keep") {
      rcl::verifier::test::gKeep = true;
    } else {
      std::cerr << "usage: " << argv[0] << " [gtest flags] [--count N] [--seed FIRST] [--keep]\n"
                << "  (RCL_SOUNDNESS_COUNT=N sets the count too; --count wins)\n";
      return 2;
    }
  }
  return RUN_ALL_TESTS();
}
