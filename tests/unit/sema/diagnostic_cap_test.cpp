// The analyser keeps at most kMaxSemanticDiagnostics and counts the rest (analyzer.h), and the
// count reaches every consumer through Compilation::omitted(). The million-error file is in
// tests/unit/hostile; these are the exact rules on a few thousand.
#include "diagnostics/render.h"
#include "pipeline/compilation.h"

#include <gtest/gtest.h>
#include <string>

namespace rcl {
namespace {

std::string repeat(const std::string& line, size_t times) {
  std::string text;
  text.reserve(line.size() * times);
  for (size_t i = 0; i < times; ++i) {
    text += line;
  }
  return text;
}

constexpr size_t kErrors = kMaxSemanticDiagnostics + 2000;

TEST(SemanticCap, KeepsTheFirstAndCountsTheRest) {
  const Compilation c(SourceText("t.rcl", repeat("forward \"a\";\n", kErrors)));
  ASSERT_EQ(c.semantics().diagnostics.size(), kMaxSemanticDiagnostics);
  EXPECT_EQ(c.semantics().omitted, (DiagnosticCounts{2000, 0, 0}));
  // The earliest are kept: the last one kept is on line kMaxSemanticDiagnostics.
  EXPECT_EQ(c.source().lineColumn(c.semantics().diagnostics.back().range.begin).line,
            kMaxSemanticDiagnostics);
  ASSERT_EQ(c.diagnostics().size(), DiagnosticCap::kDefaultLimit);
  EXPECT_EQ(c.omitted(), (DiagnosticCounts{kErrors - DiagnosticCap::kDefaultLimit, 0, 0}));
  EXPECT_TRUE(c.hasErrors());
}

TEST(SemanticCap, EveryRendererCountsWhatTheAnalyserDropped) {
  const Compilation c(SourceText("t.rcl", repeat("forward \"a\";\n", kErrors)));
  const FileDiagnostics file{c.source(), c.diagnostics(), c.omitted()};
  const std::string more = std::to_string(kErrors - DiagnosticCap::kDefaultLimit);
  const std::string human = renderHuman(file);
  EXPECT_NE(human.find("t.rcl: info[S099]: too many errors: " + more + " more not shown"),
            std::string::npos);
  EXPECT_NE(human.find(std::to_string(kErrors) + " errors generated."), std::string::npos);
  EXPECT_NE(renderJson(file, -1).find("\"omitted\":" + more), std::string::npos);
  const std::string llm = renderLlmFeedback(file);
  EXPECT_EQ(llm.rfind("Your RCL program has " + std::to_string(kErrors) + " errors.", 0), 0U);
  EXPECT_NE(llm.find("...and " + std::to_string(kErrors - 20) + " more errors."),
            std::string::npos);
}

TEST(SemanticCap, WarningsReportedFirstNeverPushOutErrors) {
  // Each loop gives an unreachable-statement warning before the errors at the end are found.
  const Compilation c(SourceText(
      "t.rcl", "x = True;\n" +
                   repeat("while x:\n    break;\n    say 1;\n", kMaxSemanticDiagnostics) +
                   repeat("forward \"a\";\n", 5)));
  EXPECT_EQ(c.semantics().omitted, (DiagnosticCounts{0, 5, 0}));
  size_t errors = 0;
  for (const Diagnostic& d : c.diagnostics()) {
    errors += d.severity == Severity::Error ? 1 : 0;
  }
  EXPECT_EQ(errors, 5U);
  EXPECT_EQ(c.omitted(), (DiagnosticCounts{0, kMaxSemanticDiagnostics + 5 - 1000, 0}));
}

TEST(SemanticCap, WithoutWarningsNoneAreCounted) {
  CompileOptions options;
  options.warnings = false;
  const Compilation c(
      SourceText("t.rcl", "x = True;\n" + repeat("while x:\n    break;\n    say 1;\n",
                                                 kMaxSemanticDiagnostics + 10)),
      options);
  EXPECT_TRUE(c.diagnostics().empty());
  EXPECT_EQ(c.omitted(), DiagnosticCounts{});
}

} // namespace
} // namespace rcl
