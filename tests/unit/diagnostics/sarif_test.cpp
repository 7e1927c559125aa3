// The SARIF renderer, checked against the SARIF 2.1.0 schema's required properties and the
// properties it allows on the objects we write (the schema forbids any other).

#include "diagnostics/render.h"
#include "diagnostics/render_json.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <set>

namespace rcl {
namespace {

using nlohmann::json;
using test::after;
using test::error;
using test::rangeOf;
using test::warning;

/// Checks the keys of `object`: all of `required` present, none outside `allowed`.
void expectKeys(const json& object, const std::set<std::string>& required,
                const std::set<std::string>& allowed, const std::string& where) {
  ASSERT_TRUE(object.is_object()) << where;
  for (const std::string& key : required) {
    EXPECT_TRUE(object.contains(key)) << where << " lacks required '" << key << "'";
  }
  for (const auto& [key, value] : object.items()) {
    EXPECT_TRUE(allowed.count(key) > 0 || required.count(key) > 0)
        << where << " has '" << key << "', which the schema does not allow";
  }
}

void expectMessage(const json& message, const std::string& where) {
  expectKeys(message, {"text"}, {"id", "markdown", "arguments", "properties"}, where);
  EXPECT_TRUE(message["text"].is_string()) << where;
}

void expectRegion(const json& region, const std::string& where) {
  expectKeys(region, {"startLine"},
             {"startColumn", "endLine", "endColumn", "charOffset", "charLength", "byteOffset",
              "byteLength", "snippet", "message", "sourceLanguage", "properties"},
             where);
  for (const char* key : {"startLine", "startColumn", "endLine", "endColumn"}) {
    ASSERT_TRUE(region[key].is_number_integer()) << where << "." << key;
    EXPECT_GE(region[key].get<int>(), 1) << where << "." << key;
  }
  EXPECT_GE(region["endLine"].get<int>(), region["startLine"].get<int>()) << where;
  if (region["endLine"] == region["startLine"]) {
    EXPECT_GE(region["endColumn"].get<int>(), region["startColumn"].get<int>()) << where;
  }
  if (region.contains("snippet")) {
    expectKeys(region["snippet"], {}, {"text", "binary", "rendered", "properties"}, where);
  }
}

void expectPhysicalLocation(const json& location, const std::string& where) {
  expectKeys(location, {"artifactLocation"}, {"address", "region", "contextRegion", "properties"},
             where);
  expectKeys(location["artifactLocation"], {"uri"},
             {"uriBaseId", "index", "description", "properties"}, where + ".artifactLocation");
  EXPECT_TRUE(location["artifactLocation"]["uri"].is_string());
  expectRegion(location["region"], where + ".region");
}

/// The structure rules of SARIF 2.1.0 that apply to what rcl writes.
void expectValidSarif(const json& log) {
  expectKeys(log, {"version", "runs"}, {"$schema", "inlineExternalProperties", "properties"},
             "log");
  EXPECT_EQ(log["version"], "2.1.0");
  EXPECT_EQ(log["$schema"], "https://json.schemastore.org/sarif-2.1.0.json");
  ASSERT_TRUE(log["runs"].is_array());
  for (const json& run : log["runs"]) {
    expectKeys(run, {"tool"},
               {"invocations",
                "conversion",
                "language",
                "versionControlProvenance",
                "originalUriBaseIds",
                "artifacts",
                "logicalLocations",
                "graphs",
                "results",
                "automationDetails",
                "runAggregates",
                "baselineGuid",
                "redactionTokens",
                "defaultEncoding",
                "defaultSourceLanguage",
                "newlineSequences",
                "columnKind",
                "externalPropertyFileReferences",
                "threadFlowLocations",
                "taxonomies",
                "addresses",
                "translations",
                "policies",
                "webRequests",
                "webResponses",
                "specialLocations",
                "properties"},
               "run");
    EXPECT_EQ(run["columnKind"], "unicodeCodePoints");
    expectKeys(run["tool"], {"driver"}, {"extensions", "properties"}, "tool");
    const json& driver = run["tool"]["driver"];
    expectKeys(driver, {"name"},
               {"guid",
                "version",
                "semanticVersion",
                "informationUri",
                "rules",
                "fullName",
                "organization",
                "product",
                "dottedQuadFileVersion",
                "downloadUri",
                "notifications",
                "taxa",
                "locations",
                "language",
                "contents",
                "isComprehensive",
                "localizedDataSemanticVersion",
                "minimumRequiredLocalizedDataSemanticVersion",
                "associatedComponent",
                "translationMetadata",
                "supportedTaxonomies",
                "shortDescription",
                "fullDescription",
                "releaseDateUtc",
                "globalMessageStrings",
                "properties"},
               "driver");
    EXPECT_TRUE(driver["name"].is_string());
    std::set<std::string> ids;
    for (const json& rule : driver["rules"]) {
      expectKeys(rule, {"id"},
                 {"deprecatedIds", "guid", "deprecatedGuids", "name", "deprecatedNames",
                  "shortDescription", "fullDescription", "messageStrings", "defaultConfiguration",
                  "helpUri", "help", "relationships", "properties"},
                 "rule");
      EXPECT_TRUE(ids.insert(rule["id"].get<std::string>()).second) << "rule ids are unique";
      expectKeys(rule["shortDescription"], {"text"}, {"markdown", "properties"},
                 "rule.shortDescription");
    }
    for (const json& result : run["results"]) {
      expectKeys(result, {"message"},
                 {"ruleId",
                  "ruleIndex",
                  "rule",
                  "kind",
                  "level",
                  "analysisTarget",
                  "locations",
                  "guid",
                  "correlationGuid",
                  "occurrenceCount",
                  "partialFingerprints",
                  "fingerprints",
                  "stacks",
                  "codeFlows",
                  "graphs",
                  "graphTraversals",
                  "relatedLocations",
                  "suppressions",
                  "baselineState",
                  "rank",
                  "attachments",
                  "hostedViewerUri",
                  "workItemUris",
                  "provenance",
                  "fixes",
                  "taxa",
                  "webRequest",
                  "webResponse",
                  "properties"},
                 "result");
      expectMessage(result["message"], "result.message");
      const std::string level = result["level"];
      EXPECT_TRUE(level == "error" || level == "warning" || level == "note" || level == "none");
      const size_t index = result["ruleIndex"];
      ASSERT_LT(index, driver["rules"].size());
      EXPECT_EQ(driver["rules"][index]["id"], result["ruleId"]);
      for (const json& location : result["locations"]) {
        expectKeys(location, {},
                   {"id", "physicalLocation", "logicalLocations", "message", "annotations",
                    "relationships", "properties"},
                   "location");
        expectPhysicalLocation(location["physicalLocation"], "location.physicalLocation");
      }
      for (const json& location : result.value("relatedLocations", json::array())) {
        expectPhysicalLocation(location["physicalLocation"], "relatedLocation");
        expectMessage(location["message"], "relatedLocation.message");
      }
      for (const json& fix : result.value("fixes", json::array())) {
        expectKeys(fix, {"artifactChanges"}, {"description", "properties"}, "fix");
        ASSERT_GE(fix["artifactChanges"].size(), 1u);
        for (const json& change : fix["artifactChanges"]) {
          expectKeys(change, {"artifactLocation", "replacements"}, {"properties"},
                     "artifactChange");
          ASSERT_GE(change["replacements"].size(), 1u);
          for (const json& replacement : change["replacements"]) {
            expectKeys(replacement, {"deletedRegion"}, {"insertedContent", "properties"},
                       "replacement");
            expectRegion(replacement["deletedRegion"], "deletedRegion");
          }
        }
      }
    }
  }
}

const SarifOptions kOptions{"0.1.0", "https://example.org/rcl",
                            "https://example.org/rcl/docs/diagnostics.md"};

TEST(SarifRenderer, WritesAValidLogForSeveralFilesInOneRun) {
  const SourceText a("src/a.rcl", "x = 1;\nforward 1\n");
  const SourceText b("src/b.rcl", "graps \"cup\";\n");
  Diagnostic missing = error("S002", after(a, "forward 1"), "missing ';'", "end it with ';'");
  missing.fixes.push_back({"Insert ';'", after(a, "forward 1"), ";"});
  Diagnostic unused = warning("M101", rangeOf(a, "x"), "variable 'x' is never used");
  unused.related.push_back({rangeOf(a, "x = 1"), "assigned here"});
  const std::vector<Diagnostic> da{missing, unused};
  const std::vector<Diagnostic> db{
      error("S005", rangeOf(b, "graps"), "unknown command 'graps'; did you mean 'grasp'?")};

  const json log = json::parse(renderSarif({{a, da}, {b, db}}, kOptions));
  expectValidSarif(log);
  ASSERT_EQ(log["runs"].size(), 1u);
  const json& run = log["runs"][0];
  const json& driver = run["tool"]["driver"];
  EXPECT_EQ(driver["name"], "rcl");
  EXPECT_EQ(driver["version"], "0.1.0");
  EXPECT_EQ(driver["informationUri"], "https://example.org/rcl");
  ASSERT_EQ(driver["rules"].size(), 3u);
  EXPECT_EQ(driver["rules"][0]["id"], "M101");
  EXPECT_EQ(driver["rules"][1]["id"], "S002");
  EXPECT_EQ(driver["rules"][2]["id"], "S005");
  EXPECT_EQ(driver["rules"][1]["helpUri"], "https://example.org/rcl/docs/diagnostics.md#s002");
  EXPECT_EQ(driver["rules"][1]["shortDescription"]["text"], codeSummary("S002"));

  const json& results = run["results"];
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[0]["ruleId"], "M101");
  EXPECT_EQ(results[0]["level"], "warning");
  EXPECT_EQ(results[0]["relatedLocations"][0]["message"]["text"], "assigned here");
  EXPECT_EQ(results[1]["ruleId"], "S002");
  EXPECT_EQ(results[1]["level"], "error");
  EXPECT_EQ(results[1]["message"]["text"], "missing ';'. Hint: end it with ';'");
  const json& region = results[1]["locations"][0]["physicalLocation"]["region"];
  EXPECT_EQ(region, json::parse(R"({"startLine":2,"startColumn":10,"endLine":2,"endColumn":10})"));
  const json& replacement = results[1]["fixes"][0]["artifactChanges"][0]["replacements"][0];
  EXPECT_EQ(replacement["insertedContent"]["text"], ";");
  EXPECT_EQ(results[2]["locations"][0]["physicalLocation"]["artifactLocation"]["uri"], "src/b.rcl");
  EXPECT_EQ(results[2]["locations"][0]["physicalLocation"]["region"]["snippet"]["text"], "graps");
}

TEST(SarifRenderer, CountsColumnsInCodePoints) {
  const SourceText source("a.rcl", "say \"\xF0\x9F\x98\x80\" $;\n");
  const json log = sarifLog(
      {{source, {error("L006", rangeOf(source, "$"), "illegal character", "", Phase::Lexical)}}},
      kOptions);
  expectValidSarif(log);
  const json& region = log["runs"][0]["results"][0]["locations"][0]["physicalLocation"]["region"];
  EXPECT_EQ(region["startColumn"], 9);
  EXPECT_EQ(region["endColumn"], 10);
}

TEST(SarifRenderer, EncodesPathsAsUriReferences) {
  const SourceText spaced("my dir\\prog 1%.rcl", "$\n");
  const SourceText colon("c:prog.rcl", "$\n");
  const std::vector<Diagnostic> d{error("L006", {0, 1}, "illegal character", "", Phase::Lexical)};
  const json log = sarifLog({{spaced, d}, {colon, d}}, kOptions);
  expectValidSarif(log);
  const json& results = log["runs"][0]["results"];
  EXPECT_EQ(results[0]["locations"][0]["physicalLocation"]["artifactLocation"]["uri"],
            "my%20dir/prog%201%25.rcl");
  EXPECT_EQ(results[1]["locations"][0]["physicalLocation"]["artifactLocation"]["uri"],
            "c%3Aprog.rcl");
}

TEST(SarifRenderer, LeavesOutUnknownUris) {
  const SourceText source("a.rcl", "$\n");
  const json log = sarifLog({{source, {error("L006", {0, 1}, "x", "", Phase::Lexical)}}},
                            SarifOptions{"1.2.3", "", ""});
  expectValidSarif(log);
  const json& driver = log["runs"][0]["tool"]["driver"];
  EXPECT_FALSE(driver.contains("informationUri"));
  EXPECT_FALSE(driver["rules"][0].contains("helpUri"));
}

TEST(SarifRenderer, ReportsOmittedDiagnosticsAsANote) {
  const SourceText source("a.rcl", "$$\n");
  const std::vector<Diagnostic> kept{error("L006", {0, 1}, "x", "", Phase::Lexical)};
  const json log = sarifLog({{source, kept, {7, 0, 0}}}, kOptions);
  expectValidSarif(log);
  const json& results = log["runs"][0]["results"];
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[1]["ruleId"], "S099");
  EXPECT_EQ(results[1]["level"], "note");
  EXPECT_EQ(results[1]["message"]["text"].get<std::string>().rfind(
                "too many errors: 7 more not shown", 0),
            0u);
}

TEST(SarifRenderer, WritesAnEmptyRunForNoDiagnostics) {
  const SourceText source("a.rcl", "slam;\n");
  const json log = json::parse(renderSarif({{source, {}}}, kOptions));
  expectValidSarif(log);
  EXPECT_EQ(log["runs"][0]["results"], json::array());
  EXPECT_EQ(log["runs"][0]["tool"]["driver"]["rules"], json::array());
}

} // namespace
} // namespace rcl
