// Pull diagnostics (textDocument/diagnostic): a client that declares the capability is never
// pushed diagnostics as well; a pull whose previousResultId is current is answered
// "unchanged"; diagnostics that change without an edit (a settings change) make the server ask
// a client that supports it to pull again (workspace/diagnostic/refresh).
#include "lsp_metamodel/meta_model.h"
#include "server_harness.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcl::lsp {
namespace {

using nlohmann::json;
using ::testing::IsEmpty;
using testing::notification;
using testing::request;
using testing::resultOf;

constexpr const char* kPullUri = "file:///pull.rcl";

json initialize(json capabilities) {
  return request(1, "initialize",
                 {{"processId", nullptr}, {"rootUri", nullptr}, {"capabilities", capabilities}});
}

json didOpen(const std::string& text) {
  return notification(
      "textDocument/didOpen",
      {{"textDocument",
        {{"uri", kPullUri}, {"languageId", "rcl"}, {"version", 1}, {"text", text}}}});
}

json didChange(int version, const std::string& text) {
  return notification("textDocument/didChange",
                      {{"textDocument", {{"uri", kPullUri}, {"version", version}}},
                       {"contentChanges", json::array({{{"text", text}}})}});
}

json pull(int id, const std::optional<std::string>& previous = std::nullopt) {
  json params = {{"textDocument", {{"uri", kPullUri}}}};
  if (previous) {
    params["previousResultId"] = *previous;
  }
  return request(id, "textDocument/diagnostic", params);
}

/// Runs `messages`, checks every message of both sides against the meta model (the client's
/// `answers` to the server's requests after the server's messages), and returns the run.
testing::ServerRun converseWithAnswers(const std::vector<json>& messages,
                                       const std::vector<json>& answers = {}) {
  std::string input;
  for (const json& m : messages) {
    input += m.dump() + "\n---\n";
  }
  for (const json& m : answers) {
    input += m.dump() + "\n---\n";
  }
  const testing::ServerRun run = testing::runServerOn(input, InputStyle::Delimited);
  metamodel::ConversationChecker checker(metamodel::MetaModel::lsp317());
  for (const json& m : messages) {
    EXPECT_THAT(checker.clientSent(m), IsEmpty()) << m.dump();
  }
  for (const json& m : run.messages) {
    EXPECT_THAT(checker.serverSent(m), IsEmpty()) << m.dump();
  }
  for (const json& m : answers) {
    EXPECT_THAT(checker.clientSent(m), IsEmpty()) << m.dump();
  }
  EXPECT_THAT(checker.unanswered(), IsEmpty());
  return run;
}

size_t pushes(const testing::ServerRun& run) {
  return static_cast<size_t>(
      std::count_if(run.messages.begin(), run.messages.end(), [](const json& m) {
        return m.value("method", "") == "textDocument/publishDiagnostics";
      }));
}

const json kPullClient = {{"textDocument", {{"diagnostic", {{"dynamicRegistration", false}}}}}};

TEST(PullDiagnostics, APullingClientIsNeverPushedDiagnostics) {
  const auto run = converseWithAnswers(
      {initialize(kPullClient), notification("initialized", json::object()), didOpen("forward 1\n"),
       pull(2), didChange(2, "forward 2\n"), pull(3),
       notification("textDocument/didClose", {{"textDocument", {{"uri", kPullUri}}}}),
       request(4, "shutdown", nullptr), notification("exit", nullptr)});
  EXPECT_EQ(pushes(run), 0u);
  EXPECT_EQ(resultOf(run, 2)["kind"], "full");
  ASSERT_EQ(resultOf(run, 2)["items"].size(), 1u);
  EXPECT_EQ(resultOf(run, 2)["items"][0]["code"], "S002");
  EXPECT_EQ(resultOf(run, 3)["items"][0]["range"]["start"]["character"], 9);
}

TEST(PullDiagnostics, AClientWithoutTheCapabilityIsPushedThem) {
  const auto run = converseWithAnswers(
      {initialize(json::object()), notification("initialized", json::object()),
       didOpen("forward 1\n"), request(4, "shutdown", nullptr), notification("exit", nullptr)});
  EXPECT_EQ(pushes(run), 1u);
}

TEST(PullDiagnostics, TheSameResultIdIsAnsweredUnchanged) {
  // The first pull's result id is not known before the run, so the conversation runs twice:
  // the second time with the id the first one returned.
  const std::vector<json> opening = {initialize(kPullClient),
                                     notification("initialized", json::object()),
                                     didOpen("forward 1\n"), pull(2)};
  auto first = opening;
  first.push_back(notification("exit", nullptr));
  const std::string id = resultOf(converseWithAnswers(first), 2)["resultId"].get<std::string>();

  auto second = opening;
  for (const json& m : {pull(3, id),
                        // A comment changes the text but not the diagnostics.
                        didChange(2, "forward 1 # go\n"), pull(4, id), didChange(3, "forward 1;\n"),
                        pull(5, id), notification("exit", nullptr)}) {
    second.push_back(m);
  }
  const auto run = converseWithAnswers(second);
  EXPECT_EQ(resultOf(run, 2)["resultId"], id); // the same diagnostics give the same id
  EXPECT_EQ(resultOf(run, 3), (json{{"kind", "unchanged"}, {"resultId", id}}));
  EXPECT_EQ(resultOf(run, 4), (json{{"kind", "unchanged"}, {"resultId", id}}));
  EXPECT_EQ(resultOf(run, 5)["kind"], "full");
  EXPECT_THAT(resultOf(run, 5)["items"], IsEmpty());
}

TEST(PullDiagnostics, ASettingsChangeAsksThePullingClientToPullAgain) {
  json capabilities = kPullClient;
  capabilities["workspace"] = {{"diagnostics", {{"refreshSupport", true}}}};
  const auto run =
      converseWithAnswers({initialize(capabilities), notification("initialized", json::object()),
                           didOpen("x = 1;\n"), pull(2),
                           notification("workspace/didChangeConfiguration",
                                        {{"settings", {{"rcl", {{"warnings", false}}}}}}),
                           pull(3), request(4, "shutdown", nullptr), notification("exit", nullptr)},
                          {{{"jsonrpc", "2.0"}, {"id", "rcl/1"}, {"result", nullptr}}});
  EXPECT_EQ(pushes(run), 0u);
  EXPECT_EQ(resultOf(run, 2)["items"][0]["code"], "M101"); // unused x
  EXPECT_THAT(resultOf(run, 3)["items"], IsEmpty());
  size_t refreshes = 0;
  for (const json& m : run.messages) {
    if (m.value("method", "") == "workspace/diagnostic/refresh") {
      ++refreshes;
      EXPECT_EQ(m["id"], "rcl/1");
    }
  }
  EXPECT_EQ(refreshes, 1u);
}

} // namespace
} // namespace rcl::lsp
