// What the analysis says to an LLM (issue 14): the rules pinned in spec section 6 on 2026-12-19,
// prerequisite messages that name the path really lacking the command, hints and fix-its that
// are right, warnings that are true. Each fix-it is applied and the program checked again: a
// fix-it must fix.
#include "checked.h"
#include "pipeline/compilation.h"

#include <algorithm>
#include <gtest/gtest.h>

namespace rcl {
namespace {

using test::Checked;
using test::Codes;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// --- spec section 6, pinned 2026-12-19 ---------------------------------------------------------

TEST(LlmFeedback, WhileTrueRunsItsBodyAtLeastOnce) {
  // After `while True:` only a break leads on: what runs before every break has run.
  EXPECT_EQ(
      Checked("while True:\n    slam;\n    x = 1;\n    break;\ngoto 1, 2, 0;\nsay x;\n").codes(),
      Codes{});
  // A break before the assignment: x may be undefined, and slam may not have run.
  Checked early(
      "while True:\n    if query_user == \"stop\":\n        break;\n    slam;\n    x = 1;\n"
      "goto 1, 2, 0;\nsay x;\n");
  EXPECT_EQ(early.codes(), (Codes{"6:M005", "7:M002"}));
  // The path that lacks slam is the break, not "zero runs": while True never runs zero times.
  EXPECT_EQ(early.at("6:M005").message,
            "'slam' may not have run on every path to this goto: it does not run when the "
            "'break' on line 3 leaves the loop");
  // No break: the code after never runs.
  EXPECT_EQ(Checked("while True:\n    slam;\ngoto 1, 2, 0;\n").codes(),
            (Codes{"1:M103", "3:M102"}));
}

TEST(LlmFeedback, ForOverANumberIsATypeErrorOnTheForLine) {
  Checked k("for i in 5:\n    forward i;\n");
  // One error, on the for line; no "unused" for i, no cascade from its uses in the body.
  ASSERT_EQ(k.codes(), Codes{"1:M006"});
  EXPECT_EQ(k.at("1:M006").phase, Phase::Semantic);
  EXPECT_EQ(k.at("1:M006").message, "'for' loops over a list, a string or a tuple, got a number");
  // The hint counts with a while loop: no range() (RCL has none).
  EXPECT_TRUE(contains(k.at("1:M006").hint, "'while i < 5:'")) << k.at("1:M006").hint;
  EXPECT_EQ(Checked("for b in True:\n    say b;\n").codes(), Codes{"1:M006"});
  EXPECT_EQ(Checked("for c in \"abc\":\n    say c;\n").codes(), Codes{});
}

TEST(LlmFeedback, CommandsInStatementsWithEarlierErrorsCountForPrerequisites) {
  // slam 1; is a syntax error (S014), but the slam in it still runs first.
  EXPECT_EQ(Checked("slam 1;\ngoto 1, 2, 0;\n").codes(), Codes{"1:S014"});
  EXPECT_EQ(Checked("grasp \"a\", \"b\";\nplace \"t\";\n").codes(), Codes{"1:S014"});
}

TEST(LlmFeedback, DivisionByAConstantZeroCoversRemainderAndPropagatedConstants) {
  EXPECT_EQ(Checked("n = 0;\nx = 10 % n;\ny = 3 / (n * 2);\nsay x; say y;\n").codes(),
            (Codes{"2:M008", "3:M008"}));
  EXPECT_EQ(Checked("n = 2 - 2.0;\nx = 1 / n;\nsay x;\n").codes(), Codes{"2:M008"});
  // A value that differs by path is no constant.
  EXPECT_EQ(Checked("n = 0;\nif query_user == \"y\":\n    n = 2;\nx = 1 / n;\nsay x;\n").codes(),
            Codes{});
}

TEST(LlmFeedback, MayBeUndefinedIsAnError) {
  Checked k("if query_user == \"y\":\n    d = 1;\nforward d;\n");
  ASSERT_EQ(k.codes(), Codes{"3:M002"});
  EXPECT_EQ(k.at("3:M002").severity, Severity::Error);
  // The hint's example has the variable's type.
  EXPECT_TRUE(contains(k.at("3:M002").hint, "'d = 0;'")) << k.at("3:M002").hint;
  Checked s("if query_user == \"y\":\n    t = \"cup\";\ngrasp t;\n");
  EXPECT_TRUE(contains(s.at("3:M002").hint, "'t = \"\";'")) << s.at("3:M002").hint;
}

// --- prerequisite messages name the path that lacks the command ---------------------------------

TEST(LlmFeedback, PrerequisiteMessageNamesTheElseBranch) {
  Checked k("x = query_user;\nif x == \"a\":\n    slam;\nelse:\n    say \"no\";\ngoto 1, 2, 0;\n");
  ASSERT_EQ(k.codes(), Codes{"6:M005"});
  EXPECT_EQ(k.at("6:M005").message,
            "'slam' may not have run on every path to this goto: it does not run in the 'else' "
            "branch on line 4");
  Checked elif (
      "x = query_user;\nif x == \"a\":\n    slam;\nelif x == \"b\":\n    say \"b\";\nelse:\n"
      "    slam;\ngoto 1, 2, 0;\n");
  EXPECT_TRUE(contains(elif.at("8:M005").message, "when the 'elif' branch on line 4 is taken"));
  Checked none("x = query_user;\nif x == \"a\":\n    slam;\nelif x == \"b\":\n    slam;\n"
               "goto 1, 2, 0;\n");
  EXPECT_TRUE(contains(none.at("6:M005").message,
                       "when none of the conditions of the 'if' on line 2 holds"));
}

TEST(LlmFeedback, PrerequisiteMessageNamesTheInnerPath) {
  // The outer else runs slam; the inner if's false condition is the path that lacks it.
  Checked k("x = query_user;\nif x == \"a\":\n    if x == \"b\":\n        slam;\nelse:\n    slam;\n"
            "goto 1, 2, 0;\n");
  EXPECT_TRUE(contains(k.at("7:M005").message, "when the condition of the 'if' on line 3 is false"))
      << k.at("7:M005").message;
}

TEST(LlmFeedback, NoZeroRunsWhenTheGraspComesLaterInTheSameIteration) {
  Checked k("objs = get_objects;\nfor o in objs:\n    place \"table\";\n    grasp o;\n");
  ASSERT_EQ(k.codes(), Codes{"3:M005"});
  const Diagnostic& d = k.at("3:M005");
  EXPECT_FALSE(contains(d.message, "zero times")) << d.message;
  EXPECT_EQ(d.message, "place needs 'grasp' to run first, but on the first run of the 'for' loop "
                       "on line 2 it has not run yet: it runs later in the loop");
  EXPECT_TRUE(contains(d.hint, "move the 'grasp' above this place"));
  // After the loop the path that lacks it is the loop's zero runs.
  Checked after("objs = get_objects;\nfor o in objs:\n    grasp o;\nplace \"table\";\n");
  EXPECT_TRUE(contains(after.at("4:M005").message, "'for' loop on line 2 runs zero times"));
}

// --- hints and fix-its ----------------------------------------------------------------------

TEST(LlmFeedback, RangeFixItsKeepTheMeaning) {
  struct Case {
    const char* text;
    const char* fixedText;
  };
  for (const Case& c : std::vector<Case>{
           {"set_grip 1.5;\n", "set_grip 0.8;\n"},                  // the limit
           {"turnleft 400;\n", "turnleft 40;\n"},                   // a full turn and 40
           {"slam;\ngoto 1, 2, 450;\n", "slam;\ngoto 1, 2, 90;\n"}, // the same heading
           {"slam;\ngoto (1, 2, -400);\n", "slam;\ngoto (1, 2, -40);\n"},
           {"forward -0.3;\n", "backward 0.3;\n"}, // the other direction
           {"turnright -90;\n", "turnleft 90;\n"},
           {"wait -2;\n", "wait 2;\n"},                          // the sign was the slip
           {"say 1;\nforward 0;\nsay 2;\n", "say 1;\nsay 2;\n"}, // does nothing
           {"if query_user == \"y\":\n    turnleft 0;\n", "if query_user == \"y\":\n    pass;\n"},
       }) {
    Checked k(c.text);
    ASSERT_EQ(k.c.diagnostics().size(), 1U) << c.text;
    const Diagnostic& d = k.c.diagnostics().front();
    EXPECT_EQ(d.code, "M004");
    EXPECT_EQ(k.fixed(d), c.fixedText) << c.text;
    EXPECT_EQ(Checked(k.fixed(d)).codes(), Codes{}) << k.fixed(d);
  }
}

TEST(LlmFeedback, RangeMessagesReadRight) {
  Checked zero("forward 0;\nturnleft 0;\n");
  // 0 is not negative; units in words; "an angle".
  EXPECT_EQ(zero.at("1:M004").message, "forward needs distance > 0 metres, got 0");
  EXPECT_FALSE(contains(zero.at("1:M004").hint, "negative"));
  EXPECT_EQ(zero.at("2:M004").hint,
            "turnleft 0 does nothing: remove it, or use an angle above 0 degrees");
  EXPECT_EQ(Checked("wait -1;\n").at("1:M004").message, "wait needs seconds >= 0, got -1");
}

TEST(LlmFeedback, TrueFalseAndNone) {
  Checked k("while true:\n    break;\n");
  ASSERT_EQ(k.codes(), Codes{"1:M001"});
  EXPECT_EQ(k.fixed(k.at("1:M001")), "while True:\n    break;\n");
  EXPECT_EQ(Checked(k.fixed(k.at("1:M001"))).codes(), Codes{});
  // No "e.g. 'None = 0;'": the hint names real values.
  Checked none("x = None;\nsay x;\n");
  EXPECT_FALSE(contains(none.at("1:M001").hint, "None ="));
  EXPECT_TRUE(none.at("1:M001").fixes.empty());
}

TEST(LlmFeedback, AnObjectNameWithoutQuotesIsQuoted) {
  Checked k("slam;\napproach table;\ngrasp cup;\n");
  EXPECT_EQ(k.codes(), (Codes{"2:M001", "3:M001"}));
  EXPECT_EQ(k.at("3:M001").hint, "write the name in quotes: 'grasp \"cup\";'");
  EXPECT_EQ(k.fixed(k.at("3:M001")), "slam;\napproach table;\ngrasp \"cup\";\n");
  // A similar variable is the better guess.
  Checked guess("cups = \"cup\";\ngrasp cup;\n");
  EXPECT_EQ(guess.at("2:M001").fixes.at(0).newText, "cups");
}

TEST(LlmFeedback, TextPlusANumberIsSaidInParts) {
  Checked k("n = 3;\nsay \"I see \" + n + \" cups\";\n");
  ASSERT_EQ(k.codes(), Codes{"2:M006"});
  EXPECT_EQ(k.fixed(k.at("2:M006")), "n = 3;\nsay \"I see \"; say n; say \" cups\";\n");
  EXPECT_EQ(Checked(k.fixed(k.at("2:M006"))).codes(), Codes{});
  // A parenthesised sum is one part.
  Checked sum("n = 3;\nsay \"total \" + (n + 1);\n");
  EXPECT_EQ(sum.fixed(sum.at("2:M006")), "n = 3;\nsay \"total \"; say (n + 1);\n");
  // Not in a say: no fix, and no string + list advice about numbers.
  Checked list("x = \"a\" + [1];\nsay x;\n");
  EXPECT_TRUE(list.at("1:M006").fixes.empty());
  EXPECT_FALSE(contains(list.at("1:M006").hint, "number"));
}

TEST(LlmFeedback, ComparisonHintsFitTheTypes) {
  Checked list("objs = get_objects;\nif objs > 0:\n    say 1;\n");
  EXPECT_EQ(list.at("2:M006").hint,
            "RCL has no len(); to test that a list is not empty write 'objs != []'");
  EXPECT_FALSE(contains(list.at("2:M006").hint, "compare strings"));
  Checked strings("d = \"a\" < \"b\";\nsay d;\n");
  EXPECT_TRUE(contains(strings.at("1:M006").hint, "'=='"));
}

TEST(LlmFeedback, ANumberInQuotesLosesThem) {
  Checked k("forward \"1.5\";\n");
  ASSERT_EQ(k.codes(), Codes{"1:M003"});
  EXPECT_EQ(k.fixed(k.at("1:M003")), "forward 1.5;\n");
  EXPECT_TRUE(Checked("forward \"far\";\n").at("1:M003").fixes.empty());
}

TEST(LlmFeedback, BreakOutsideALoopIsRemoved) {
  Checked k("say 1;\nbreak;\nsay 2;\n");
  EXPECT_EQ(k.fixed(k.at("2:M007")), "say 1;\nsay 2;\n");
  // The only statement of a block becomes pass.
  Checked only("if True:\n    continue;\n");
  EXPECT_EQ(only.fixed(only.at("2:M007")), "if True:\n    pass;\n");
  EXPECT_EQ(Checked(only.fixed(only.at("2:M007"))).codes(), Codes{});
}

TEST(LlmFeedback, SlamIsInsertedBeforeTheStatementThatStartsTheLine) {
  Checked k("a = query_user;\nif a == \"go\": goto 1, 2, 0;\n");
  EXPECT_EQ(k.fixed(k.at("2:M005")), "a = query_user;\nslam;\nif a == \"go\": goto 1, 2, 0;\n");
  EXPECT_EQ(Checked(k.fixed(k.at("2:M005"))).codes(), Codes{});
  // Never between an if and its else.
  Checked inElse("a = query_user;\nif a == \"go\":\n    slam;\nelse: goto 1, 2, 0;\n");
  EXPECT_TRUE(inElse.at("4:M005").fixes.empty());
}

// --- warnings that are true -----------------------------------------------------------------

TEST(LlmFeedback, NoLooksLikeCommandForThePerceptionResult) {
  EXPECT_EQ(Checked("objects = get_objects;\nsay objects;\n").codes(), Codes{});
  EXPECT_EQ(Checked("position = get_position(\"cup\");\nsay position;\n").codes(), Codes{});
  // A command's alias still warns.
  EXPECT_EQ(Checked("grab = \"cup\";\nsay grab;\n").codes(), Codes{"1:M104"});
}

TEST(LlmFeedback, NoUnusedForAUseInAStatementSkippedForItsOwnError) {
  // The tree loses `objs` and `n` in these statements; the tokens still have them.
  EXPECT_EQ(Checked("objs = get_objects;\nk = len(objs);\n").codes(), Codes{"2:S006"});
  EXPECT_EQ(Checked("n = 3;\nfor i in range(n):\n    forward 1;\n").codes(), Codes{"2:S006"});
  EXPECT_EQ(Checked("name = \"cup\";\nsay \"got\" name;\n").codes(), Codes{"2:S001"});
  // An assignment on such a line is no use: `y = {1};` leaves y unused.
  EXPECT_EQ(Checked("y = {1};\n").codes(), (Codes{"1:M101", "1:L006", "1:L006"}));
}

} // namespace
} // namespace rcl
