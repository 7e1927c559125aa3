// The terminal renderer: exact output, caret placement, colours, clipping and safety.

#include "diagnostics/render.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace rcl {
namespace {

using test::after;
using test::error;
using test::rangeOf;
using test::warning;

/// The caret line of the first snippet in `out`: the line after the first source line.
std::string caretLine(const std::string& out) {
  const size_t first = out.find('\n');
  const size_t second = out.find('\n', first + 1);
  const size_t third = out.find('\n', second + 1);
  return out.substr(second + 1, third - second - 1);
}

TEST(HumanRenderer, ShowsTheSpecExampleClangStyle) {
  const SourceText source("prog.rcl", "slam;\nx = 1;\nslam;goto 1, 4;\n");
  Diagnostic d = error("S014", rangeOf(source, "goto 1, 4"),
                       "goto takes 3 arguments (x, y, yaw) or one position, got 2",
                       "add the heading, e.g. goto 1, 4, 90;");
  d.fixes.push_back({"Add the heading", after(source, "goto 1, 4"), ", 90"});
  EXPECT_EQ(renderHuman(source, {d}),
            "prog.rcl:3:6: error[S014]: goto takes 3 arguments (x, y, yaw) or one position, got 2\n"
            "   3 | slam;goto 1, 4;\n"
            "     |      ^~~~~~~~~\n"
            "  hint: add the heading, e.g. goto 1, 4, 90;\n"
            "  fix: insert ', 90' at 3:15\n"
            "1 error generated.\n");
}

TEST(HumanRenderer, ShowsRelatedLocationsAsNotesAndSortsByPosition) {
  const SourceText source("a.rcl", "x = 1;\nforward y;\n");
  Diagnostic undeclared =
      error("M001", rangeOf(source, "y"), "undeclared variable 'y'", "", Phase::Semantic);
  Diagnostic unused = warning("M101", rangeOf(source, "x"), "variable 'x' is never used");
  unused.related.push_back({rangeOf(source, "x = 1"), "'x' is assigned here"});
  EXPECT_EQ(renderHuman(source, {undeclared, unused}),
            "a.rcl:1:1: warning[M101]: variable 'x' is never used\n"
            "   1 | x = 1;\n"
            "     | ^\n"
            "a.rcl:1:1: note: 'x' is assigned here\n"
            "   1 | x = 1;\n"
            "     | ^~~~~\n"
            "a.rcl:2:9: error[M001]: undeclared variable 'y'\n"
            "   2 | forward y;\n"
            "     |         ^\n"
            "1 error, 1 warning generated.\n");
}

TEST(HumanRenderer, CountsColumnsInCodePointsAndCaretsInCells) {
  // An astral emoji is 4 bytes, 1 column, 2 terminal cells; é is 2 bytes, 1 column, 1 cell.
  const SourceText source("a.rcl", "say \"\xF0\x9F\x98\x80\xC3\xA9\"; $;\n");
  const std::string out = renderHuman(
      source, {error("L006", rangeOf(source, "$"), "illegal character '$'", "", Phase::Lexical)});
  EXPECT_EQ(out.substr(0, out.find('\n')), "a.rcl:1:11: error[L006]: illegal character '$'");
  EXPECT_EQ(caretLine(out), "     |            ^");
}

TEST(HumanRenderer, ExpandsTabsToTheSameStopsInBothLines) {
  const SourceText source("a.rcl", "if x:\n\tforward\t1, 2;\n");
  const std::string out = renderHuman(
      source, {error("S014", rangeOf(source, "1, 2"), "forward takes 1 argument, got 2")},
      {.tabWidth = 4});
  EXPECT_NE(out.find("   2 |     forward 1, 2;\n"), std::string::npos) << out;
  EXPECT_EQ(caretLine(out), "     |             ^~~~");
  EXPECT_EQ(out.substr(0, out.find('\n')),
            "a.rcl:2:10: error[S014]: forward takes 1 argument, got 2");
}

TEST(HumanRenderer, PutsTheCaretOfAMissingSemicolonAfterTheLine) {
  const SourceText source("a.rcl", "forward 1\r\nslam;\r\n");
  const std::string out =
      renderHuman(source, {error("S002", after(source, "forward 1"), "missing ';'")});
  EXPECT_EQ(out, "a.rcl:1:10: error[S002]: missing ';'\n"
                 "   1 | forward 1\n"
                 "     |          ^\n"
                 "1 error generated.\n")
      << "the '\\r' of CRLF is not shown";
}

TEST(HumanRenderer, ShowsARangeAtTheEndOfTheFile) {
  const SourceText source("a.rcl", "if x:\n");
  const std::string out = renderHuman(
      source, {error("S011", {source.size(), source.size()}, "'if' has no indented body")});
  EXPECT_EQ(out, "a.rcl:1:7: error[S011]: 'if' has no indented body\n"
                 "   1 | if x:\n"
                 "     |      ^\n"
                 "1 error generated.\n");
  const SourceText empty("empty.rcl", "");
  EXPECT_EQ(renderHuman(empty, {error("S004", {0, 0}, "empty program")}),
            "empty.rcl:1:1: error[S004]: empty program\n"
            "   1 |\n"
            "     | ^\n"
            "1 error generated.\n");
}

TEST(HumanRenderer, UnderlinesARangeOverSeveralLinesToTheEndOfItsFirstLine) {
  const SourceText source("a.rcl", "x = (1 +\n  2;\n");
  const std::string out =
      renderHuman(source, {error("S008", {4, 13}, "'(' was never closed")}, {.summary = false});
  EXPECT_EQ(out, "a.rcl:1:5: error[S008]: '(' was never closed\n"
                 "   1 | x = (1 +\n"
                 "     |     ^~~~\n");
}

TEST(HumanRenderer, ShowsAWindowOfAVeryLongLine) {
  const std::string padding(1'000'000, 'a');
  const SourceText source("big.rcl", "x = " + padding + " $ " + padding + ";\n");
  const std::string out = renderHuman(
      source, {error("L006", rangeOf(source, "$"), "illegal character '$'", "", Phase::Lexical)});
  EXPECT_LT(out.size(), 500u);
  EXPECT_EQ(out.substr(0, out.find('\n')), "big.rcl:1:1000006: error[L006]: illegal character '$'");
  const size_t lineStart = out.find("   1 | ") + 7;
  const std::string line = out.substr(lineStart, out.find('\n', lineStart) - lineStart);
  EXPECT_EQ(line.substr(0, 3), "...");
  EXPECT_EQ(line.substr(line.size() - 3), "...");
  EXPECT_LE(line.size(), 120u + 6u);
  const std::string caret = caretLine(out);
  const size_t caretAt = caret.find('^') - 7;
  ASSERT_LT(caretAt, line.size());
  EXPECT_EQ(line[caretAt], '$') << "the caret is under the range";
}

TEST(HumanRenderer, KeepsLongLinesThatFitWhole) {
  const std::string line = "say \"" + std::string(100, 'b') + "\" $;";
  const SourceText source("a.rcl", line + "\n");
  const std::string out = renderHuman(
      source, {error("L006", rangeOf(source, "$"), "illegal character '$'", "", Phase::Lexical)});
  EXPECT_NE(out.find("   1 | " + line + "\n"), std::string::npos);
}

TEST(HumanRenderer, NeverEchoesInvalidUtf8OrControlCharacters) {
  const SourceText source("a.rcl", "say \xFF\"x\x1b[2J\";\n");
  const std::string out =
      renderHuman(source, {error("L007", {4, 5}, "invalid UTF-8 byte 0xFF", "", Phase::Lexical)});
  EXPECT_EQ(out.find('\xFF'), std::string::npos);
  EXPECT_EQ(out.find('\x1b'), std::string::npos);
  EXPECT_NE(out.find("   1 | say \xEF\xBF\xBD\"x\xEF\xBF\xBD[2J\";\n"), std::string::npos) << out;
  EXPECT_EQ(caretLine(out), "     |     ^");
}

TEST(HumanRenderer, ColoursOnlyWhenAsked) {
  const SourceText source("a.rcl", "forward 1\nx = 1;\n");
  const std::vector<Diagnostic> diagnostics{
      error("S002", after(source, "forward 1"), "missing ';'", "add ';'"),
      warning("M101", rangeOf(source, "x"), "variable 'x' is never used")};
  const std::string plain = renderHuman(source, diagnostics);
  EXPECT_EQ(plain.find('\x1b'), std::string::npos);
  const std::string coloured = renderHuman(source, diagnostics, {.color = true});
  EXPECT_NE(coloured.find("\x1b[1;31merror[S002]:\x1b[0m"), std::string::npos);
  EXPECT_NE(coloured.find("\x1b[1;35mwarning[M101]:\x1b[0m"), std::string::npos);
  EXPECT_NE(coloured.find("\x1b[1;32m^\x1b[0m"), std::string::npos);
  EXPECT_NE(coloured.find("\x1b[1;36mhint:\x1b[0m add ';'"), std::string::npos);
}

TEST(HumanRenderer, SummarisesCounts) {
  EXPECT_EQ(renderHumanSummary({2, 1, 0}), "2 errors, 1 warning generated.\n");
  EXPECT_EQ(renderHumanSummary({1, 0, 3}), "1 error generated.\n");
  EXPECT_EQ(renderHumanSummary({0, 2, 0}), "2 warnings generated.\n");
  EXPECT_EQ(renderHumanSummary({0, 0, 5}), "");
  const SourceText source("a.rcl", "slam;\n");
  EXPECT_EQ(renderHuman(source, {}), "");
}

TEST(HumanRenderer, SaysHowManyWereOmitted) {
  const SourceText source("a.rcl", "$$\n");
  const std::vector<Diagnostic> kept{
      error("L006", {0, 1}, "illegal character '$'", "", Phase::Lexical)};
  const std::string out = renderHuman(FileDiagnostics{source, kept, {41, 0, 0}});
  EXPECT_EQ(out, "a.rcl:1:1: error[L006]: illegal character '$'\n"
                 "   1 | $$\n"
                 "     | ^\n"
                 "a.rcl: info[S099]: too many errors: 41 more not shown\n"
                 "42 errors generated.\n");
}

TEST(HumanRenderer, RendersSeveralFilesWithOneSummary) {
  const SourceText a("a.rcl", "forward 1\n");
  const SourceText b("b.rcl", "x = 1;\n");
  const std::vector<Diagnostic> da{error("S002", after(a, "forward 1"), "missing ';'")};
  const std::vector<Diagnostic> db{warning("M101", rangeOf(b, "x"), "variable 'x' is never used")};
  const std::string out = renderHumanFiles({{a, da}, {b, db}});
  EXPECT_LT(out.find("a.rcl:1:10"), out.find("b.rcl:1:1"));
  const std::string summary = "\n1 error, 1 warning generated.\n";
  ASSERT_GT(out.size(), summary.size());
  EXPECT_EQ(out.substr(out.size() - summary.size()), summary);
  EXPECT_EQ(out.find("generated"), out.rfind("generated"));
}

} // namespace
} // namespace rcl
