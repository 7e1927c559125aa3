// The verification JSON has the documented shape (docs/verification-json.md), and the closed
// loop's JSON is built from the same fields.
#include "api/verification_json.h"
#include "runtime_fixture.h"

#include <gtest/gtest.h>

namespace rcl::verifier::test {
namespace {

TEST(VerificationJson, SuspendedResultHasEveryField) {
  World world = roomWorld();
  fill(world.map, 5.0, 0.1, 9.9, 4.9, OccupancyGrid::kUnknown);
  auto c = compile("slam;\nforward 0.5;\ngoto 8, 2.5, 90;\n");
  const VerificationResult r = verifyCompiled(*c, world);
  const nlohmann::ordered_json j = verificationJson(*c, r);
  EXPECT_EQ(j["status"], "suspended");
  EXPECT_EQ(j["verified"], nlohmann::json({1, 2}));
  ASSERT_EQ(j["explore"].size(), 1u);
  EXPECT_TRUE(j["explore"][0]["x"].is_number());
  EXPECT_EQ(j["explore"][0]["line"], 3);
  EXPECT_EQ(j["suspendedAt"]["line"], 3);
  EXPECT_EQ(j["suspendedAt"]["kind"], "explore");
  EXPECT_TRUE(j["suspendedAt"]["reason"].is_string());
  ASSERT_EQ(j["diagnostics"].size(), 1u);
  EXPECT_EQ(j["diagnostics"][0]["code"], "R101");
  EXPECT_EQ(j["diagnostics"][0]["phase"], "runtime");
  EXPECT_EQ(j["robot"]["x"], 1.5);
  EXPECT_EQ(j["robot"]["y"], 2.5);
  EXPECT_EQ(j["robot"]["yaw"], 0);
  EXPECT_TRUE(j["robot"]["holding"].is_null());
}

TEST(VerificationJson, CompleteResultHasNullSuspension) {
  const World world = roomWorld();
  auto c = compile("turnright 90;\n");
  const nlohmann::ordered_json j = verificationJson(*c, verifyCompiled(*c, world));
  EXPECT_EQ(j["status"], "complete");
  EXPECT_TRUE(j["suspendedAt"].is_null());
  EXPECT_EQ(j["robot"]["yaw"], -90);
}

TEST(VerificationJson, KeysComeInTheDocumentedOrder) {
  const World world = roomWorld();
  auto c = compile("turnright 90;\n");
  const nlohmann::ordered_json j = verificationJson(*c, verifyCompiled(*c, world));
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) {
    keys.push_back(key);
  }
  EXPECT_EQ(keys, (std::vector<std::string>{"status", "verified", "clearance", "minClearance",
                                            "explore", "suspendedAt", "diagnostics", "robot"}));
}

TEST(ClosedLoopJson, RoundsHoldThePassFieldsAndWhatTheRobotDid) {
  const World world = roomWorld();
  auto c = compile("say \"hello\";\nforward 1;\n");
  const LoopReport report = runClosedLoop(*c, world);
  const nlohmann::ordered_json j = closedLoopJson(*c, report);
  EXPECT_EQ(j["status"], "complete");
  EXPECT_FALSE(j.contains("reason")) << "a complete loop has no reason";
  ASSERT_EQ(j["rounds"].size(), 1u);
  const auto& round = j["rounds"][0];
  std::vector<std::string> keys;
  for (const auto& [key, value] : round.items()) {
    keys.push_back(key);
  }
  EXPECT_EQ(keys, (std::vector<std::string>{"verified", "clearance", "python", "explore",
                                            "suspendedAt", "said", "revealedObjects",
                                            "environmentChanged"}));
  EXPECT_TRUE(round["environmentChanged"].is_null()) << "nothing moved in this room";
  // The pass fields are the verification JSON's own.
  const nlohmann::ordered_json pass = verificationJson(*c, report.rounds[0].result);
  EXPECT_EQ(round["verified"], pass["verified"]);
  EXPECT_EQ(round["clearance"], pass["clearance"]);
  EXPECT_EQ(round["explore"], pass["explore"]);
  EXPECT_EQ(round["suspendedAt"], pass["suspendedAt"]);
  EXPECT_EQ(round["said"], nlohmann::json({"hello"}));
  EXPECT_EQ(j["collisions"], 0);
  EXPECT_EQ(j["environmentChanges"], 0);
  EXPECT_EQ(j["robot"]["x"], 2.0);
}

TEST(ClosedLoopJson, AProgramWithCompileErrorsSaysWhy) {
  const World world = roomWorld();
  const Compilation c(SourceText("bad.rcl", "forward;\n"));
  ASSERT_TRUE(c.hasErrors());
  const nlohmann::ordered_json j = closedLoopJson(c, runClosedLoop(c, world));
  EXPECT_EQ(j["status"], "error");
  EXPECT_EQ(j["reason"], "the program has compile errors");
  EXPECT_TRUE(j["rounds"].empty());
  EXPECT_FALSE(j["diagnostics"].empty());
}

} // namespace
} // namespace rcl::verifier::test
