// The protocol adapter over a real transport: lifecycle, exactly one reply per request, error
// codes, cancellation; every message the server writes is checked against the LSP 3.17 meta
// model.
#include "lsp_metamodel/meta_model.h"
#include "server_harness.h"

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
using testing::runServerOn;

std::string delimited(const std::vector<json>& messages) {
  std::string text;
  for (const json& m : messages) {
    text += m.dump() + "\n---\n";
  }
  return text;
}

json initializeRequest(int id = 1, json capabilities = json::object()) {
  return request(id, "initialize",
                 {{"processId", nullptr}, {"rootUri", nullptr}, {"capabilities", capabilities}});
}

/// Runs the conversation and checks every server message against the meta model.
testing::ServerRun converse(const std::vector<json>& messages) {
  testing::ServerRun run = runServerOn(delimited(messages), InputStyle::Delimited);
  ConversationChecker checker(MetaModel::lsp317());
  for (const json& m : messages) {
    checker.clientSent(m);
  }
  for (const json& m : run.messages) {
    EXPECT_THAT(testing::withoutUnknownMethod(checker.serverSent(m), m), IsEmpty()) << m.dump();
  }
  EXPECT_THAT(checker.unanswered(), IsEmpty());
  return run;
}

int errorCode(const json* response) {
  return response && response->contains("error") ? (*response)["error"]["code"].get<int>() : 0;
}

TEST(Lifecycle, InitializeShutdownExitEndsWithStatusZero) {
  const auto run = converse({initializeRequest(), notification("initialized"),
                             request(2, "shutdown", nullptr), notification("exit", nullptr)});
  EXPECT_EQ(run.exitStatus, 0);
  const json* init = responseTo(run, 1);
  ASSERT_TRUE(init);
  EXPECT_EQ((*init)["result"]["capabilities"]["positionEncoding"], "utf-16");
  EXPECT_EQ((*init)["result"]["serverInfo"]["name"], "rcl-lsp");
  const json* shutdown = responseTo(run, 2);
  ASSERT_TRUE(shutdown);
  EXPECT_TRUE((*shutdown)["result"].is_null());
}

TEST(Lifecycle, ExitWithoutShutdownIsStatusOne) {
  EXPECT_EQ(converse({initializeRequest(), notification("exit", nullptr)}).exitStatus, 1);
  EXPECT_EQ(converse({notification("exit", nullptr)}).exitStatus, 1);
}

TEST(Lifecycle, TheEndOfInputWithoutExitIsStatusOne) {
  EXPECT_EQ(converse({initializeRequest(), request(2, "shutdown", nullptr)}).exitStatus, 1);
}

TEST(Lifecycle, RequestsBeforeInitializeAreRefused) {
  const auto run = converse(
      {request(7, "textDocument/hover"), initializeRequest(8), notification("exit", nullptr)});
  EXPECT_EQ(errorCode(responseTo(run, 7)), -32002);
  EXPECT_EQ(errorCode(responseTo(run, 8)), 0);
}

TEST(Lifecycle, ASecondInitializeIsAnInvalidRequest) {
  const auto run =
      converse({initializeRequest(1), initializeRequest(2), notification("exit", nullptr)});
  EXPECT_EQ(errorCode(responseTo(run, 2)), -32600);
}

TEST(Lifecycle, RequestsAfterShutdownAreInvalid) {
  const auto run = converse({initializeRequest(), request(2, "shutdown", nullptr),
                             request(3, "textDocument/hover"), request(4, "shutdown", nullptr),
                             notification("exit", nullptr)});
  EXPECT_EQ(errorCode(responseTo(run, 3)), -32600);
  EXPECT_EQ(errorCode(responseTo(run, 4)), -32600);
  EXPECT_EQ(run.exitStatus, 0);
}

TEST(Errors, UnknownMethodsAndBadParams) {
  const auto run = converse({initializeRequest(), request(2, "textDocument/noSuchThing"),
                             request(3, "$/rcl/unknown"),
                             request(4, "textDocument/hover", {{"textDocument", 5}}),
                             request(5, "textDocument/hover",
                                     {{"textDocument", {{"uri", "file:///a.rcl"}}},
                                      {"position", {{"line", -1}, {"character", 0}}}}),
                             notification("exit", nullptr)});
  EXPECT_EQ(errorCode(responseTo(run, 2)), -32601);
  EXPECT_EQ(errorCode(responseTo(run, 3)), -32601);
  EXPECT_EQ(errorCode(responseTo(run, 4)), -32602);
}

TEST(Errors, UnopenedDocumentsGetAClearErrorNotACrash) {
  const json at = {{"textDocument", {{"uri", "file:///nowhere.rcl"}}},
                   {"position", {{"line", 0}, {"character", 0}}}};
  const auto run = converse(
      {initializeRequest(), request(2, "textDocument/hover", at),
       request(3, "textDocument/completion", at),
       notification("textDocument/didChange",
                    {{"textDocument", {{"uri", "file:///nowhere.rcl"}, {"version", 2}}},
                     {"contentChanges", json::array({{{"text", "x"}}})}}),
       notification("textDocument/didClose", {{"textDocument", {{"uri", "file:///nowhere.rcl"}}}}),
       request(4, "shutdown", nullptr), notification("exit", nullptr)});
  for (int id : {2, 3}) {
    const json* response = responseTo(run, id);
    ASSERT_TRUE(response);
    EXPECT_EQ(errorCode(response), -32803);
    EXPECT_THAT((*response)["error"]["message"].get<std::string>(),
                ::testing::HasSubstr("not open"));
  }
  EXPECT_EQ(run.exitStatus, 0);
}

TEST(Cancellation, ARequestCancelledWhileQueuedGetsRequestCancelled) {
  // A big document keeps the worker busy compiling while the reader already sees the
  // cancellation; the hover queued behind it is then answered with RequestCancelled.
  std::string big;
  for (int i = 0; i < 100000; ++i) {
    big += "x" + std::to_string(i) + " = " + std::to_string(i) + " * 2 + 1;\n";
  }
  const json open = notification(
      "textDocument/didOpen",
      {{"textDocument",
        {{"uri", "file:///big.rcl"}, {"languageId", "rcl"}, {"version", 1}, {"text", big}}}});
  const json at = {{"textDocument", {{"uri", "file:///big.rcl"}}},
                   {"position", {{"line", 0}, {"character", 0}}}};
  const auto run = converse({initializeRequest(), open, request(2, "textDocument/hover", at),
                             notification("$/cancelRequest", {{"id", 2}}),
                             notification("$/cancelRequest", {{"id", 99}}),
                             request(3, "shutdown", nullptr), notification("exit", nullptr)});
  EXPECT_EQ(errorCode(responseTo(run, 2)), -32800);
  EXPECT_EQ(run.exitStatus, 0);
}

TEST(Encoding, Utf8IsChosenWhenOffered) {
  const auto run =
      converse({initializeRequest(1, {{"general", {{"positionEncodings", {"utf-16", "utf-8"}}}}}),
                notification("exit", nullptr)});
  EXPECT_EQ((*responseTo(run, 1))["result"]["capabilities"]["positionEncoding"], "utf-8");
}

} // namespace
} // namespace rcl::lsp
