// The parser on wrong programs: the right message in the right place, one per mistake, and
// everything after the mistake still checked.
#include <gtest/gtest.h>

#include "parse_helpers.h"

namespace rcl::testing {
namespace {

// Table II of the VeBot paper, syntactic rows: exactly one error, of the right phase and line.
TEST(Recovery, PaperTableTwoSyntacticRows) {
  {
    Parsed p("x = 1;\nforward 10, 5;\n");
    ASSERT_EQ(p.codes(), Codes{"2:S014"});
    EXPECT_EQ(p.only().phase, Phase::Syntactic);
    EXPECT_EQ(p.only().message, "forward takes 1 argument (distance), got 2");
    EXPECT_EQ(p.fragment(p.only()), "forward 10, 5");
  }
  {
    Parsed p("x = 1;\nif (x > 0)\n    forward 1;\n");
    ASSERT_EQ(p.codes(), Codes{"2:S003"});
    EXPECT_EQ(p.only().phase, Phase::Syntactic);
    EXPECT_EQ(p.at(p.only()).column, 11U); // right after the condition
    ASSERT_EQ(p.only().fixes.size(), 1U);
    EXPECT_EQ(p.only().fixes[0].newText, ":");
  }
  {
    Parsed p("x = 10\nforward x;\n");
    ASSERT_EQ(p.codes(), Codes{"1:S002"});
    EXPECT_EQ(p.at(p.only()).column, 7U); // at the end of the statement, not on line 2
    EXPECT_EQ(p.only().fixes[0].newText, ";");
  }
}

TEST(Recovery, MissingSemicolonBeforeAnotherStatementOnTheLine) {
  Parsed p("forward 1 turnleft 90;\n");
  ASSERT_EQ(p.codes(), Codes{"1:S002"});
  EXPECT_EQ(p.at(p.only()).column, 10U);
  EXPECT_EQ(p.result.tree.root()->children.size(), 2U);
}

TEST(Recovery, MissingSemicolonAtEndOfFileWithoutNewline) {
  Parsed p("say 1");
  ASSERT_EQ(p.codes(), Codes{"1:S002"});
  EXPECT_EQ(p.at(p.only()).column, 6U);
}

TEST(Recovery, BrokenHeaderStillOpensItsBlock) {
  // The body must be parsed as the body: no "unexpected indent", and its own error is found.
  Parsed p("if x > :\n    forward 1;\n    graps \"cup\";\nsay 2;\n");
  EXPECT_EQ(p.codes(), (Codes{"1:S004", "3:S005"}));
  Parsed q("while x <\n    forward 1;\n");
  EXPECT_EQ(q.codes(), Codes{"1:S004"});
  Parsed r("for 1 in x:\n    forward 1;\n");
  EXPECT_EQ(r.codes(), Codes{"1:S001"});
}

TEST(Recovery, UnknownCommandWithDidYouMean) {
  Parsed p("graps \"bottle\";\n");
  ASSERT_EQ(p.codes(), Codes{"1:S005"});
  EXPECT_EQ(p.only().message, "unknown command 'graps'; did you mean 'grasp'?");
  ASSERT_EQ(p.only().fixes.size(), 1U);
  EXPECT_EQ(p.only().fixes[0].newText, "grasp");
  EXPECT_EQ(p.fragment(p.only()), "graps");

  Parsed q("navigate_to(3, 2, 0);\n");
  ASSERT_EQ(q.codes(), Codes{"1:S005"});
  EXPECT_EQ(q.only().message, "unknown command 'navigate_to'; did you mean 'goto'?");

  Parsed r("dance 3;\n");
  ASSERT_EQ(r.codes(), Codes{"1:S005"});
  EXPECT_EQ(r.only().message, "unknown command 'dance'");
}

TEST(Recovery, CallsOfFunctionsRclLacks) {
  Parsed p("n = len(objs);\n");
  ASSERT_EQ(p.codes(), Codes{"1:S006"});
  EXPECT_EQ(p.only().message, "RCL has no function 'len'");
  EXPECT_EQ(p.fragment(p.only()), "len");
  Parsed q("print(\"hi\");\n");
  ASSERT_EQ(q.codes(), Codes{"1:S005"});
  EXPECT_EQ(q.only().message, "unknown command 'print'; did you mean 'say'?");
  Parsed r("objs = get_object_list();\n");
  ASSERT_EQ(r.codes(), Codes{"1:S006"});
  EXPECT_EQ(r.only().message, "unknown function 'get_object_list'; did you mean 'get_objects'?");
}

TEST(Recovery, AssignmentToAKeyword) {
  Parsed p("forward = 1;\n");
  ASSERT_EQ(p.codes(), Codes{"1:S007"});
  EXPECT_EQ(p.only().message, "cannot assign to 'forward': it is the name of a command");
  Parsed q("if = 3;\n");
  ASSERT_EQ(q.codes(), Codes{"1:S007"});
  EXPECT_EQ(q.only().message, "cannot assign to 'if': it is a keyword");
}

TEST(Recovery, ArgumentCounts) {
  Parsed p("slam;\ngoto 1, 4;\n");
  ASSERT_EQ(p.codes(), Codes{"2:S014"});
  EXPECT_EQ(p.only().message, "goto takes 3 arguments (x, y, yaw) or one position, got 2");
  EXPECT_EQ(p.fragment(p.only()), "goto 1, 4");
  EXPECT_EQ(p.at(p.only()).column, 1U);

  Parsed q("goto 1, 2, 3, 4;\n");
  ASSERT_EQ(q.codes(), Codes{"1:S014"});
  EXPECT_EQ(q.only().message, "goto takes 3 arguments (x, y, yaw) or one position, got 4");
  Parsed r("slam 5;\n");
  ASSERT_EQ(r.codes(), Codes{"1:S014"});
  EXPECT_EQ(r.only().message, "slam takes no arguments, got 1");
  Parsed s("forward;\n");
  ASSERT_EQ(s.codes(), Codes{"1:S014"});
  EXPECT_EQ(s.only().message, "forward takes 1 argument (distance), got 0");
  // forward(10, 5) passes one tuple: a semantic matter, not a syntax error.
  Parsed t("forward(10, 5);\n");
  EXPECT_EQ(t.codes(), Codes{});
  Parsed u("p = get_position();\n");
  ASSERT_EQ(u.codes(), Codes{"1:S014"});
  EXPECT_EQ(u.only().message, "get_position takes 1 argument (object), got 0");
  Parsed v("o = get_objects(\"x\");\n");
  ASSERT_EQ(v.codes(), Codes{"1:S014"});
  EXPECT_EQ(v.only().message, "get_objects takes no arguments, got 1");
}

TEST(Recovery, UnbalancedBrackets) {
  Parsed p("x = (1 + 2;\nforward 1;\n");
  ASSERT_EQ(p.codes(), Codes{"1:S008"});
  EXPECT_EQ(p.at(p.only()).column, 5U); // at the '(' that was never closed
  Parsed q("x = 1 + 2);\n");
  EXPECT_EQ(q.codes(), Codes{"1:S009"});
  Parsed r("x = [1, 2);\n");
  EXPECT_EQ(r.codes(), Codes{"1:S010"});
  Parsed s("x = (1,\n     2\nforward 1;\n");
  EXPECT_EQ(s.codes(), Codes{"1:S008"});
  EXPECT_EQ(s.result.tree.root()->children.size(), 2U);
}

TEST(Recovery, EmptyBlockIsReportedOnItsHeader) {
  Parsed p("if x:\nsay 1;\n");
  ASSERT_EQ(p.codes(), Codes{"1:S011"});
  EXPECT_EQ(p.fragment(p.only()), "if x:");
  Parsed q("while True:\n");
  EXPECT_EQ(q.codes(), Codes{"1:S011"});
  Parsed r("for i in l:\n# only a comment\nsay 1;\n");
  EXPECT_EQ(r.codes(), Codes{"1:S011"});
}

TEST(Recovery, UnexpectedIndentIsReportedOnceAndTheLinesChecked) {
  Parsed p("say 1;\n    say 2;\n    graps 3;\nsay 4;\n");
  EXPECT_EQ(p.codes(), (Codes{"2:S012", "3:S005"}));
}

TEST(Recovery, ElseWithoutIf) {
  Parsed p("say 1;\nelse:\n    say 2;\n");
  EXPECT_EQ(p.codes(), Codes{"2:S013"});
}

TEST(Recovery, EveryErrorOfAProgramInOnePass) {
  Parsed p(R"(slam;
goto 1, 4;
x = 10
graps "bottle";
if x > 5
    forward 1, 2;
n = len(x);
say "done";
)");
  EXPECT_EQ(p.codes(), (Codes{"2:S014", "3:S002", "4:S005", "5:S003", "6:S014", "7:S006"}));
}

TEST(Recovery, NoCascadeAfterAGarbledLine) {
  // The second '=', the unmatched ')' and the '(' never closed: three mistakes, three reports.
  Parsed p("x = = = 3 ) ( ;\nsay 1;\n");
  EXPECT_EQ(p.codes(), (Codes{"1:S004", "1:S009", "1:S008"}));
  Parsed q("x = 1 2 3 4;\nsay 1;\n");
  EXPECT_EQ(q.codes(), Codes{"1:S001"});
}

TEST(Recovery, StatementsWithErrorsAreFlagged) {
  Parsed p("x = 5 +;\ny = 2;\n");
  const Node* root = p.result.tree.root();
  ASSERT_EQ(root->children.size(), 2U);
  EXPECT_TRUE(root->children[0]->hasError());
  EXPECT_FALSE(root->children[1]->hasError());
  EXPECT_EQ(root->children[0]->kind, NodeKind::Assign);
}

TEST(Recovery, PerceptionCallAsAStatement) {
  Parsed p("get_objects;\n");
  ASSERT_EQ(p.codes(), Codes{"1:S001"});
  EXPECT_EQ(p.only().message, "'get_objects' gives a value but does nothing with it");
}

TEST(Recovery, CompareWithSingleEquals) {
  Parsed p("if x = 3:\n    say 1;\n");
  ASSERT_EQ(p.codes(), Codes{"1:S001"});
  ASSERT_FALSE(p.only().fixes.empty());
  EXPECT_EQ(p.only().fixes[0].newText, "==");
}

} // namespace
} // namespace rcl::testing
