// Semantic analysis through the whole pipeline: each rule, both ways, and the path-sensitive
// cases. (tests/golden/semantic holds one file per rule with its exact JSON as well.)
#include "checked.h"
#include "pipeline/compilation.h"
#include "programs/program_generator.h"

#include <gtest/gtest.h>

namespace rcl {
namespace {

using test::Checked;
using test::Codes;

TEST(Semantics, PaperTableTwoSemanticRows) {
  // Each gives exactly one diagnostic, an error of phase semantic on its line.
  for (const auto& [text, code] :
       std::vector<std::pair<std::string, std::string>>{{"x = y + 1;\n", "M001"},
                                                        {"x = (5,2,1); grasp x;\n", "M003"},
                                                        {"A = (1, 2, 90); goto A;\n", "M005"}}) {
    Checked k(text);
    ASSERT_EQ(k.codes(), Codes{"1:" + code}) << text;
    EXPECT_EQ(k.first().phase, Phase::Semantic);
    EXPECT_EQ(k.first().severity, Severity::Error);
  }
}

TEST(Semantics, DefiniteAssignmentIsPathSensitive) {
  EXPECT_EQ(Checked("o = get_objects;\nif \"a\" in o:\n    t = 1;\nsay t;\n").codes(),
            Codes{"4:M002"});
  EXPECT_EQ(
      Checked("o = get_objects;\nif \"a\" in o:\n    t = 1;\nelse:\n    t = 2;\nsay t;\n").codes(),
      Codes{});
  // A loop body may run zero times.
  EXPECT_EQ(Checked("for o in [1]:\n    t = o;\nsay t;\n").codes(), Codes{"3:M002"});
  EXPECT_EQ(Checked("n = 0;\nwhile n < 2:\n    n = n + 1;\n    t = n;\nsay t;\n").codes(),
            Codes{"5:M002"});
  // ... but inside the loop a value from the previous pass counts only if set before the loop.
  EXPECT_EQ(Checked("n = 0;\nwhile n < 2:\n    say t;\n    t = n;\n    n = n + 1;\n").codes(),
            Codes{"3:M002"});
  // Used before its only assignment.
  Checked late("say x;\nx = 1;\n");
  ASSERT_EQ(late.codes(), Codes{"1:M002"});
  EXPECT_NE(late.first().message.find("before it is assigned"), std::string::npos);
}

TEST(Semantics, MaybeUndefinedPointsAtTheAssignment) {
  Checked k("o = get_objects;\nif \"a\" in o:\n    t = 1;\nsay t;\n");
  ASSERT_EQ(k.c.diagnostics().size(), 1U);
  ASSERT_EQ(k.first().related.size(), 1U);
  EXPECT_EQ(k.c.source().lineColumn(k.first().related[0].range.begin).line, 3U);
}

TEST(Semantics, UndeclaredIsReportedAtEveryUseWithDidYouMean) {
  Checked k("count = 1;\nsay cuont;\nsay cuont + 1;\n");
  EXPECT_EQ(k.codes(), (Codes{"2:M001", "3:M001"}));
  EXPECT_EQ(k.first().message, "undeclared variable 'cuont'; did you mean 'count'?");
  ASSERT_EQ(k.first().fixes.size(), 1U);
  EXPECT_EQ(k.first().fixes[0].newText, "count");
}

TEST(Semantics, SlamInOneBranchOnly) {
  Checked k("a = query_user;\nif a == \"y\":\n    slam;\ngoto 1, 2, 0;\ngoto 3, 4, 0;\n");
  ASSERT_EQ(k.codes(), Codes{"4:M005"});
  EXPECT_EQ(k.first().message,
            "'slam' may not have run on every path to this goto: it does not run when the "
            "condition of the 'if' on line 2 is false");
  EXPECT_EQ(Checked("a = query_user;\nif a == \"y\":\n    slam;\nelse:\n    slam;\ngoto 1, 2, 0;\n")
                .codes(),
            Codes{});
  // In a loop that may run zero times.
  Checked loop("for i in [1]:\n    slam;\napproach \"t\";\n");
  ASSERT_EQ(loop.codes(), (Codes{"1:M101", "3:M005"}));
  EXPECT_NE(loop.c.diagnostics()[1].message.find("'for' loop on line 1 runs zero times"),
            std::string::npos);
}

TEST(Semantics, MissingSlamOffersToInsertIt) {
  Checked k("say 1;\n    \ngoto 1, 2, 0;\n");
  ASSERT_EQ(k.codes(), Codes{"3:M005"});
  ASSERT_EQ(k.first().fixes.size(), 1U);
  EXPECT_EQ(k.first().fixes[0].newText, "slam;\n");
}

TEST(Semantics, PlaceNeedsAGraspOnEveryPath) {
  EXPECT_EQ(Checked("place \"t\";\n").codes(), Codes{"1:M005"});
  EXPECT_EQ(Checked("grasp \"c\";\nplace \"t\";\n").codes(), Codes{});
  // Order only: a second place is the runtime verifier's business.
  EXPECT_EQ(Checked("grasp \"c\";\nplace \"t\";\nplace \"t\";\n").codes(), Codes{});
}

TEST(Semantics, ConstantPropagationCatchesRanges) {
  Checked k("x = 0.9;\nset_grip x;\n");
  ASSERT_EQ(k.codes(), Codes{"2:M004"});
  EXPECT_EQ(k.first().message,
            "set_grip needs 0 <= width <= 0.8 metres, got 0.9 (the value of 'x')");
  EXPECT_EQ(Checked("set_grip query_user;\n").codes(), Codes{"1:M003"}); // a string, not a range
  EXPECT_EQ(Checked("w = 0.2 + 0.3;\nset_grip w * 2;\n").codes(), Codes{"2:M004"});
  // A value that differs by path is not a constant.
  EXPECT_EQ(
      Checked("a = query_user;\nw = 0.1;\nif a == \"x\":\n    w = 0.9;\nset_grip w;\n").codes(),
      Codes{});
  // Reassigned in a loop: not constant at the loop head.
  EXPECT_EQ(Checked("w = 0.9;\nfor i in [1]:\n    w = 0.1;\n    say i;\nset_grip w;\n").codes(),
            Codes{});
  // A literal out of range can be clamped by a quick fix.
  Checked literal("set_grip 1.5;\n");
  ASSERT_EQ(literal.first().fixes.size(), 1U);
  EXPECT_EQ(literal.first().fixes[0].newText, "0.8");
}

TEST(Semantics, RangeErrorInALoopBodyGetsItsOwnFix) {
  // Regression: the loop's quiet first pass attached the clamp fix to whatever diagnostic came
  // last, and with none yet wrote past an empty list (rclc check crashed on this program).
  Checked alone("x = True;\nwhile x:\n    set_grip 2;\n");
  ASSERT_EQ(alone.codes(), Codes{"3:M004"});
  ASSERT_EQ(alone.first().fixes.size(), 1U);
  EXPECT_EQ(alone.first().fixes[0].newText, "0.8");
  Checked after("forward -1;\nx = True;\nwhile x:\n    set_grip 2;\n");
  ASSERT_EQ(after.codes(), (Codes{"1:M004", "4:M004"}));
  // -1 crosses an exclusive bound: nothing to clamp to, but the other direction is backward.
  ASSERT_EQ(after.first().fixes.size(), 1U);
  EXPECT_EQ(after.first().fixes[0].newText, "backward 1");
  ASSERT_EQ(after.c.diagnostics()[1].fixes.size(), 1U);
}

TEST(Semantics, PoseArguments) {
  EXPECT_EQ(Checked("slam;\np = get_position(\"cup\");\ngoto p;\nset_end p;\n").codes(), Codes{});
  EXPECT_EQ(Checked("slam;\ngoto (1, 2);\n").codes(), Codes{"2:M003"});
  EXPECT_EQ(Checked("slam;\ngoto (1, 2, 999);\n").codes(), Codes{"2:M004"});
  EXPECT_EQ(Checked("slam;\nfor s in [(1, 2, 0), (3, 4, 5)]:\n    goto s;\n").codes(), Codes{});
}

TEST(Semantics, OperatorsAndDivision) {
  EXPECT_EQ(Checked("a = \"x\" + 1;\nsay a;\n").codes(), Codes{"1:M006"});
  EXPECT_EQ(Checked("a = \"x\" + \"y\";\nsay a;\n").codes(), Codes{});
  EXPECT_EQ(Checked("z = 0;\na = 3 / z;\nsay a;\n").codes(), Codes{"2:M008"});
  EXPECT_EQ(Checked("a = 3 % (1 - 1);\nsay a;\n").codes(), Codes{"1:M008"});
}

TEST(Semantics, ConstantsFoldAsTheGeneratedPythonComputes) {
  // Python's float remainder: 1e20 % 3 is 1.0 (x - y * floor(x / y) gave 0, out of range).
  EXPECT_EQ(Checked("x = 100000000000000000000 % 3;\nforward x;\n").codes(), Codes{});
  EXPECT_EQ(Checked("x = 100000000000000000000 % 4;\nforward x;\n").codes(), Codes{"2:M004"});
  // A fractional index truncates toward zero, as the generated a[int(i)] does.
  EXPECT_EQ(Checked("p = (1, 2, 3);\nforward p[2.9];\n").codes(), Codes{});
  EXPECT_EQ(Checked("p = (1, -2, 3);\nforward p[1.5];\n").codes(), Codes{"2:M004"});
  EXPECT_EQ(Checked("p = (1, -2, 3);\nforward p[-1.5];\n").codes(), Codes{}); // p[-1]
  EXPECT_EQ(Checked("p = (1, 2, 3);\nforward p[3.5];\n").codes(), Codes{"2:M006"});
  // A constant string is indexed by code point: "é" is one element.
  EXPECT_EQ(Checked("s = \"h\u00e9\";\nsay s[1];\n").codes(), Codes{});
  EXPECT_EQ(Checked("s = \"h\u00e9\";\nsay s[2];\n").codes(), Codes{"2:M006"});
}

TEST(Semantics, UnknownNeverCausesAFurtherError) {
  // q is undeclared: one error, not a second one for the argument type or the operator.
  EXPECT_EQ(Checked("forward q + 1;\n").codes(), Codes{"1:M001"});
  EXPECT_EQ(Checked("x = \"a\" + 1;\nforward x;\n").codes(), Codes{"1:M006"});
}

TEST(Semantics, StatementsWithEarlierErrorsAreSkippedButDefine) {
  EXPECT_EQ(Checked("x = 1 +;\nforward x;\n").codes(), Codes{"1:S004"});
  EXPECT_EQ(Checked("goto 1, 2;\n").codes(), Codes{"1:S014"}); // no second report of slam
  EXPECT_EQ(Checked("1x = 5;\nsay 1x;\n").codes(), (Codes{"1:L001", "2:L001"}));
}

TEST(Semantics, BreakAndContinueOutsideALoop) {
  EXPECT_EQ(Checked("break;\n").codes(), Codes{"1:M007"});
  EXPECT_EQ(Checked("if True:\n    continue;\n").codes(), Codes{"2:M007"});
  EXPECT_EQ(Checked("while True:\n    break;\n").codes(), Codes{});
}

TEST(Semantics, Warnings) {
  Checked k("x = 1;\nwhile True:\n    say 1;\nsay 2;\n");
  EXPECT_EQ(k.codes(), (Codes{"1:M101", "2:M103", "4:M102"}));
  EXPECT_TRUE(k.first().unnecessary);
  EXPECT_EQ(k.first().severity, Severity::Warning);
  EXPECT_FALSE(k.c.hasErrors());
  EXPECT_EQ(Checked("Forward = 1;\nsay Forward;\n").codes(), Codes{"1:M104"});
  // Warnings can be turned off.
  CompileOptions quiet;
  quiet.warnings = false;
  EXPECT_TRUE(Compilation(SourceText("t.rcl", "x = 1;\n"), quiet).diagnostics().empty());
}

TEST(Semantics, TypesForTheEditor) {
  Checked k("p = get_position(\"cup\");\no = get_objects;\nn = p[0] + 1;\nsay o; say n;\n");
  ASSERT_EQ(k.codes(), Codes{});
  const auto& vars = k.c.semantics().variables;
  ASSERT_EQ(vars.size(), 3U);
  EXPECT_EQ(vars[0].type.describe(), "a position");
  EXPECT_EQ(vars[1].type.describe(), "a list of strings");
  EXPECT_EQ(vars[2].type.describe(), "a number");
  EXPECT_EQ(vars[2].uses.size(), 1U);
}

TEST(Semantics, DeepNestingIsReportedNotCrashed) {
  std::string text = "x = True;\n";
  for (int depth = 0; depth < 300; ++depth) {
    text += std::string(static_cast<size_t>(depth), ' ') + "while x:\n";
  }
  text += std::string(300, ' ') + "say 1;\n";
  Checked k(text);
  ASSERT_FALSE(k.codes().empty());
  EXPECT_EQ(k.codes().back().substr(k.codes().back().find(':') + 1), "M009");
}

TEST(Semantics, DeepExpressionsDoNotOverflow) {
  std::string e = "1";
  for (int i = 0; i < 100000; ++i) {
    e = "-" + e;
  }
  Checked k("forward " + e + ";\n");
  EXPECT_EQ(k.codes(), Codes{});
}

TEST(Semantics, GeneratedProgramsCheckClean) {
  for (uint32_t seed = 1; seed <= 10; ++seed) {
    Checked k(testing::generateProgram(400, seed));
    EXPECT_EQ(k.codes(), Codes{}) << "seed " << seed;
  }
}

} // namespace
} // namespace rcl
