#include "lsp_metamodel/meta_model.h"

#include <gtest/gtest.h>
#include <stdexcept>

namespace rcl::lsp::metamodel {
namespace {

Json diagnostic(int severity) {
  return {{"range",
           {{"start", {{"line", 0}, {"character", 4}}}, {"end", {{"line", 0}, {"character", 9}}}}},
          {"severity", severity},
          {"code", "E012"},
          {"source", "rcl"},
          {"message", "unknown command 'mvoe'"}};
}

Json initializeResult() {
  return {
      {"capabilities",
       {{"positionEncoding", "utf-16"},
        {"textDocumentSync", {{"openClose", true}, {"change", 2}}},
        {"hoverProvider", true},
        {"completionProvider", {{"triggerCharacters", {"."}}, {"resolveProvider", false}}},
        {"definitionProvider", {{"workDoneProgress", false}}},
        {"diagnosticProvider", {{"interFileDependencies", false}, {"workspaceDiagnostics", false}}},
        {"semanticTokensProvider",
         {{"legend",
           {{"tokenTypes", {"keyword", "rclWaypoint"}}, {"tokenModifiers", Json::array()}}},
          {"full", true}}}}},
      {"serverInfo", {{"name", "rcl-lsp"}, {"version", "0.1.0"}}}};
}

TEST(MetaModel, LoadsTheLsp317Model) {
  EXPECT_EQ(MetaModel::lsp317().version(), "3.17.0");
  EXPECT_TRUE(MetaModel::lsp317().hasRequest("initialize"));
  EXPECT_TRUE(MetaModel::lsp317().hasNotification("textDocument/publishDiagnostics"));
  EXPECT_TRUE(MetaModel::lsp317().hasType("InitializeResult"));
  EXPECT_TRUE(MetaModel::lsp317().hasType("DiagnosticSeverity"));
  EXPECT_TRUE(MetaModel::lsp317().hasType("LSPAny"));
  EXPECT_FALSE(MetaModel::lsp317().hasType("NoSuchType"));
  EXPECT_FALSE(MetaModel::lsp317().hasRequest("textDocument/publishDiagnostics"));
}

TEST(MetaModel, CorrectInitializeResultConformsEvenStrictly) {
  EXPECT_EQ(MetaModel::lsp317().checkRequestResult("initialize", initializeResult()), Violations{});
  EXPECT_EQ(
      MetaModel::lsp317().checkRequestResult("initialize", initializeResult(), {.strict = true}),
      Violations{});
}

TEST(MetaModel, BrokenInitializeResultIsExplained) {
  Json result = initializeResult();
  result["capabilities"]["textDocumentSync"] = 7;
  result["serverInfo"].erase("name");
  // Only the enumeration alternative of `TextDocumentSyncOptions | TextDocumentSyncKind` can
  // take a number, so its explanation stands alone; serverInfo has a literal type.
  EXPECT_EQ(
      MetaModel::lsp317().checkRequestResult("initialize", result),
      (Violations{
          "$.capabilities.textDocumentSync: 7 is not a value of TextDocumentSyncKind (0, 1, 2)",
          "$.serverInfo: missing required property \"name\" of { name, version? }"}));
  result["capabilities"]["textDocumentSync"] = "full";
  EXPECT_EQ(MetaModel::lsp317().checkRequestResult("initialize", result)[0],
            "$.capabilities.textDocumentSync: expected TextDocumentSyncOptions | "
            "TextDocumentSyncKind, got \"full\"");
  EXPECT_EQ(MetaModel::lsp317().checkRequestResult("initialize", Json::object()),
            (Violations{"$: missing required property \"capabilities\" of InitializeResult"}));
}

TEST(MetaModel, PublishDiagnosticsWithBadSeverityAndMissingRangeIsFlagged) {
  Json params = {{"uri", "file:///work/patrol.rcl"},
                 {"version", 3},
                 {"diagnostics", {diagnostic(1), diagnostic(5), diagnostic(2)}}};
  params["diagnostics"][2].erase("range");
  const Violations v =
      MetaModel::lsp317().checkNotificationParams("textDocument/publishDiagnostics", params);
  EXPECT_EQ(v, (Violations{
                   "$.diagnostics[1].severity: 5 is not a value of DiagnosticSeverity (1, 2, 3, 4)",
                   "$.diagnostics[2]: missing required property \"range\" of Diagnostic"}));
  params["diagnostics"][1]["severity"] = 4;
  params["diagnostics"][2]["range"] = diagnostic(1)["range"];
  EXPECT_EQ(MetaModel::lsp317().checkNotificationParams("textDocument/publishDiagnostics", params),
            Violations{});
}

TEST(MetaModel, UriWithoutSchemeIsFlagged) {
  const Json params = {{"uri", "/work/patrol.rcl"}, {"diagnostics", Json::array()}};
  EXPECT_EQ(MetaModel::lsp317().checkNotificationParams("textDocument/publishDiagnostics", params),
            (Violations{"$.uri: expected DocumentUri, got \"/work/patrol.rcl\""}));
}

TEST(MetaModel, OptionalIsNotNullable) {
  Json d = diagnostic(1);
  d["severity"] = nullptr;
  EXPECT_EQ(MetaModel::lsp317().checkType("Diagnostic", d),
            (Violations{"$.severity: expected DiagnosticSeverity (a uinteger), got null"}));
}

TEST(MetaModel, HoverResultAcceptsEachAlternativeAndNull) {
  const Json markup = {{"contents", {{"kind", "markdown"}, {"value", "**move** `x`"}}}};
  const Json marked = {{"contents", "plain"}};
  const Json markedList = {{"contents", {"a", {{"language", "rcl"}, {"value", "move 1"}}}}};
  const Json withRange = {{"contents", {{"kind", "plaintext"}, {"value", "x"}}},
                          {"range", diagnostic(1)["range"]}};
  for (const Json& hover : {markup, marked, markedList, withRange, Json()}) {
    EXPECT_EQ(MetaModel::lsp317().checkRequestResult("textDocument/hover", hover), Violations{})
        << hover;
  }
}

TEST(MetaModel, HoverWithUnknownMarkupKindPointsAtTheClosestAlternative) {
  const Json hover = {{"contents", {{"kind", "html"}, {"value", "<b>x</b>"}}}};
  const Violations v = MetaModel::lsp317().checkRequestResult("textDocument/hover", hover);
  ASSERT_EQ(v.size(), 2u) << testing::PrintToString(v);
  EXPECT_EQ(v[0], "$.contents: matches none of MarkupContent | MarkedString | MarkedString[]; "
                  "closest is MarkupContent:");
  EXPECT_EQ(v[1],
            "$.contents.kind: \"html\" is not a value of MarkupKind (\"plaintext\", \"markdown\")");
}

TEST(MetaModel, NullResultOnlyWhereTheModelAllowsIt) {
  EXPECT_EQ(MetaModel::lsp317().checkRequestResult("shutdown", nullptr), Violations{});
  EXPECT_EQ(MetaModel::lsp317().checkRequestResult("shutdown", Json::object()),
            (Violations{"$: expected null, got an object {}"}));
  EXPECT_EQ(MetaModel::lsp317().checkRequestResult("textDocument/definition", nullptr),
            Violations{});
  EXPECT_EQ(MetaModel::lsp317().checkRequestResult("initialize", nullptr),
            (Violations{"$: expected InitializeResult (an object), got null"}));
}

TEST(MetaModel, OrTypesAcceptEveryAlternative) {
  const Json location = {{"uri", "file:///a.rcl"}, {"range", diagnostic(1)["range"]}};
  const Json link = {{"targetUri", "file:///a.rcl"},
                     {"targetRange", diagnostic(1)["range"]},
                     {"targetSelectionRange", diagnostic(1)["range"]}};
  for (const Json& result :
       {location, Json::array({location}), Json::array({link}), Json::array()}) {
    EXPECT_EQ(MetaModel::lsp317().checkRequestResult("textDocument/definition", result),
              Violations{})
        << result;
  }
  EXPECT_EQ(MetaModel::lsp317().checkRequestResult("textDocument/definition", "a.rcl"),
            (Violations{"$: expected Definition | DefinitionLink[] | null, got \"a.rcl\""}));
}

TEST(MetaModel, LspAnyAcceptsAnyJsonAndLspObjectOnlyObjects) {
  for (const Json& value :
       {Json(), Json(true), Json(-3), Json(1.5), Json("s"), Json::array({1, "a", nullptr}),
        Json{{"nested", {{"deep", {1, 2, {{"x", nullptr}}}}}}}}) {
    EXPECT_EQ(MetaModel::lsp317().checkType("LSPAny", value), Violations{}) << value;
  }
  EXPECT_EQ(MetaModel::lsp317().checkType("LSPObject", Json{{"a", {1, 2}}}), Violations{});
  EXPECT_EQ(MetaModel::lsp317().checkType("LSPObject", Json::array()),
            (Violations{"$: expected map<string, LSPAny>, got an array []"}));
  const Json command = {
      {"title", "Run"}, {"command", "rcl.run"}, {"arguments", {1, "x", {{"k", true}}}}};
  EXPECT_EQ(MetaModel::lsp317().checkType("Command", command), Violations{});
}

TEST(MetaModel, IntegersAreCheckedForRangeAndIntegrality) {
  const auto position = [](const Json& line) { return Json{{"line", line}, {"character", 0}}; };
  EXPECT_EQ(MetaModel::lsp317().checkType("Position", position(3)), Violations{});
  EXPECT_EQ(MetaModel::lsp317().checkType("Position", position(3.0)), Violations{});
  EXPECT_EQ(MetaModel::lsp317().checkType("Position", position(2147483647)), Violations{});
  for (const Json& bad : {Json(-1), Json(2147483648LL), Json(1.5), Json("3")}) {
    EXPECT_EQ(MetaModel::lsp317().checkType("Position", position(bad)),
              (Violations{"$.line: expected uinteger, got " + bad.dump()}));
  }
  EXPECT_EQ(MetaModel::lsp317().checkType(
                "PublishDiagnosticsParams",
                {{"uri", "file:///a"}, {"version", -2147483648LL}, {"diagnostics", Json::array()}}),
            Violations{});
}

TEST(MetaModel, ExtraPropertiesAreReportedOnlyInStrictMode) {
  Json result = initializeResult();
  result["serverinfo"] = {{"name", "typo"}};
  result["capabilities"]["hoverProvider"] = {{"workDoneProgress", true}, {"colour", "red"}};
  EXPECT_EQ(MetaModel::lsp317().checkRequestResult("initialize", result), Violations{});
  const Violations strict =
      MetaModel::lsp317().checkRequestResult("initialize", result, {.strict = true});
  EXPECT_EQ(
      strict,
      (Violations{"$.capabilities.hoverProvider.colour: HoverOptions has no property \"colour\"",
                  "$.serverinfo: InitializeResult has no property \"serverinfo\""}));
}

TEST(MetaModel, EnumerationsHonourSupportsCustomValues) {
  const Json action = {{"title", "Fix"}, {"kind", "quickfix"}};
  EXPECT_EQ(MetaModel::lsp317().checkType("CodeAction", action), Violations{});
  EXPECT_EQ(MetaModel::lsp317().checkType("CodeAction", {{"title", "Fix"}, {"kind", "rcl.custom"}}),
            Violations{});
  EXPECT_EQ(MetaModel::lsp317().checkType("CodeAction", {{"title", "Fix"}, {"kind", 3}}),
            (Violations{"$.kind: expected CodeActionKind (a string), got 3"}));
  EXPECT_EQ(MetaModel::lsp317().checkType("MarkupKind", "markdown"), Violations{});
  EXPECT_EQ(MetaModel::lsp317().checkType("MarkupKind", "html").size(), 1u);
  EXPECT_EQ(MetaModel::lsp317().checkType("DiagnosticSeverity", "1"),
            (Violations{"$: expected DiagnosticSeverity (a uinteger), got \"1\""}));
}

TEST(MetaModel, MapsCheckKeysAndValues) {
  const Json edit = {{"range", diagnostic(1)["range"]}, {"newText", "move"}};
  EXPECT_EQ(
      MetaModel::lsp317().checkType("WorkspaceEdit", {{"changes", {{"file:///a.rcl", {edit}}}}}),
      Violations{});
  const Violations v =
      MetaModel::lsp317().checkType("WorkspaceEdit", {{"changes", {{"a.rcl", {edit, 3}}}}});
  EXPECT_EQ(v, (Violations{"$.changes[\"a.rcl\"] (key): expected DocumentUri, got \"a.rcl\"",
                           "$.changes[\"a.rcl\"][1]: expected TextEdit (an object), got 3"}));
}

TEST(MetaModel, TuplesCheckLengthAndItems) {
  EXPECT_EQ(MetaModel::lsp317().checkType("ParameterInformation", {{"label", {0, 4}}}),
            Violations{});
  EXPECT_EQ(MetaModel::lsp317().checkType("ParameterInformation", {{"label", "speed"}}),
            Violations{});
  for (const Json& label : {Json{0}, Json{0, 1, 2}, Json{0, -1}}) {
    EXPECT_FALSE(MetaModel::lsp317().checkType("ParameterInformation", {{"label", label}}).empty())
        << label;
  }
}

TEST(MetaModel, StringLiteralsAndRedefinedInheritedProperties) {
  // CreateFile narrows ResourceOperation's `kind: string` to the literal "create".
  EXPECT_EQ(
      MetaModel::lsp317().checkType("CreateFile", {{"kind", "create"}, {"uri", "file:///new.rcl"}}),
      Violations{});
  EXPECT_EQ(
      MetaModel::lsp317().checkType("CreateFile", {{"kind", "rename"}, {"uri", "file:///new.rcl"}}),
      (Violations{"$.kind: expected \"create\", got \"rename\""}));
}

TEST(MetaModel, InheritedPropertiesAreChecked) {
  // HoverParams gets textDocument and position from TextDocumentPositionParams (extends) and
  // workDoneToken from WorkDoneProgressParams (mixin).
  const Json params = {{"textDocument", {{"uri", "file:///a.rcl"}}},
                       {"position", {{"line", 1}, {"character", 2}}},
                       {"workDoneToken", "t1"}};
  EXPECT_EQ(MetaModel::lsp317().checkRequestParams("textDocument/hover", params, {.strict = true}),
            Violations{});
  Json broken = params;
  broken.erase("position");
  broken["workDoneToken"] = true;
  EXPECT_EQ(MetaModel::lsp317().checkRequestParams("textDocument/hover", broken),
            (Violations{"$: missing required property \"position\" of HoverParams",
                        "$.workDoneToken: expected integer | string, got true"}));
}

TEST(MetaModel, ParamsPresenceFollowsTheModel) {
  EXPECT_EQ(MetaModel::lsp317().checkRequestParams("shutdown", nullptr), Violations{});
  EXPECT_EQ(MetaModel::lsp317().checkRequestParams("shutdown", Json::object()),
            (Violations{"$: shutdown takes no params"}));
  EXPECT_EQ(MetaModel::lsp317().checkRequestParams("textDocument/hover", nullptr),
            (Violations{"$: textDocument/hover requires params (HoverParams)"}));
  EXPECT_EQ(MetaModel::lsp317().checkRequestParams("no/such", nullptr),
            (Violations{"$: the model has no request 'no/such'"}));
  EXPECT_EQ(MetaModel::lsp317().checkType("NoSuchType", 1),
            (Violations{"$: the model has no type 'NoSuchType'"}));
}

TEST(MetaModel, DeepValuesAreRefusedWithoutExhaustingTheStack) {
  Json deep = Json::array();
  for (int i = 0; i < 5000; ++i) {
    deep = Json::array({std::move(deep)});
  }
  const Violations v = MetaModel::lsp317().checkType("LSPAny", deep);
  ASSERT_FALSE(v.empty());
  bool reported = false;
  for (const std::string& line : v) {
    reported = reported || line.find("nested too deeply to check") != std::string::npos;
  }
  EXPECT_TRUE(reported);
  Json moderate = Json::array();
  for (int i = 0; i < 150; ++i) {
    moderate = Json::array({std::move(moderate)});
  }
  EXPECT_EQ(MetaModel::lsp317().checkType("LSPAny", moderate), Violations{});
}

// A hand-written model for the kinds LSP 3.17 itself hardly uses.
Json smallModel() {
  return Json::parse(R"({
    "metaData": {"version": "test"},
    "requests": [], "notifications": [], "typeAliases": [
      {"name": "Flag", "type": {"kind": "booleanLiteral", "value": true}},
      {"name": "Answer", "type": {"kind": "integerLiteral", "value": 42}},
      {"name": "Both", "type": {"kind": "and", "items": [
        {"kind": "reference", "name": "A"}, {"kind": "reference", "name": "B"}]}}
    ],
    "enumerations": [],
    "structures": [
      {"name": "A", "properties": [{"name": "a", "type": {"kind": "base", "name": "string"}}]},
      {"name": "B", "properties": [{"name": "b", "type": {"kind": "base", "name": "integer"},
                                    "optional": true}]}
    ]})");
}

TEST(MetaModel, BooleanAndIntegerLiteralsAndIntersections) {
  const MetaModel model = MetaModel::fromJson(smallModel(), "small");
  EXPECT_EQ(model.version(), "test");
  EXPECT_EQ(model.checkType("Flag", true), Violations{});
  EXPECT_EQ(model.checkType("Flag", false), (Violations{"$: expected true, got false"}));
  EXPECT_EQ(model.checkType("Answer", 42), Violations{});
  EXPECT_EQ(model.checkType("Answer", 41), (Violations{"$: expected 42, got 41"}));
  EXPECT_EQ(model.checkType("Both", {{"a", "x"}, {"b", 1}}, {.strict = true}), Violations{});
  EXPECT_EQ(
      model.checkType("Both", {{"b", "no"}}),
      (Violations{"$: missing required property \"a\" of A", "$.b: expected integer, got \"no\""}));
  EXPECT_EQ(model.checkType("Both", {{"a", "x"}, {"c", 1}}, {.strict = true}),
            (Violations{"$.c: A & B has no property \"c\""}));
}

TEST(MetaModel, BrokenModelsAreRefusedAsAWhole) {
  const auto refusal = [](Json model) -> std::string {
    try {
      MetaModel::fromJson(std::move(model), "broken.json");
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "accepted";
  };
  Json unknownKind = smallModel();
  unknownKind["typeAliases"][0]["type"]["kind"] = "union";
  EXPECT_EQ(refusal(unknownKind), "broken.json: $.typeAliases.Flag: unknown type kind 'union'");
  Json dangling = smallModel();
  dangling["typeAliases"][2]["type"]["items"][1]["name"] = "C";
  EXPECT_EQ(refusal(dangling),
            "broken.json: $.typeAliases.Both(and): reference to unknown type 'C'");
  Json cycle = smallModel();
  cycle["structures"][0]["extends"] = {{{"kind", "reference"}, {"name", "B"}}};
  cycle["structures"][1]["extends"] = {{{"kind", "reference"}, {"name", "A"}}};
  EXPECT_NE(refusal(cycle).find("inherits from itself"), std::string::npos);
  EXPECT_EQ(refusal(Json::array()), "broken.json: $: the model must be an object");
  EXPECT_THROW(MetaModel::load("/nonexistent/metaModel.json"), std::runtime_error);
}

} // namespace
} // namespace rcl::lsp::metamodel
