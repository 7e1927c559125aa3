// A long request in the background (rcl.runtimeVerify, issue 15 "Every verification ends"):
// other requests are answered while it runs, $/cancelRequest ends it with RequestCancelled, and
// every request still gets exactly one reply, checked against the LSP 3.17 meta model. The
// server runs in-process over string streams (server_harness.h); the verification is real, on
// the example world, and long by construction (thousands of planned gotos).
#include "analysis/snapshot.h"
#include "api/verification_json.h"
#include "api/verify.h"
#include "lsp_metamodel/meta_model.h"
#include "picture/picture.h"
#include "picture/picture_input.h"
#include "protocol/conversions.h"
#include "server/uri.h"
#include "server_harness.h"
#include "world/world_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcl::lsp {
namespace {

using metamodel::ConversationChecker;
using metamodel::MetaModel;
using nlohmann::json;
using ::testing::IsEmpty;
using testing::notification;
using testing::request;
using testing::responseTo;
using testing::resultOf;

constexpr const char* kSlowUri = "file:///tmp/background/slow.rcl";

/// initialize, and `program` opened as kSlowUri.
std::vector<json> opened(const std::string& program) {
  return {request(1, "initialize",
                  {{"processId", nullptr}, {"rootUri", nullptr}, {"capabilities", json::object()}}),
          notification("initialized", json::object()),
          notification(
              "textDocument/didOpen",
              {{"textDocument",
                {{"uri", kSlowUri}, {"languageId", "rcl"}, {"version", 1}, {"text", program}}}})};
}

json runtimeVerify(int id, const std::string& world = RCL_EXAMPLE_WORLD) {
  return request(id, "workspace/executeCommand",
                 {{"command", "rcl.runtimeVerify"}, {"arguments", {kSlowUri, world}}});
}

json hover(int id) {
  return request(
      id, "textDocument/hover",
      {{"textDocument", {{"uri", kSlowUri}}}, {"position", {{"line", 0}, {"character", 1}}}});
}

/// Runs the conversation; checks every server message against the meta model and that every
/// request was answered (responseTo fails on a second answer).
testing::ServerRun converseThenExit(std::vector<json> messages,
                                    ServerOptions options = testing::testServerOptions()) {
  messages.push_back(request(99, "shutdown", nullptr));
  messages.push_back(notification("exit", nullptr));
  std::string text;
  for (const json& m : messages) {
    text += m.dump() + "\n---\n";
  }
  testing::ServerRun run =
      testing::runServerOn(text, InputStyle::Delimited, {}, std::move(options));
  ConversationChecker checker(MetaModel::lsp317());
  for (const json& m : messages) {
    checker.clientSent(m);
  }
  for (const json& m : run.messages) {
    EXPECT_THAT(checker.serverSent(m), IsEmpty()) << m.dump();
  }
  EXPECT_THAT(checker.unanswered(), IsEmpty());
  EXPECT_EQ(run.exitStatus, 0);
  return run;
}

/// Where the response to `id` is among the server's messages.
size_t positionOf(const testing::ServerRun& run, int id) {
  for (size_t i = 0; i < run.messages.size(); ++i) {
    const json& m = run.messages[i];
    if (!m.contains("method") && m.value("id", json()) == id) {
      return i;
    }
  }
  ADD_FAILURE() << "no response to " << id;
  return run.messages.size();
}

// 2000 planned gotos: a second or more of verification, against microseconds for a hover.
const std::string kLong = "slam;\nn = 0;\nwhile n < 1000:\n    goto 2.5, 1.2, 0;\n    goto 3, 2, "
                          "90;\n    n = n + 1;\n";
// 10000 planned gotos (the step limit): seconds, unless cancelled.
const std::string kEndless = "slam;\nwhile True:\n    goto 2.5, 1.2, 0;\n    goto 3, 2, 90;\n";

TEST(Background, AHoverIsAnsweredWhileAVerificationRuns) {
  std::vector<json> messages = opened(kLong);
  messages.push_back(runtimeVerify(2));
  messages.push_back(hover(3));
  const auto run = converseThenExit(messages);
  ASSERT_NE(responseTo(run, 3), nullptr);
  EXPECT_TRUE((*responseTo(run, 3)).contains("result"));
  EXPECT_LT(positionOf(run, 3), positionOf(run, 2))
      << "the hover sent after the verification is answered before it";
  // shutdown waits for the verification, so it still gets its result.
  const json* verified = responseTo(run, 2);
  ASSERT_NE(verified, nullptr);
  ASSERT_TRUE(verified->contains("result")) << verified->dump();
  EXPECT_EQ((*verified)["result"]["status"], "complete");
  EXPECT_EQ((*verified)["result"]["verified"].size(), 2u + 3 * 1000u);
  EXPECT_LT(positionOf(run, 2), positionOf(run, 99)) << "answered before shutdown is";
}

TEST(Background, ACancelledVerificationIsAnsweredRequestCancelledOnce) {
  std::vector<json> messages = opened(kEndless);
  messages.push_back(runtimeVerify(2));
  messages.push_back(hover(3));
  messages.push_back(notification("$/cancelRequest", {{"id", 2}}));
  const auto run = converseThenExit(messages);
  const json* cancelled = responseTo(run, 2);
  ASSERT_NE(cancelled, nullptr);
  ASSERT_TRUE(cancelled->contains("error")) << "a cancelled verification has no result";
  EXPECT_EQ((*cancelled)["error"]["code"], -32800);
  EXPECT_TRUE((*responseTo(run, 3)).contains("result"));
}

TEST(Background, TheRuntimeDiagnosticsOfAVerificationArePublished) {
  std::vector<json> messages = opened("slam;\nturnright 90;\nforward 3;\n"); // into the wall
  messages.push_back(runtimeVerify(2));
  const auto run = converseThenExit(messages);
  const json* verified = responseTo(run, 2);
  ASSERT_NE(verified, nullptr);
  EXPECT_EQ((*verified)["result"]["status"], "error");
  bool published = false;
  for (size_t i = 0; i < positionOf(run, 2); ++i) {
    const json& m = run.messages[i];
    if (m.value("method", "") == "textDocument/publishDiagnostics") {
      for (const json& d : m["params"]["diagnostics"]) {
        published = published || d.value("code", "") == "R001";
      }
    }
  }
  EXPECT_TRUE(published) << "R001 is published before the reply, beside the compile diagnostics";
}

// The verifier runs in rclc-world (lsp/server/runtime_verify.h); its failures are the
// command's, in words that name what is wrong.
TEST(Background, AMissingVerifierPartIsNamedInTheError) {
  std::vector<json> messages = opened("slam;\n");
  messages.push_back(runtimeVerify(2));
  ServerOptions options = testing::testServerOptions();
  options.worldPart = "/nonexistent/libexec/rcl/rclc-world";
  const auto run = converseThenExit(messages, options);
  const json* failed = responseTo(run, 2);
  ASSERT_NE(failed, nullptr);
  ASSERT_TRUE(failed->contains("error")) << failed->dump();
  EXPECT_EQ((*failed)["error"]["code"], -32803); // RequestFailed
  const std::string message = (*failed)["error"]["message"];
  EXPECT_THAT(message, ::testing::HasSubstr("cannot run /nonexistent/libexec/rcl/rclc-world: No "
                                            "such file or directory"));
  EXPECT_THAT(message, ::testing::HasSubstr("is rcl installed completely?"));
}

TEST(Background, AWorldFileThatDoesNotLoadIsNamedInTheError) {
  std::vector<json> messages = opened("slam;\n");
  messages.push_back(runtimeVerify(2, "/tmp/background/no-such-world.yaml"));
  messages.push_back(hover(3));
  const auto run = converseThenExit(messages);
  const json* failed = responseTo(run, 2);
  ASSERT_NE(failed, nullptr);
  ASSERT_TRUE(failed->contains("error")) << failed->dump();
  const std::string message = (*failed)["error"]["message"];
  EXPECT_THAT(message, ::testing::StartsWith("rcl.runtimeVerify: "));
  EXPECT_THAT(message, ::testing::HasSubstr("/tmp/background/no-such-world.yaml"));
  EXPECT_TRUE((*responseTo(run, 3)).contains("result"));
}

// What the editor is shown is what the verifier API gives in-process (as rcl-lsp did before the
// verifier moved to rclc-world): the reply is its verification JSON plus "world" and "svg", and
// the published diagnostics are the compile ones and the pass's runtime ones, field for field.
TEST(Background, TheReplyAndThePublishedDiagnosticsAreTheVerifierApis) {
  const verifier::World world = verifier::loadWorld(RCL_EXAMPLE_WORLD);
  for (const std::string program :
       {"slam;\nturnright 90;\nforward 3;\n",        // R001, with its hint
        "slam;\ngoto 2.5, 1.2, 0;\nsay \"done\";\n", // complete, a clearance
        "slam;\nx = 1;\ngrasp \"remote\";\n",        // a warning, and an object not detected
        "slam;\ngoto 1, 4;\n"}) {                    // a compile error: not verified
    SCOPED_TRACE(program);
    std::vector<json> messages = opened(program);
    messages.push_back(runtimeVerify(2));
    const auto run = converseThenExit(messages);
    const json* verified = responseTo(run, 2);
    ASSERT_NE(verified, nullptr);
    ASSERT_TRUE(verified->contains("result")) << verified->dump();

    const auto snapshot =
        buildSnapshot(kSlowUri, pathFromUri(kSlowUri).value_or(kSlowUri), 1, program, nullptr, true);
    const Compilation& unit = snapshot->unit();
    const verifier::VerificationResult result = verifier::verifyCompiled(unit, world);
    nlohmann::ordered_json expected = verifier::verificationJson(unit, result);
    expected["world"] = RCL_EXAMPLE_WORLD;
    expected["svg"] = verifier::renderVerificationSvg(
        world, world.map,
        verifier::verificationPicture(world, unit.source(), result,
                                      unit.source().path() + ": " +
                                          std::string(verifier::toString(result.status))));
    EXPECT_EQ((*verified)["result"], json::parse(expected.dump()));

    const json published = diagnosticsJson(*snapshot, PositionEncoding::Utf16,
                                           "file:///docs/diagnostics.md", &result.diagnostics);
    const json* last = nullptr;
    for (size_t i = 0; i < positionOf(run, 2); ++i) {
      const json& m = run.messages[i];
      if (m.value("method", "") == "textDocument/publishDiagnostics") {
        last = &m;
      }
    }
    ASSERT_NE(last, nullptr);
    EXPECT_EQ((*last)["params"]["diagnostics"], published);
  }
}

} // namespace
} // namespace rcl::lsp
