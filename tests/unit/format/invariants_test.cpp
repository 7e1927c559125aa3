// What makes the formatter safe to run on save, checked on every program we have (the golden
// tests, the examples, the codegen corpus) and on generated ones:
// - it is idempotent;
// - the tokens (kinds and spellings, layout tokens aside) are unchanged;
// - the diagnostics' codes and the generated Python are unchanged;
// - the result depends only on the tokens and comments: a messier layout of the same program
//   (extra spaces, trailing whitespace, CRLF, more blank lines, other indentation) formats to
//   the same text.
#include "codegen/python_emitter.h"
#include "format/formatter.h"
#include "format_text.h"
#include "lexer/comments.h"
#include "pipeline/compilation.h"
#include "programs/program_generator.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace rcl {
namespace {

namespace fs = std::filesystem;

struct Program {
  std::string name;
  std::string text;
};

std::vector<Program> corpus() {
  const fs::path root = RCL_SOURCE_DIR;
  std::vector<fs::path> files;
  for (const char* dir : {"tests/golden", "examples/programs", "tests/codegen_corpus"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / dir)) {
      if (entry.is_regular_file() && entry.path().extension() == ".rcl") {
        files.push_back(entry.path());
      }
    }
  }
  std::sort(files.begin(), files.end());
  std::vector<Program> programs;
  for (const fs::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    programs.push_back({fs::relative(file, root).string(), text.str()});
  }
  for (uint32_t seed = 1; seed <= 5; ++seed) {
    programs.push_back({"generated-" + std::to_string(seed), testing::generateProgram(300, seed)});
  }
  return programs;
}

bool hasParseErrors(const Compilation& c) {
  return std::ranges::any_of(c.parse().diagnostics,
                             [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

using TokenKey = std::tuple<TokenKind, uint16_t, std::string>;

std::vector<TokenKey> significantTokens(const Compilation& c) {
  std::vector<TokenKey> keys;
  for (const Token& t : c.parse().tokens) {
    if (t.kind != TokenKind::Newline && t.kind != TokenKind::Indent &&
        t.kind != TokenKind::Dedent) {
      keys.emplace_back(t.kind, t.command, std::string(c.source().slice(t.range)));
    }
  }
  return keys;
}

std::vector<std::string> diagnosticCodes(const Compilation& c) {
  std::vector<std::string> codes;
  for (const Diagnostic& d : c.diagnostics()) {
    codes.push_back(d.code + "/" + std::string(toString(d.severity)));
  }
  std::sort(codes.begin(), codes.end());
  return codes;
}

std::string pythonOf(const Compilation& c) {
  const CodegenResult result = emitPython(c.program(), c.source(), c.commands());
  return result.ok() ? result.python : "refused: " + result.error->message;
}

/// Extra spaces between tokens of a line, trailing whitespace, CRLF and doubled blank lines:
/// layout only, so the program and its comments stay the same.
std::string messUp(const Compilation& c, uint32_t seed) {
  std::mt19937 random(seed);
  const std::string& text = c.source().text();
  std::string out;
  size_t copied = 0;
  for (const Token& t : c.parse().tokens) {
    if (t.synthetic() || t.range.begin < copied) {
      continue;
    }
    out.append(text, copied, t.range.begin - copied);
    // A line starts after "\n" or a lone "\r" (spec section 1); npos + 1 is the text's start.
    const bool lineStart =
        out == "\xEF\xBB\xBF" ||
        out.find_first_not_of(" \t\f", out.find_last_of("\r\n") + 1) == std::string::npos;
    if (!lineStart && t.kind != TokenKind::Newline && random() % 2 == 0) {
      out.append(1 + random() % 3, ' ');
    }
    out.append(text, t.range.begin, t.range.size());
    copied = t.range.end;
  }
  out.append(text, copied, std::string::npos);
  std::string messy;
  for (size_t i = 0; i < out.size(); ++i) {
    if (out[i] != '\n') {
      messy += out[i];
      continue;
    }
    if (!messy.empty() && messy.back() == '\r') {
      messy.pop_back();
    }
    messy += random() % 2 == 0 ? "  \r\n" : "\n";
    // Only where a blank line already is: the formatter keeps one blank line, never adds one.
    if (i + 1 < out.size() && out[i + 1] == '\n' && random() % 2 == 0) {
      messy += "\t\n\n";
    }
  }
  return messy;
}

/// The program with comments everywhere one can stand: trailing ones before line ends, lines
/// of comments at random columns between statements, and comments that break a bracketed
/// expression over lines. Each is numbered so the test can check none is lost or reordered.
std::string withComments(const Compilation& c, uint32_t seed) {
  std::mt19937 random(seed);
  const std::string& text = c.source().text();
  std::string out;
  size_t copied = 0;
  int number = 0;
  const auto comment = [&] { return "# c" + std::to_string(++number); };
  int brackets = 0;
  for (const Token& t : c.parse().tokens) {
    if (t.synthetic() || t.range.begin < copied) {
      continue;
    }
    out.append(text, copied, t.range.begin - copied);
    copied = t.range.begin;
    if (t.kind == TokenKind::Newline && random() % 3 == 0) {
      out += "  " + comment();
    }
    out.append(text, t.range.begin, t.range.size());
    copied = t.range.end;
    if (t.kind == TokenKind::Newline && random() % 3 == 0) {
      out += std::string(random() % 13, ' ') + comment() + "\n";
    }
    brackets += (t.kind == TokenKind::LParen || t.kind == TokenKind::LBracket) ? 1 : 0;
    brackets -= (t.kind == TokenKind::RParen || t.kind == TokenKind::RBracket) ? 1 : 0;
    if (brackets > 0 && t.kind == TokenKind::Comma && random() % 2 == 0) {
      out += " " + comment() + "\n" + std::string(random() % 9, ' ');
    }
  }
  out.append(text, copied, std::string::npos);
  if (!out.empty() && out.back() != '\n') {
    out += '\n'; // a last line without its line end would swallow a trailing comment's break
  }
  return out;
}

std::vector<std::string> commentTexts(const std::string& text) {
  std::vector<std::string> out;
  const Compilation c(SourceText("t.rcl", text));
  for (const Comment& comment : findComments(c.source(), c.parse().tokens)) {
    std::string_view spelled = c.source().slice(comment.range);
    spelled.remove_suffix(spelled.size() - (spelled.find_last_not_of(" \t\f") + 1));
    out.emplace_back(spelled); // the formatter drops trailing whitespace, in comments too
  }
  return out;
}

/// The canonical text with each block level indented by `unit` instead of four spaces.
std::string reindent(const std::string& canonical, const std::string& unit) {
  std::string out;
  std::istringstream lines(canonical);
  std::string line;
  while (std::getline(lines, line)) {
    const size_t spaces = std::min(line.find_first_not_of(' '), line.size());
    for (size_t i = 0; i < spaces / 4; ++i) {
      out += unit;
    }
    out.append(spaces % 4, ' ');
    out += line.substr(spaces);
    out += '\n';
  }
  return out;
}

using test::format;

void PrintTo(const Program& program, std::ostream* os) {
  *os << program.name;
}

class FormatterInvariants : public ::testing::TestWithParam<Program> {};

TEST_P(FormatterInvariants, HoldOnTheProgram) {
  const Program& program = GetParam();
  const Compilation original(SourceText(program.name, program.text));
  const std::optional<std::string> formatted = formatSource(original);
  if (hasParseErrors(original)) {
    EXPECT_FALSE(formatted.has_value()) << "a program with syntax errors was formatted";
    return;
  }
  ASSERT_TRUE(formatted.has_value());
  const Compilation after(SourceText(program.name, *formatted));
  EXPECT_FALSE(hasParseErrors(after)) << *formatted;
  EXPECT_EQ(significantTokens(after), significantTokens(original));
  EXPECT_EQ(diagnosticCodes(after), diagnosticCodes(original));
  EXPECT_EQ(pythonOf(after), pythonOf(original));
  EXPECT_EQ(formatSource(after), formatted) << "not idempotent";

  for (uint32_t seed = 1; seed <= 3; ++seed) {
    const std::string messy = messUp(original, seed);
    EXPECT_EQ(format(messy), formatted) << "messy layout (seed " << seed << "):\n" << messy;
  }
  for (uint32_t seed = 1; seed <= 3; ++seed) {
    const std::string commented = withComments(original, seed);
    const Compilation before(SourceText(program.name, commented));
    const std::optional<std::string> once = formatSource(before);
    ASSERT_TRUE(once.has_value()) << commented;
    const Compilation formattedCommented(SourceText(program.name, *once));
    EXPECT_EQ(formatSource(formattedCommented), once) << "not idempotent with comments:\n"
                                                      << commented;
    EXPECT_EQ(commentTexts(*once), commentTexts(commented)) << *once;
    EXPECT_EQ(significantTokens(formattedCommented), significantTokens(original));
    EXPECT_EQ(pythonOf(formattedCommented), pythonOf(original));
  }
  EXPECT_EQ(format(reindent(*formatted, "  ")), formatted) << "two-space indentation";
  EXPECT_EQ(format(reindent(*formatted, "\t")), formatted) << "tab indentation";
}

std::string testName(const ::testing::TestParamInfo<Program>& info) {
  std::string name = info.param.name;
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) {
      ch = '_';
    }
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, FormatterInvariants, ::testing::ValuesIn(corpus()), testName);

TEST(FormatterCorpus, MostOfTheCorpusIsFormatted) {
  // Guards the parameterised test against an empty or unreadable corpus.
  size_t formatted = 0;
  const std::vector<Program> programs = corpus();
  for (const Program& p : programs) {
    formatted += format(p.text).has_value() ? 1 : 0;
  }
  EXPECT_GE(programs.size(), 60u);
  EXPECT_GE(formatted, 40u);
}

} // namespace
} // namespace rcl
