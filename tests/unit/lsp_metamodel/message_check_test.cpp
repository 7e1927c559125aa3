#include "lsp_metamodel/meta_model.h"

#include <gtest/gtest.h>

namespace rcl::lsp::metamodel {
namespace {

Json range() {
  return {{"start", {{"line", 2}, {"character", 0}}}, {"end", {{"line", 2}, {"character", 4}}}};
}

Json response(const Json& id, const Json& result) {
  return {{"jsonrpc", "2.0"}, {"id", id}, {"result", result}};
}

Json notification(const std::string& method, const Json& params) {
  return {{"jsonrpc", "2.0"}, {"method", method}, {"params", params}};
}

TEST(CheckMessage, ResponseIsCheckedAgainstThePendingRequestsResultType) {
  const PendingRequests pending = {{1, "initialize"}, {"h-2", "textDocument/hover"}};
  EXPECT_EQ(
      MetaModel::lsp317().checkMessage(response(1, {{"capabilities", Json::object()}}), pending),
      Violations{});
  EXPECT_EQ(MetaModel::lsp317().checkMessage(response("h-2", nullptr), pending), Violations{});
  EXPECT_EQ(MetaModel::lsp317().checkMessage(response("h-2", {{"contents", 3}}), pending),
            (Violations{"$.result.contents: expected MarkupContent | MarkedString | "
                        "MarkedString[], got 3"}));
  EXPECT_EQ(MetaModel::lsp317().checkMessage(response(1, Json::array()), pending),
            (Violations{"$.result: expected InitializeResult (an object), got an array []"}));
}

TEST(CheckMessage, ResponsesMustAnswerAPendingRequestWithExactlyOneOfResultAndError) {
  const PendingRequests pending = {{1, "shutdown"}};
  EXPECT_EQ(MetaModel::lsp317().checkMessage(response(2, nullptr), pending),
            (Violations{"$.id: 2 answers no pending request"}));
  Json both = response(1, nullptr);
  both["error"] = {{"code", -32603}, {"message", "x"}};
  EXPECT_EQ(MetaModel::lsp317().checkMessage(both, pending),
            (Violations{"$: a response needs exactly one of \"result\" and \"error\""}));
  EXPECT_EQ(MetaModel::lsp317().checkMessage({{"jsonrpc", "2.0"}, {"id", 1}}, pending),
            (Violations{"$: a response needs exactly one of \"result\" and \"error\""}));
}

TEST(CheckMessage, ErrorResponsesNeedAnIntegerCodeAndAMessage) {
  const PendingRequests pending = {{1, "textDocument/hover"}, {2, "textDocument/diagnostic"}};
  const Json good = {{"jsonrpc", "2.0"},
                     {"id", 1},
                     {"error", {{"code", -32801}, {"message", "content modified"}}}};
  EXPECT_EQ(MetaModel::lsp317().checkMessage(good, pending), Violations{});
  const Json bad = {{"jsonrpc", "2.0"}, {"id", 1}, {"error", {{"code", "E1"}}}};
  EXPECT_EQ(MetaModel::lsp317().checkMessage(bad, pending),
            (Violations{"$.error.code: must be an integer", "$.error.message: must be a string"}));
  // An error for a request whose id could not be read carries id null.
  const Json unreadable = {{"jsonrpc", "2.0"},
                           {"id", nullptr},
                           {"error", {{"code", -32700}, {"message", "invalid JSON"}}}};
  EXPECT_EQ(MetaModel::lsp317().checkMessage(unreadable, pending), Violations{});
  // textDocument/diagnostic declares its error data type.
  const Json cancelled = {
      {"jsonrpc", "2.0"},
      {"id", 2},
      {"error",
       {{"code", -32802}, {"message", "cancelled"}, {"data", {{"retriggerRequest", "yes"}}}}}};
  EXPECT_EQ(MetaModel::lsp317().checkMessage(cancelled, pending),
            (Violations{"$.error.data.retriggerRequest: expected boolean, got \"yes\""}));
}

TEST(CheckMessage, NotificationsAreCheckedForParamsAndDirection) {
  const Json publish =
      notification("textDocument/publishDiagnostics",
                   {{"uri", "file:///a.rcl"},
                    {"diagnostics", {{{"range", range()}, {"message", "m"}, {"severity", 1}}}}});
  EXPECT_EQ(MetaModel::lsp317().checkMessage(publish, {}), Violations{});
  const Json badSeverity =
      notification("textDocument/publishDiagnostics",
                   {{"uri", "file:///a.rcl"},
                    {"diagnostics", {{{"range", range()}, {"message", "m"}, {"severity", 5}}}}});
  EXPECT_EQ(MetaModel::lsp317().checkMessage(badSeverity, {}),
            (Violations{"$.params.diagnostics[0].severity: 5 is not a value of DiagnosticSeverity "
                        "(1, 2, 3, 4)"}));
  const Json didOpen = notification(
      "textDocument/didOpen",
      {{"textDocument",
        {{"uri", "file:///a.rcl"}, {"languageId", "rcl"}, {"version", 1}, {"text", ""}}}});
  EXPECT_EQ(MetaModel::lsp317().checkMessage(didOpen, {}),
            (Violations{
                "$.method: textDocument/didOpen is clientToServer; the server must not send it"}));
  EXPECT_EQ(MetaModel::lsp317().checkMessageFrom(Sender::Client, didOpen, {}), Violations{});
  EXPECT_EQ(MetaModel::lsp317().checkMessage(
                notification("$/progress", {{"token", 1}, {"value", {{"kind", "end"}}}}), {}),
            Violations{});
}

TEST(CheckMessage, ServerToClientRequestsAreChecked) {
  const Json configuration = {{"jsonrpc", "2.0"},
                              {"id", "srv-1"},
                              {"method", "workspace/configuration"},
                              {"params", {{"items", {{{"section", "rcl"}}}}}}};
  EXPECT_EQ(MetaModel::lsp317().checkMessage(configuration, {}), Violations{});
  Json missing = configuration;
  missing.erase("params");
  EXPECT_EQ(
      MetaModel::lsp317().checkMessage(missing, {}),
      (Violations{"$.params: workspace/configuration requires params (ConfigurationParams)"}));
  const Json refresh = {
      {"jsonrpc", "2.0"}, {"id", 7}, {"method", "workspace/semanticTokens/refresh"}};
  EXPECT_EQ(MetaModel::lsp317().checkMessage(refresh, {}), Violations{});
  Json floatId = refresh;
  floatId["id"] = 1.5;
  EXPECT_EQ(MetaModel::lsp317().checkMessage(floatId, {}),
            (Violations{"$.id: a request id must be an integer or a string, got 1.5"}));
}

TEST(CheckMessage, EnvelopeProblemsAreReported) {
  EXPECT_EQ(MetaModel::lsp317().checkMessage(Json::array(), {}),
            (Violations{"$: a JSON-RPC message must be an object, got an array []"}));
  EXPECT_EQ(MetaModel::lsp317().checkMessage(
                {{"method", "window/logMessage"}, {"params", {{"type", 3}, {"message", "m"}}}}, {}),
            (Violations{"$.jsonrpc: must be \"2.0\""}));
  EXPECT_EQ(MetaModel::lsp317().checkMessage(notification("window/logMessage", nullptr), {}),
            (Violations{"$.params: must be an object or an array when present, got null",
                        "$.params: window/logMessage requires params (LogMessageParams)"}));
  EXPECT_EQ(MetaModel::lsp317().checkMessage(notification("rcl/custom", Json::object()), {}),
            (Violations{"$.method: the model has no notification 'rcl/custom'"}));
  EXPECT_EQ(MetaModel::lsp317().checkMessage({{"jsonrpc", "2.0"}}, {}),
            (Violations{
                "$: neither a request, a notification nor a response (no \"method\", no \"id\")"}));
  Json extra = notification("window/logMessage", {{"type", 3}, {"message", "m"}});
  extra["Id"] = 1;
  EXPECT_EQ(MetaModel::lsp317().checkMessage(extra, {}), Violations{});
  EXPECT_EQ(MetaModel::lsp317().checkMessage(extra, {}, {.strict = true}),
            (Violations{"$.Id: not a JSON-RPC message member"}));
}

TEST(ConversationChecker, FollowsRequestsInBothDirections) {
  ConversationChecker conversation(MetaModel::lsp317());
  EXPECT_EQ(
      conversation.clientSent(
          {{"jsonrpc", "2.0"},
           {"id", 1},
           {"method", "initialize"},
           {"params",
            {{"processId", nullptr}, {"rootUri", nullptr}, {"capabilities", Json::object()}}}}),
      Violations{});
  EXPECT_EQ(conversation.serverSent(response(1, {{"capabilities", Json::object()}})), Violations{});
  // A second answer to the same request.
  EXPECT_EQ(conversation.serverSent(response(1, {{"capabilities", Json::object()}})),
            (Violations{"$.id: 1 answers no pending request"}));
  EXPECT_EQ(conversation.serverSent({{"jsonrpc", "2.0"},
                                     {"id", "s1"},
                                     {"method", "workspace/configuration"},
                                     {"params", {{"items", Json::array()}}}}),
            Violations{});
  // The client's answer is checked against workspace/configuration's result (LSPAny[]).
  EXPECT_EQ(conversation.clientSent(response("s1", {{"a", 1}})),
            (Violations{"$.result: expected LSPAny[], got an object {\"a\":1}"}));
  EXPECT_EQ(conversation.clientSent({{"jsonrpc", "2.0"},
                                     {"id", 2},
                                     {"method", "textDocument/hover"},
                                     {"params",
                                      {{"textDocument", {{"uri", "file:///a.rcl"}}},
                                       {"position", {{"line", 0}, {"character", 0}}}}}}),
            Violations{});
  EXPECT_EQ(conversation.clientSent({{"jsonrpc", "2.0"}, {"id", 2}, {"method", "shutdown"}}),
            (Violations{"$.id: 2 is still in use by a pending textDocument/hover request"}));
  EXPECT_EQ(conversation.unanswered(),
            (Violations{"request 2 (textDocument/hover) from the client was never answered"}));
}

} // namespace
} // namespace rcl::lsp::metamodel
