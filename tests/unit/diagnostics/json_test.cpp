// The JSON renderer: spec section 7 field by field.

#include "diagnostics/read_json.h"
#include "diagnostics/render.h"
#include "diagnostics/render_json.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace rcl {
namespace {

using nlohmann::json;
using test::after;
using test::error;
using test::rangeOf;
using test::warning;

TEST(JsonRenderer, WritesTheSpecExampleExactly) {
  const SourceText source("prog.rcl", "slam;\nx = 1;\nslam;goto 1, 4;\n");
  const Diagnostic d = error("S014", rangeOf(source, "goto 1, 4"),
                             "goto takes 3 arguments (x, y, yaw) or one position, got 2",
                             "add the heading, e.g. goto 1, 4, 90;");
  EXPECT_EQ(renderJson(source, {d}, -1),
            R"({"file":"prog.rcl","diagnostics":[{"phase":"syntactic","severity":"error",)"
            R"("code":"S014","line":3,"column":6,"endLine":3,"endColumn":15,)"
            R"("message":"goto takes 3 arguments (x, y, yaw) or one position, got 2",)"
            R"("fragment":"goto 1, 4","hint":"add the heading, e.g. goto 1, 4, 90;"}]})"
            "\n");
}

TEST(JsonRenderer, LeavesOutEmptyOptionalFields) {
  const SourceText source("a.rcl", "forward 4.5.0;\n");
  const json j = diagnosticToJson(
      source, error("L002", rangeOf(source, "4.5.0"), "malformed number", "", Phase::Lexical));
  EXPECT_FALSE(j.contains("hint"));
  EXPECT_FALSE(j.contains("fixes"));
  EXPECT_FALSE(j.contains("related"));
  EXPECT_FALSE(j.contains("unnecessary"));
  EXPECT_EQ(j["phase"], "lexical");
  EXPECT_EQ(j["fragment"], "4.5.0");
}

TEST(JsonRenderer, WritesFixesRelatedAndUnnecessary) {
  const SourceText source("a.rcl", "x = 1;\nforward 1\n");
  Diagnostic missing = error("S002", after(source, "forward 1"), "missing ';'");
  missing.fixes.push_back({"Insert ';'", after(source, "forward 1"), ";"});
  Diagnostic unused = warning("M101", rangeOf(source, "x"), "variable 'x' is never used");
  unused.unnecessary = true;
  unused.related.push_back({rangeOf(source, "x = 1"), "assigned here"});

  const json j = fileToJson({source, {missing, unused}});
  ASSERT_EQ(j["diagnostics"].size(), 2u);
  const json& first = j["diagnostics"][0];
  EXPECT_EQ(first["code"], "M101");
  EXPECT_EQ(first["unnecessary"], true);
  EXPECT_EQ(first["related"],
            json::parse(
                R"([{"line":1,"column":1,"endLine":1,"endColumn":6,"message":"assigned here"}])"));
  const json& second = j["diagnostics"][1];
  EXPECT_EQ(second["line"], 2);
  EXPECT_EQ(second["column"], 10);
  EXPECT_EQ(second["endColumn"], 10) << "an empty range has endColumn == column";
  EXPECT_EQ(second["fragment"], "forward 1");
  EXPECT_EQ(second["fixes"], json::parse(R"([{"title":"Insert ';'","line":2,"column":10,)"
                                         R"("endLine":2,"endColumn":10,"newText":";"}])"));
}

TEST(JsonRenderer, SortsByPosition) {
  const SourceText source("a.rcl", "a $ b @ c\n");
  const std::vector<Diagnostic> diagnostics{
      error("L006", rangeOf(source, "@"), "illegal character '@'", "", Phase::Lexical),
      error("S001", rangeOf(source, "a"), "unexpected name"),
      error("L006", rangeOf(source, "$"), "illegal character '$'", "", Phase::Lexical)};
  const json j = fileToJson({source, diagnostics});
  ASSERT_EQ(j["diagnostics"].size(), 3u);
  EXPECT_EQ(j["diagnostics"][0]["column"], 1);
  EXPECT_EQ(j["diagnostics"][1]["column"], 3);
  EXPECT_EQ(j["diagnostics"][2]["column"], 7);
}

TEST(JsonRenderer, CountsColumnsInCodePoints) {
  // U+1F600 is 4 bytes and 2 UTF-16 units, but one column.
  const SourceText source("a.rcl", "say \"\xF0\x9F\x98\x80\xF0\x9F\x98\x80\" $;\r\nslam;\r\n");
  const json j = diagnosticToJson(
      source, error("L006", rangeOf(source, "$"), "illegal character '$'", "", Phase::Lexical));
  EXPECT_EQ(j["column"], 10);
  EXPECT_EQ(j["endColumn"], 11);
  const json multi = diagnosticToJson(source, error("S001", {4, source.size()}, "x"));
  EXPECT_EQ(multi["endLine"], 2);
  EXPECT_EQ(multi["fragment"], "\"\xF0\x9F\x98\x80\xF0\x9F\x98\x80\" $; ...");
}

TEST(JsonRenderer, NeverFailsOnInvalidUtf8) {
  const SourceText source("bad\xFF.rcl", "say \xFF\xFE;\n");
  Diagnostic d = error("L007", {4, 6}, "invalid UTF-8 \xFF", "", Phase::Lexical);
  const std::string text = renderJson(source, {d});
  const json j = json::parse(text);
  EXPECT_EQ(j["file"], "bad\xEF\xBF\xBD.rcl");
  EXPECT_EQ(j["diagnostics"][0]["fragment"], "\xEF\xBF\xBD\xEF\xBF\xBD");
  EXPECT_EQ(j["diagnostics"][0]["message"], "invalid UTF-8 \xEF\xBF\xBD");
  // The object form is safe to dump with the default (throwing) error handler.
  EXPECT_NO_THROW((void)fileToJson({source, {d}}).dump());
}

TEST(JsonRenderer, ClampsRangesPastTheEnd) {
  const SourceText source("a.rcl", "slam;");
  const json j = diagnosticToJson(source, error("S001", {3, 99}, "x"));
  EXPECT_EQ(j["column"], 4);
  EXPECT_EQ(j["endColumn"], 6);
  EXPECT_EQ(j["fragment"], "m;");
}

TEST(JsonRenderer, WritesOmittedOnlyWhenSomethingWasDropped) {
  const SourceText source("a.rcl", "$\n");
  const std::vector<Diagnostic> kept{error("L006", {0, 1}, "illegal character '$'")};
  EXPECT_FALSE(fileToJson({source, kept}).contains("omitted"));
  const json j = fileToJson({source, kept, {999, 1, 0}});
  EXPECT_EQ(j["omitted"], 1000);
  EXPECT_EQ(j["diagnostics"].size(), 1u);
}

TEST(JsonRenderer, WritesOneObjectForOneFileAndAListForSeveral) {
  const SourceText a("a.rcl", "forward 1\n");
  const SourceText b("b.rcl", "slam;\n");
  const std::vector<Diagnostic> da{error("S002", after(a, "forward 1"), "missing ';'")};
  const std::vector<Diagnostic> none;
  const json one = json::parse(renderJsonFiles({{a, da}}));
  EXPECT_EQ(one["file"], "a.rcl");
  const json several = json::parse(renderJsonFiles({{a, da}, {b, none}}));
  ASSERT_TRUE(several.contains("files"));
  ASSERT_EQ(several["files"].size(), 2u);
  EXPECT_EQ(several["files"][0]["file"], "a.rcl");
  EXPECT_EQ(several["files"][1]["file"], "b.rcl");
  EXPECT_EQ(several["files"][1]["diagnostics"], json::array());
}

TEST(JsonRenderer, EmbedsInPlainJsonDocuments) {
  const SourceText source("a.rcl", "forward 1\n");
  json document;
  document["result"] = fileToJson({source, {error("S002", after(source, "forward 1"), "x")}});
  EXPECT_EQ(document["result"]["diagnostics"][0]["code"], "S002");
}

// diagnosticFromJson is the writer's inverse: what rcl-lsp publishes for rcl.runtimeVerify is
// read back from the verification JSON rclc-world prints (lsp/server/runtime_verify.h).
void expectSame(const Diagnostic& read, const Diagnostic& written) {
  EXPECT_EQ(read.phase, written.phase);
  EXPECT_EQ(read.severity, written.severity);
  EXPECT_EQ(read.code, written.code);
  EXPECT_EQ(read.range.begin, written.range.begin);
  EXPECT_EQ(read.range.end, written.range.end);
  EXPECT_EQ(read.message, written.message);
  EXPECT_EQ(read.hint, written.hint);
  ASSERT_EQ(read.fixes.size(), written.fixes.size());
  for (size_t i = 0; i < read.fixes.size(); ++i) {
    EXPECT_EQ(read.fixes[i].title, written.fixes[i].title);
    EXPECT_EQ(read.fixes[i].range.begin, written.fixes[i].range.begin);
    EXPECT_EQ(read.fixes[i].range.end, written.fixes[i].range.end);
    EXPECT_EQ(read.fixes[i].newText, written.fixes[i].newText);
  }
  ASSERT_EQ(read.related.size(), written.related.size());
  for (size_t i = 0; i < read.related.size(); ++i) {
    EXPECT_EQ(read.related[i].range.begin, written.related[i].range.begin);
    EXPECT_EQ(read.related[i].range.end, written.related[i].range.end);
    EXPECT_EQ(read.related[i].message, written.related[i].message);
  }
  EXPECT_EQ(read.unnecessary, written.unnecessary);
}

TEST(JsonReader, ReadsBackEveryFieldAtTheSameBytes) {
  // Multi-byte characters before the ranges: columns count code points, offsets bytes.
  const SourceText source("a.rcl", "say \"héllo 🤖\"; x = 1;\r\nforward 1\ngoto 1, 4;\n");
  Diagnostic missing = error("S002", after(source, "forward 1"), "missing ';'", "add ';'");
  missing.fixes.push_back({"Insert ';'", after(source, "forward 1"), ";"});
  Diagnostic unused = warning("M101", rangeOf(source, "x"), "variable 'x' is never used");
  unused.unnecessary = true;
  unused.related.push_back({rangeOf(source, "x = 1"), "assigned here"});
  const Diagnostic runtime = makeDiagnostic(Phase::Runtime, Severity::Info, "R101",
                                            rangeOf(source, "goto 1, 4"), "unknown space", "");
  for (const Diagnostic& d : {missing, unused, runtime}) {
    const nlohmann::ordered_json written = diagnosticToJson(source, d);
    expectSame(diagnosticFromJson(source, nlohmann::ordered_json::parse(written.dump())), d);
  }
}

TEST(JsonReader, RefusesWhatIsNotADiagnostic) {
  const SourceText source("a.rcl", "slam;\n");
  nlohmann::ordered_json j =
      diagnosticToJson(source, error("S002", rangeOf(source, "slam"), "missing ';'"));
  j["phase"] = "cosmic";
  EXPECT_THROW(diagnosticFromJson(source, j), std::runtime_error);
  j.erase("phase");
  EXPECT_ANY_THROW(diagnosticFromJson(source, j));
}

} // namespace
} // namespace rcl
