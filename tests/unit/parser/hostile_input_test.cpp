// Inputs meant to break a parser: deep nesting, huge programs, noise. None may crash, hang or
// take time out of proportion to their size.
#include <gtest/gtest.h>

#include "parse_helpers.h"
#include "programs/program_generator.h"

namespace rcl::testing {
namespace {

TEST(HostileInput, HundredThousandNestedParentheses) {
  std::string text = "x = " + std::string(100000, '(') + "1" + std::string(100000, ')') + ";\n";
  Parsed p(text);
  EXPECT_EQ(p.codes(), Codes{});
  // dumpTree walks with an explicit stack too.
  EXPECT_FALSE(p.dump().empty());
}

TEST(HostileInput, HundredThousandUnclosedParentheses) {
  Parsed p("x = " + std::string(100000, '(') + "\nsay 1;\n");
  EXPECT_FALSE(p.codes().empty());
}

TEST(HostileInput, DeeplyNestedBlocks) {
  std::string text;
  for (int depth = 0; depth < 2000; ++depth) {
    text += std::string(static_cast<size_t>(depth), ' ') + "if x:\n";
  }
  text += std::string(2000, ' ') + "say 1;\n";
  Parsed p("x = True;\n" + text);
  EXPECT_EQ(p.codes(), Codes{});
}

TEST(HostileInput, TenThousandNestedNots) {
  std::string text = "x = ";
  for (int i = 0; i < 10000; ++i) {
    text += "not ";
  }
  Parsed p(text + "True;\n");
  EXPECT_EQ(p.codes(), Codes{});
}

TEST(HostileInput, EveryPrefixOfAProgramParsesWithoutCrashing) {
  const std::string program = generateProgram(60, 7);
  for (size_t n = 0; n <= program.size(); n += 3) {
    Parsed p(program.substr(0, n));
    ASSERT_NE(p.result.tree.root(), nullptr) << n;
    for (const Diagnostic& d : p.result.diagnostics) {
      ASSERT_LE(d.range.begin, d.range.end);
      ASSERT_LE(d.range.end, p.source.size());
    }
  }
}

TEST(HostileInput, GeneratedProgramsParseClean) {
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    Parsed p(generateProgram(300, seed));
    EXPECT_EQ(p.codes(), Codes{}) << "seed " << seed;
  }
}

TEST(HostileInput, ManyErrorsStayLinear) {
  std::string text;
  for (int i = 0; i < 50000; ++i) {
    text += "x = = 1;\n";
  }
  Parsed p(text);
  // One error per line: the first kMaxSyntaxDiagnostics are kept, the rest counted.
  EXPECT_EQ(p.result.diagnostics.size(), kMaxSyntaxDiagnostics);
  EXPECT_EQ(p.result.omittedErrors, 50000U - kMaxSyntaxDiagnostics);
}

} // namespace
} // namespace rcl::testing
