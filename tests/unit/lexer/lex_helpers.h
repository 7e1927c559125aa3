#pragma once
// Shared helpers of the lexer tests. Every input goes through lexChecked(), which also checks
// the token-stream properties that hold for every text: ranges inside the text, tokens in
// order and not overlapping, synthetic tokens empty, exactly one EndOfFile and it is last.

#include "diagnostics/diagnostic.h"
#include "lexer/lexer.h"
#include "lexer/literals.h"
#include "source/source_text.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <vector>

namespace rcl::lexer_test {

struct Lexed {
  std::unique_ptr<SourceText> source;
  LexResult result;

  const std::vector<Token>& tokens() const { return result.tokens; }
  const std::vector<Diagnostic>& diagnostics() const { return result.diagnostics; }
  std::string_view text(const Token& token) const { return source->slice(token.range); }
  std::string_view text(size_t i) const { return text(result.tokens.at(i)); }
  LineColumn start(TextRange range) const { return source->lineColumn(range.begin); }
  LineColumn end(TextRange range) const { return source->lineColumn(range.end); }
};

inline void expectWellFormed(const SourceText& source, const LexResult& result) {
  const auto& tokens = result.tokens;
  ASSERT_FALSE(tokens.empty());
  EXPECT_EQ(tokens.back().kind, TokenKind::EndOfFile);
  uint32_t previousEnd = 0;
  for (size_t i = 0; i < tokens.size(); ++i) {
    const Token& t = tokens[i];
    ASSERT_LE(t.range.begin, t.range.end) << "token " << i;
    ASSERT_LE(t.range.end, source.size()) << "token " << i;
    ASSERT_GE(t.range.begin, previousEnd) << "token " << i << " goes back";
    previousEnd = t.range.end;
    if (t.synthetic()) {
      EXPECT_TRUE(t.range.empty()) << "synthetic token " << i << " has text";
    }
    if (i + 1 < tokens.size()) {
      ASSERT_NE(t.kind, TokenKind::EndOfFile) << "EndOfFile before the end, at " << i;
    }
    // Only layout tokens and synthetic ones may be empty.
    if (t.range.empty() && !t.synthetic()) {
      EXPECT_TRUE(t.kind == TokenKind::Dedent || t.kind == TokenKind::EndOfFile)
          << "empty real token " << i << " " << grammarName(t.kind);
    }
  }
  for (const Diagnostic& d : result.diagnostics) {
    EXPECT_LE(d.range.begin, d.range.end);
    EXPECT_LE(d.range.end, source.size());
    // Every lexer diagnostic is an error, except the S099 info that counts the ones past the cap.
    EXPECT_EQ(d.severity, d.code == "S099" ? Severity::Info : Severity::Error) << d.code;
    EXPECT_FALSE(d.code.empty());
    EXPECT_FALSE(d.message.empty());
    for (const FixIt& fix : d.fixes) {
      EXPECT_LE(fix.range.end, source.size());
      EXPECT_FALSE(fix.title.empty());
    }
  }
}

inline Lexed lexChecked(std::string text, const CommandTable& commands = CommandTable::builtin()) {
  Lexed out;
  out.source = std::make_unique<SourceText>("test.rcl", std::move(text));
  out.result = lex(*out.source, commands);
  expectWellFormed(*out.source, out.result);
  return out;
}

/// The token kinds as the grammar names them, space-separated: "IDENT '=' NUMBER ';' NEWLINE EOF".
inline std::string kinds(const Lexed& lexed) {
  std::string out;
  for (const Token& t : lexed.tokens()) {
    if (!out.empty()) {
      out += ' ';
    }
    out += grammarName(t.kind);
  }
  return out;
}

inline std::string codes(const Lexed& lexed) {
  std::string out;
  for (const Diagnostic& d : lexed.diagnostics()) {
    if (!out.empty()) {
      out += ' ';
    }
    out += d.code;
  }
  return out;
}

/// The first token of `kind`, or a failure.
inline const Token& first(const Lexed& lexed, TokenKind kind) {
  for (const Token& t : lexed.tokens()) {
    if (t.kind == kind) {
      return t;
    }
  }
  ADD_FAILURE() << "no token " << grammarName(kind);
  return lexed.tokens().back();
}

} // namespace rcl::lexer_test
