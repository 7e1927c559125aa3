// One test per token class of spec section 2.

#include "lex_helpers.h"

namespace rcl::lexer_test {
namespace {

TEST(LexerTokens, Identifiers) {
  const Lexed l = lexChecked("abc _x x1 A_b9 __ iff If true slams");
  EXPECT_EQ(kinds(l), "IDENT IDENT IDENT IDENT IDENT IDENT IDENT IDENT IDENT NEWLINE EOF");
  EXPECT_TRUE(l.diagnostics().empty());
  EXPECT_EQ(l.text(0), "abc");
  EXPECT_EQ(l.tokens()[1].range, (TextRange{4, 6}));
  EXPECT_EQ(l.text(3), "A_b9");
  EXPECT_EQ(l.text(8), "slams");
}

TEST(LexerTokens, ControlKeywords) {
  const Lexed l = lexChecked("if elif else while for in not and or True False break continue pass");
  EXPECT_EQ(kinds(l), "'if' 'elif' 'else' 'while' 'for' 'in' 'not' 'and' 'or' 'True' 'False' "
                      "'break' 'continue' 'pass' NEWLINE EOF");
  EXPECT_TRUE(l.diagnostics().empty());
}

TEST(LexerTokens, CommandKeywordsComeFromTheTable) {
  const CommandTable& table = CommandTable::builtin();
  ASSERT_FALSE(table.all().empty());
  for (size_t i = 0; i < table.all().size(); ++i) {
    const CommandInfo& info = table.all()[i];
    const Lexed l = lexChecked(info.name);
    ASSERT_EQ(l.tokens().size(), 3U) << info.name;
    EXPECT_EQ(l.tokens()[0].kind, info.tokenKind()) << info.name;
    EXPECT_EQ(l.tokens()[0].command, i) << info.name;
    EXPECT_TRUE(isCommandKind(l.tokens()[0].kind)) << info.name;
  }
  const Lexed l = lexChecked("slam forward goto get_objects get_position say");
  EXPECT_EQ(kinds(l), "COMMAND0 COMMAND1 COMMAND3 QUERY0 QUERY1 COMMAND1 NEWLINE EOF");
  EXPECT_EQ(table.at(l.tokens()[1].command).name, "forward");
  EXPECT_EQ(table.at(l.tokens()[3].command).name, "get_objects");
}

TEST(LexerTokens, ARobotProfileChangesTheCommandsButNotTheControlKeywords) {
  const CommandTable profile = CommandTable::fromYaml(R"(
commands:
  - name: beep
    shape: bare
  - name: pass
    shape: bare
)",
                                                      "profile.yaml");
  const Lexed l = lexChecked("beep slam pass", profile);
  EXPECT_EQ(kinds(l), "COMMAND0 IDENT 'pass' NEWLINE EOF");
  EXPECT_EQ(l.tokens()[0].command, 0);
}

TEST(LexerTokens, Numbers) {
  const Lexed l = lexChecked("0 42 3.14 5. .5 007 123456789012");
  EXPECT_EQ(kinds(l), "NUMBER NUMBER NUMBER NUMBER NUMBER NUMBER NUMBER NEWLINE EOF");
  EXPECT_TRUE(l.diagnostics().empty());
  const std::vector<double> values = {0, 42, 3.14, 5, 0.5, 7, 123456789012.0};
  for (size_t i = 0; i < values.size(); ++i) {
    EXPECT_FALSE(l.tokens()[i].hasError());
    EXPECT_DOUBLE_EQ(numberValue(l.text(i)), values[i]) << l.text(i);
  }
  EXPECT_EQ(l.text(3), "5.");
  EXPECT_EQ(l.text(4), ".5");
}

TEST(LexerTokens, NumberNextToOperators) {
  const Lexed l = lexChecked("x=-1.5*2%3");
  EXPECT_EQ(kinds(l), "IDENT '=' '-' NUMBER '*' NUMBER '%' NUMBER NEWLINE EOF");
  EXPECT_TRUE(l.diagnostics().empty());
}

TEST(LexerTokens, Strings) {
  const Lexed l =
      lexChecked(R"("abc" 'd' "a\"b" 'it\'s' "\\ \n \t \r" "" "#no comment" "café" 'say "hi"')");
  EXPECT_EQ(kinds(l), "STRING STRING STRING STRING STRING STRING STRING STRING STRING NEWLINE EOF");
  EXPECT_TRUE(l.diagnostics().empty());
  const std::vector<std::string> values = {"abc", "d",           "a\"b", "it's",      "\\ \n \t \r",
                                           "",    "#no comment", "café", "say \"hi\""};
  for (size_t i = 0; i < values.size(); ++i) {
    EXPECT_FALSE(l.tokens()[i].hasError());
    EXPECT_EQ(stringValue(l.text(i)), values[i]) << l.text(i);
  }
  EXPECT_EQ(l.text(2), R"("a\"b")");
}

TEST(LexerTokens, StringsMayHoldAnyCharacterOnTheirLine) {
  const Lexed l = lexChecked("say \"$@?!{}&|^~`\t\x01 “quoted”\";");
  EXPECT_EQ(kinds(l), "COMMAND1 STRING ';' NEWLINE EOF");
  EXPECT_TRUE(l.diagnostics().empty());
}

TEST(LexerTokens, Operators) {
  const Lexed l = lexChecked("+ - * / % == != < <= > >= = ( ) [ ] , : ;");
  EXPECT_EQ(kinds(l), "'+' '-' '*' '/' '%' '==' '!=' '<' '<=' '>' '>=' '=' '(' ')' '[' ']' "
                      "',' ':' ';' NEWLINE EOF");
  EXPECT_TRUE(l.diagnostics().empty());
  EXPECT_EQ(l.text(5), "==");
  EXPECT_EQ(l.text(10), ">=");
}

TEST(LexerTokens, OperatorsWithoutSpaces) {
  const Lexed l = lexChecked("a==b!=c<=d>=e<f>g=h");
  EXPECT_EQ(kinds(l), "IDENT '==' IDENT '!=' IDENT '<=' IDENT '>=' IDENT '<' IDENT '>' IDENT '=' "
                      "IDENT NEWLINE EOF");
}

TEST(LexerTokens, CommentsGiveNoTokens) {
  const Lexed l = lexChecked("x = 1; # a comment with \"quotes\" and $ and é\n# alone\ny = 2;");
  EXPECT_EQ(kinds(l), "IDENT '=' NUMBER ';' NEWLINE IDENT '=' NUMBER ';' NEWLINE EOF");
  EXPECT_TRUE(l.diagnostics().empty());
  // The NEWLINE of a commented line is its line end, after the comment.
  EXPECT_EQ(l.text(4), "\n");
  EXPECT_EQ(l.start(l.tokens()[4].range), (LineColumn{1, 45}));
}

TEST(LexerTokens, WhitespaceBetweenTokens) {
  const Lexed l = lexChecked("x\t=\f1 ;");
  EXPECT_EQ(kinds(l), "IDENT '=' NUMBER ';' NEWLINE EOF");
  EXPECT_TRUE(l.diagnostics().empty());
}

TEST(LexerTokens, AStatementLine) {
  const Lexed l = lexChecked("goto 1.0, 4.0, 90; say \"done\";\n");
  EXPECT_EQ(kinds(l), "COMMAND3 NUMBER ',' NUMBER ',' NUMBER ';' COMMAND1 STRING ';' NEWLINE EOF");
  EXPECT_EQ(l.tokens()[10].range, (TextRange{30, 31}));
  EXPECT_FALSE(l.tokens()[10].synthetic());
}

} // namespace
} // namespace rcl::lexer_test

namespace rcl::lexer_test {
namespace {

TEST(LexerTokens, LexIntoReplacesTheResultAndReusesItsMemory) {
  const SourceText first("a.rcl", "x = $1;\nsay \"a\";\n");
  const SourceText second("b.rcl", "y = 2;");
  LexResult out;
  lexInto(first, out);
  EXPECT_EQ(out.diagnostics.size(), 1U);
  const Token* storage = out.tokens.data();
  lexInto(second, out);
  const LexResult fresh = lex(second);
  ASSERT_EQ(out.tokens.size(), fresh.tokens.size());
  for (size_t i = 0; i < fresh.tokens.size(); ++i) {
    EXPECT_EQ(out.tokens[i].kind, fresh.tokens[i].kind);
    EXPECT_EQ(out.tokens[i].range, fresh.tokens[i].range);
  }
  EXPECT_TRUE(out.diagnostics.empty());
  EXPECT_EQ(out.tokens.data(), storage);
}

} // namespace
} // namespace rcl::lexer_test
