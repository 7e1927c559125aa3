// Inputs no program should have: NUL bytes, binary noise, a 1 MB line, 100 000 brackets.
// The lexer must finish in linear time without recursion, with a well-formed token stream.

#include "lex_helpers.h"

#include <chrono>
#include <cmath>
#include <random>

#ifdef RCL_HAVE_PROGRAM_GENERATOR
#include "programs/program_generator.h"
#endif

namespace rcl::lexer_test {
namespace {

constexpr size_t kMegabyte = 1 << 20;

TEST(HostileInput, NulBytesEverywhere) {
  const std::string nul(1, '\0');
  const Lexed l = lexChecked(nul + "x = 1;" + nul + "\nsay \"a" + nul + "b\"; #" + nul + "\n" +
                             nul + nul + nul);
  // Outside strings and comments: one diagnostic per run; inside them NUL is just text.
  EXPECT_EQ(codes(l), "L006 L006 L006");
  EXPECT_EQ(kinds(l), "IDENT '=' NUMBER ';' NEWLINE COMMAND1 STRING ';' NEWLINE EOF");
  EXPECT_EQ(l.diagnostics()[2].range.size(), 3U);
}

TEST(HostileInput, AMegabyteOfNulBytes) {
  const Lexed l = lexChecked(std::string(kMegabyte, '\0'));
  EXPECT_EQ(codes(l), "L006");
  EXPECT_EQ(kinds(l), "EOF");
}

TEST(HostileInput, OneMegabyteLine) {
  std::string line = "x = 1";
  while (line.size() < kMegabyte) {
    line += " + 1";
  }
  line += ";";
  const Lexed l = lexChecked(line);
  EXPECT_TRUE(l.diagnostics().empty());
  EXPECT_EQ(l.tokens().size(), 3 + 2 * ((line.size() - 6) / 4) + 3);
  EXPECT_EQ(l.tokens()[l.tokens().size() - 2].kind, TokenKind::Newline);
}

TEST(HostileInput, OneMegabyteTokens) {
  EXPECT_TRUE(lexChecked("x = " + std::string(kMegabyte, 'a') + ";").diagnostics().empty());
  EXPECT_TRUE(lexChecked("say \"" + std::string(kMegabyte, 'a') + "\";").diagnostics().empty());
  EXPECT_TRUE(lexChecked("# " + std::string(kMegabyte, 'a')).diagnostics().empty());
  const Lexed digits = lexChecked("x = " + std::string(kMegabyte, '9') + ";");
  EXPECT_TRUE(digits.diagnostics().empty());
  EXPECT_TRUE(std::isinf(numberValue(digits.text(2))));
  const Lexed open = lexChecked("say \"" + std::string(kMegabyte, 'a'));
  EXPECT_EQ(codes(open), "L004");
  EXPECT_EQ(open.tokens()[1].range.size(), kMegabyte + 1);
}

TEST(HostileInput, AHundredThousandOpenBrackets) {
  constexpr size_t kDepth = 100000;
  const Lexed l = lexChecked(std::string(kDepth, '('));
  // One S008 per bracket, up to the diagnostic cap, then one "too many".
  ASSERT_EQ(l.diagnostics().size(), kMaxLexDiagnostics + 1);
  EXPECT_EQ(l.diagnostics().front().code, "S008");
  EXPECT_EQ(l.diagnostics().back().code, "S099");
  size_t open = 0;
  size_t closed = 0;
  for (const Token& t : l.tokens()) {
    open += t.kind == TokenKind::LParen ? 1 : 0;
    closed += t.kind == TokenKind::RParen && t.synthetic() ? 1 : 0;
  }
  EXPECT_EQ(open, kDepth);
  EXPECT_EQ(closed, kDepth);
}

TEST(HostileInput, AHundredThousandBalancedBrackets) {
  constexpr size_t kDepth = 100000;
  const Lexed l =
      lexChecked("x = " + std::string(kDepth, '[') + "1" + std::string(kDepth, ']') + ";\n");
  EXPECT_TRUE(l.diagnostics().empty());
  EXPECT_EQ(l.tokens().size(), 2 * kDepth + 6);
}

TEST(HostileInput, AHundredThousandUnmatchedClosers) {
  const Lexed l = lexChecked(std::string(100000, ')'));
  ASSERT_EQ(l.diagnostics().size(), kMaxLexDiagnostics + 1);
  EXPECT_EQ(l.diagnostics().front().code, "S009");
  EXPECT_EQ(kinds(l), "EOF");
}

TEST(HostileInput, AHundredThousandMismatchedClosers) {
  const Lexed l = lexChecked("x = " + std::string(100000, '(') + "1" + std::string(100000, ']'));
  EXPECT_EQ(l.diagnostics().size(), kMaxLexDiagnostics + 1);
  EXPECT_EQ(l.diagnostics().front().code, "S010");
}

TEST(HostileInput, ManyBlankLinesInsideBracketsStayLinear) {
  // Each line end inside brackets must not rescan what follows it.
  const std::string text = "x = (1,\n" + std::string(2 * kMegabyte, '\n') + "2);\n";
  const auto start = std::chrono::steady_clock::now();
  const Lexed l = lexChecked(text);
  const auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_TRUE(l.diagnostics().empty());
  EXPECT_LT(elapsed, std::chrono::seconds(5));
}

TEST(HostileInput, DeepIndentation) {
  std::string text;
  for (int depth = 0; depth < 2000; ++depth) {
    text += std::string(static_cast<size_t>(depth), ' ') + "if a:\n";
  }
  text += std::string(2000, ' ') + "pass;\n";
  const Lexed l = lexChecked(text);
  EXPECT_TRUE(l.diagnostics().empty());
  size_t indents = 0;
  size_t dedents = 0;
  for (const Token& t : l.tokens()) {
    indents += t.kind == TokenKind::Indent ? 1 : 0;
    dedents += t.kind == TokenKind::Dedent ? 1 : 0;
  }
  EXPECT_EQ(indents, 2000U);
  EXPECT_EQ(dedents, 2000U);
}

TEST(HostileInput, DiagnosticsAreCappedButScanningGoesOn) {
  std::string text;
  for (size_t i = 0; i < kMaxLexDiagnostics + 500; ++i) {
    text += "1v $\n";
  }
  const Lexed l = lexChecked(text);
  ASSERT_EQ(l.diagnostics().size(), kMaxLexDiagnostics + 1);
  const Diagnostic& summary = l.diagnostics().back();
  EXPECT_EQ(summary.code, "S099");
  EXPECT_EQ(summary.severity, Severity::Info);
  // Two errors per line (1v and $): the rest are counted.
  EXPECT_EQ(summary.message,
            "too many lexical errors: " +
                std::to_string(2 * (kMaxLexDiagnostics + 500) - kMaxLexDiagnostics) +
                " more not shown");
  EXPECT_EQ(summary.range.begin, l.source->size());
  size_t flagged = 0;
  for (const Token& t : l.tokens()) {
    flagged += t.hasError() ? 1 : 0;
  }
  EXPECT_EQ(flagged, kMaxLexDiagnostics + 500);
}

/// Random texts over an alphabet of the characters that matter to the lexer; only the
/// token-stream properties are checked (lexChecked), on thousands of inputs.
TEST(HostileInput, RandomTextsGiveWellFormedStreams) {
  const std::vector<std::string> pieces = {" ",
                                           "  ",
                                           "\t",
                                           "\n",
                                           "\r\n",
                                           "\r",
                                           "#",
                                           "\"",
                                           "'",
                                           "\\",
                                           "(",
                                           ")",
                                           "[",
                                           "]",
                                           ";",
                                           ":",
                                           ",",
                                           "=",
                                           "==",
                                           "!",
                                           "1",
                                           "2.5",
                                           ".",
                                           "e",
                                           "x",
                                           "if",
                                           "else",
                                           "slam",
                                           "goto",
                                           "1var",
                                           "$",
                                           std::string(1, '\0'),
                                           "\xFF",
                                           "\xE2\x82",
                                           "\xC3\xA9",
                                           "“",
                                           "”",
                                           "\xF0\x9F\x98\x80",
                                           "%",
                                           "    ",
                                           "\f",
                                           "\x80",
                                           "\xED\xA0\x80",
                                           "-",
                                           "while",
                                           "ms",
                                           "0x",
                                           "_"};
  std::mt19937 random(12345);
  for (int round = 0; round < 3000; ++round) {
    std::string text;
    const size_t length = random() % 60;
    for (size_t i = 0; i < length; ++i) {
      text += pieces[random() % pieces.size()];
    }
    SCOPED_TRACE(::testing::PrintToString(text));
    const Lexed l = lexChecked(text);
    if (::testing::Test::HasFatalFailure()) {
      return;
    }
  }
}

TEST(HostileInput, RandomBytesGiveWellFormedStreams) {
  std::mt19937 random(777);
  for (int round = 0; round < 2000; ++round) {
    std::string text(random() % 200, '\0');
    for (char& c : text) {
      c = static_cast<char>(random() & 0xFF);
    }
    SCOPED_TRACE(round);
    const Lexed l = lexChecked(text);
    if (::testing::Test::HasFatalFailure()) {
      return;
    }
  }
}

#ifdef RCL_HAVE_PROGRAM_GENERATOR
TEST(HostileInput, GeneratedProgramsLexCleanly) {
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    const Lexed l = lexChecked(rcl::testing::generateProgram(300, seed));
    EXPECT_TRUE(l.diagnostics().empty()) << "seed " << seed << ": " << codes(l);
  }
}

TEST(HostileInput, LexingTimeIsLinear) {
  // Twice the text must not take much more than twice the time (generous: shared machines).
  const std::string small = rcl::testing::generateProgram(20000, 3);
  const std::string large = small + small + small + small;
  const auto time = [](const std::string& text) {
    const SourceText source("bench.rcl", text);
    auto best = std::chrono::steady_clock::duration::max();
    for (int i = 0; i < 3; ++i) {
      const auto start = std::chrono::steady_clock::now();
      const LexResult result = lex(source);
      best = std::min(best, std::chrono::steady_clock::now() - start);
      EXPECT_TRUE(result.diagnostics.empty());
    }
    return std::chrono::duration<double>(best).count();
  };
  const double smallTime = time(small);
  const double largeTime = time(large);
  EXPECT_LT(largeTime, 4 * smallTime * 3 + 0.05) << smallTime << " s vs " << largeTime << " s";
}
#endif

} // namespace
} // namespace rcl::lexer_test

namespace rcl::lexer_test {
namespace {

TEST(HostileInput, HugeMalformedNumbers) {
  const std::string digits(400, '9');
  for (const std::string& word : {digits + "m", digits + "e5", "0x" + std::string(40, 'F'),
                                  digits + "_1", digits + ".5.5", digits + "rad"}) {
    const Lexed l = lexChecked("wait " + word + ";");
    ASSERT_EQ(l.diagnostics().size(), 1U) << word.substr(398);
    const Diagnostic& d = l.diagnostics()[0];
    EXPECT_LT(d.message.size(), 100U);
    EXPECT_LT(d.hint.size(), 200U);
    for (const FixIt& fix : d.fixes) {
      EXPECT_FALSE(fix.newText.empty()) << word.substr(398);
    }
    EXPECT_EQ(kinds(l), "COMMAND1 NUMBER ';' NEWLINE EOF");
  }
}

} // namespace
} // namespace rcl::lexer_test
