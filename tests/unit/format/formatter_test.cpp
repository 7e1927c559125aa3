// The canonical layout, rule by rule (docs/formatting.md): each case is a messy input and the
// one text the formatter must make of it. invariants_test.cpp checks meaning and idempotence.
#include "format/formatter.h"
#include "format_text.h"
#include "pipeline/compilation.h"

#include <gtest/gtest.h>

namespace rcl {
namespace {

using test::format;

/// Formats `text`, which must format, and checks the result is a fixed point.
std::string formatted(const std::string& text) {
  const std::optional<std::string> once = format(text);
  EXPECT_TRUE(once.has_value()) << text;
  if (!once) {
    return {};
  }
  EXPECT_EQ(format(*once), once) << "not idempotent on\n" << text;
  return *once;
}

TEST(Formatter, CommandArgumentsAndAssignments) {
  EXPECT_EQ(formatted("goto   1 ,2,  90 ;\nx=1;\n"), "goto 1, 2, 90;\nx = 1;\n");
  EXPECT_EQ(formatted("slam ;say \"hi\";\n"), "slam;\nsay \"hi\";\n");
}

TEST(Formatter, SpacesAroundBinaryOperatorsNoneAfterUnary) {
  EXPECT_EQ(formatted("x=-1+2*-3;\n"), "x = -1 + 2 * -3;\n");
  EXPECT_EQ(formatted("y = 1;z=y- -y;\n"), "y = 1;\nz = y - -y;\n");
  EXPECT_EQ(formatted("b = not(1<=2)and 3!=4 or 5>=6;\n"),
            "b = not (1 <= 2) and 3 != 4 or 5 >= 6;\n");
  EXPECT_EQ(formatted("l = [\"a\"];\nb = \"a\"not in l;\n"), "l = [\"a\"];\nb = \"a\" not in l;\n");
}

TEST(Formatter, NoSpacesInsideBracketsOrBeforeIndexes) {
  EXPECT_EQ(formatted("l = [ 1 , [ 2,3 ] ];\nsay l [ 0 ] [1];\n"),
            "l = [1, [2, 3]];\nsay l[0][1];\n");
  EXPECT_EQ(formatted("p = get_position ( \"cup\" ) [ 2 ];\n"), "p = get_position(\"cup\")[2];\n");
  EXPECT_EQ(formatted("slam ( );\no = get_objects ( );\nforward(3);\ngoto(1,2,3);\n"),
            "slam();\no = get_objects();\nforward (3);\ngoto (1, 2, 3);\n");
}

TEST(Formatter, IndentsBlocksWithFourSpaces) {
  EXPECT_EQ(
      formatted("if True:\n  say 1;\n  while False:\n          say 2;\nelse:\n        say 3;\n"),
      "if True:\n    say 1;\n    while False:\n        say 2;\nelse:\n    say 3;\n");
  EXPECT_EQ(formatted("while True:\n\tif False:\n\t\tsay 1;\n\tbreak;\n"),
            "while True:\n    if False:\n        say 1;\n    break;\n");
}

TEST(Formatter, OneStatementPerLine) {
  EXPECT_EQ(formatted("say 1; say 2;\nif True: say 3; say 4;\nelif False: pass;\nelse: say 5;\n"),
            "say 1;\nsay 2;\nif True:\n    say 3;\n    say 4;\nelif False:\n    pass;\nelse:\n"
            "    say 5;\n");
  EXPECT_EQ(formatted("for o in get_objects: say o;\n"), "for o in get_objects:\n    say o;\n");
}

TEST(Formatter, JoinsBracketedContinuationLines) {
  EXPECT_EQ(formatted("goto (1,\n      2,\n\n      3);\n"), "goto (1, 2, 3);\n");
}

TEST(Formatter, KeepsTrailingAndOwnLineComments) {
  EXPECT_EQ(formatted("#head   \nx=1;# why\nif x == 1:   # test\n   # inside\n   say x;  # hi\n"),
            "#head\nx = 1;  # why\nif x == 1:  # test\n    # inside\n    say x;  # hi\n");
}

TEST(Formatter, TrailingCommentStaysWithTheLastStatementOfItsLine) {
  EXPECT_EQ(formatted("say 1; say 2; # two\n"), "say 1;\nsay 2;  # two\n");
  EXPECT_EQ(formatted("if True: say 1; # one\n"), "if True:\n    say 1;  # one\n");
}

TEST(Formatter, CommentBeforeADedentKeepsTheBlockItsColumnReaches) {
  const std::string text = "if True:\n  if True:\n    say 1;\n    # inner\n  # middle\n# outer\n"
                           "say 2;\n";
  EXPECT_EQ(formatted(text), "if True:\n    if True:\n        say 1;\n        # inner\n"
                             "    # middle\n# outer\nsay 2;\n");
}

TEST(Formatter, CommentsOfOneGapNeverMoveInwards) {
  // '# b' is indented as deep as the block, but follows a comment already at the outer level.
  EXPECT_EQ(formatted("if True:\n    say 1;\n# a\n    # b\nsay 2;\n"),
            "if True:\n    say 1;\n# a\n# b\nsay 2;\n");
}

TEST(Formatter, CommentsBetweenTheArmsOfAnIf) {
  EXPECT_EQ(
      formatted("if True: say 1;\n  # still the if\n# before else\nelse:\n  # body\n  say 2;\n"),
      "if True:\n    say 1;\n# still the if\n# before else\nelse:\n    # body\n    say 2;\n");
  EXPECT_EQ(formatted("if True:\n  say 1;\n  # in the if\nelif False:\n  say 2;\n"),
            "if True:\n    say 1;\n    # in the if\nelif False:\n    say 2;\n");
}

TEST(Formatter, CommentInsideBracketsEndsTheLine) {
  EXPECT_EQ(formatted("goto (1,   # x\n  # own\n 2, 3);\n"),
            "goto (1,  # x\n        # own\n        2, 3);\n");
  EXPECT_EQ(formatted("if True:\n    l = [  # first\n1];\n"),
            "if True:\n    l = [  # first\n            1];\n");
}

TEST(Formatter, BlankLinesCollapseAndVanishAtTheEdges) {
  EXPECT_EQ(formatted("\n\n  \nsay 1;\n\n\n\nsay 2;\n\n# c\n\n\n"), "say 1;\n\nsay 2;\n\n# c\n");
  EXPECT_EQ(formatted("if True:\n\n\n    say 1;\n\n    say 2;\n"),
            "if True:\n    say 1;\n\n    say 2;\n");
}

TEST(Formatter, LineEndingsBomAndFinalNewline) {
  EXPECT_EQ(formatted("\xEF\xBB\xBFsay 1;\r\nsay 2;   \r\n"), "say 1;\nsay 2;\n");
  EXPECT_EQ(formatted("say 1;"), "say 1;\n");
  EXPECT_EQ(formatted(""), "");
  EXPECT_EQ(formatted("\n\n"), "");
  EXPECT_EQ(formatted("# only"), "# only\n");
}

TEST(Formatter, SpellingOfTokensIsKept) {
  EXPECT_EQ(formatted("x = 'it\\'s';\ny = 1.;\nz = .5;\n"), "x = 'it\\'s';\ny = 1.;\nz = .5;\n");
}

TEST(Formatter, RefusesLexicalAndSyntaxErrors) {
  EXPECT_FALSE(format("x = 1\n").has_value());              // missing ';'
  EXPECT_FALSE(format("x = 4.5.0;\n").has_value());         // malformed number
  EXPECT_FALSE(format("say \"open;\n").has_value());        // unterminated string
  EXPECT_FALSE(format("goto (1, 2;\n").has_value());        // unclosed bracket
  EXPECT_FALSE(format("say 1;\n    say 2;\n").has_value()); // unexpected indent
  EXPECT_FALSE(format("x = 1; $\n").has_value());           // illegal character
}

TEST(Formatter, FormatsProgramsWithSemanticErrors) {
  // Meaning is fixed by the syntax, so an undeclared variable does not stop formatting.
  EXPECT_EQ(formatted("say  y;\n"), "say y;\n");
}

TEST(Formatter, DeepNestingIsFormattedWithoutRecursion) {
  std::string text;
  const int depth = 300;
  for (int i = 0; i < depth; ++i) {
    text += std::string(static_cast<size_t>(i), ' ') + "if True:\n";
  }
  text += std::string(depth, ' ') + "say 1;\n";
  const std::string out = formatted(text);
  EXPECT_NE(out.find(std::string(4 * depth, ' ') + "say 1;\n"), std::string::npos);
}

} // namespace
} // namespace rcl
