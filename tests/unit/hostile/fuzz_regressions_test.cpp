// Inputs the fuzzers (tests/fuzz) found, each with the fix it led to. Their bytes are also in
// the compiler corpus (tests/fuzz/corpus/compile/regression_*), so the fuzzers start from them.
#include "cfg/cfg.h"
#include "hostile_texts.h"
#include "parser/parser.h"
#include "pipeline/compilation.h"

#include <gtest/gtest.h>
#include <string>

namespace rcl::hostile {
namespace {

// rcl-fuzz-compile: when the first statement was unparseable and a ';' ended it on the same
// line, panic mode popped the grammar's start symbol: the parse ended there with no tree and
// the rest of the file unread, so the semantic errors below it were never reported.
TEST(FuzzRegressions, BadFirstStatementKeepsTheTreeAndTheRestOfTheFile) {
  for (const std::string first : {
           "2;",
           "2;;",
           "(forward) 1 turnleft 90;",
           ";;;",
       }) {
    SCOPED_TRACE(first);
    const Compilation c(SourceText("f.rcl", first + "\nforward \"a\";\nx = y;\n"));
    ASSERT_NE(c.program(), nullptr);
    EXPECT_EQ(c.program()->kind, NodeKind::Program);
    EXPECT_EQ(codesOf(c), "S001 M003 M001");
  }
}

TEST(FuzzRegressions, SyntaxErrorsPastTheParserCapAreCountedNotKept) {
  std::string text;
  for (int i = 0; i < 20000; ++i) {
    text += "x = = 1;\n";
  }
  const ParseResult parsed = parse(SourceText("f.rcl", text));
  EXPECT_EQ(parsed.diagnostics.size(), kMaxSyntaxDiagnostics);
  EXPECT_EQ(parsed.omittedErrors, 20000U - kMaxSyntaxDiagnostics);
  const Compilation c(SourceText("f.rcl", text));
  EXPECT_EQ(c.diagnostics().size(), DiagnosticCap::kDefaultLimit);
  EXPECT_EQ(c.omitted().errors, 20000U - DiagnosticCap::kDefaultLimit);
}

// rcl-fuzz-compile: a for header built across a syntax error is shorter than "for ", and the
// DOT label took substr(4) of it: std::out_of_range, and `rclc cfg` aborted.
TEST(FuzzRegressions, CfgDotOfABrokenForHeader) {
  const std::string text("x = 1 2;\nfor 3 in\0\0\0\0\0\0\0 say 1;\n", 32);
  const Compilation c(SourceText("f.rcl", text));
  std::string dot;
  ASSERT_NO_THROW(dot = cfgToDot(c.cfg(), c.source()));
  EXPECT_NE(dot.find("for "), std::string::npos);
}

} // namespace
} // namespace rcl::hostile
