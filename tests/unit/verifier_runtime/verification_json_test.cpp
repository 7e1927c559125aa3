// The verify JSON has the documented shape (verification_json.h) and round-trips the result.
#include "runtime/verification_json.h"
#include "runtime_fixture.h"

#include <gtest/gtest.h>

namespace rcl::verifier::test {
namespace {

TEST(VerificationJson, SuspendedResultHasEveryField) {
  World world = roomWorld();
  fill(world.map, 5.0, 0.1, 9.9, 4.9, OccupancyGrid::kUnknown);
  auto c = compile("slam;\nforward 0.5;\ngoto 8, 2.5, 90;\n");
  const VerificationResult r = verifyProgram(*c, world);
  const nlohmann::json j = verificationToJson(c->source(), r, allDiagnostics(c->diagnostics(), r));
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
  const VerificationResult r = verifyProgram(*c, world);
  const nlohmann::json j = verificationToJson(c->source(), r, allDiagnostics(c->diagnostics(), r));
  EXPECT_EQ(j["status"], "complete");
  EXPECT_TRUE(j["suspendedAt"].is_null());
  EXPECT_EQ(j["robot"]["yaw"], -90);
}

} // namespace
} // namespace rcl::verifier::test
