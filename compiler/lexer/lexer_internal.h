#pragma once
// The lexer's state, shared by the files that implement it (lexer.cpp is the main loop; see
// the list there). Private to compiler/lexer: everyone else calls lex() in lexer.h.

#include "lexer/keywords.h"
#include "lexer/lexer.h"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rcl::lexer_detail {

// --- character classes ----------------------------------------------------------------------

enum CharClass : uint8_t {
  kIdentStart = 1 << 0, // [A-Za-z_]
  kIdentPart = 1 << 1,  // [A-Za-z0-9_]
  kDigit = 1 << 2,      // [0-9]
  kNumberWord = 1 << 3, // [A-Za-z0-9_.]: what a malformed number may run on with
  kHexLetter = 1 << 4,  // [a-fA-F0-9]
};

constexpr std::array<uint8_t, 256> makeCharClasses() {
  std::array<uint8_t, 256> table{};
  for (int c = 0; c < 256; ++c) {
    uint8_t bits = 0;
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
    const bool digit = c >= '0' && c <= '9';
    if (letter || c == '_') {
      bits |= kIdentStart | kIdentPart | kNumberWord;
    }
    if (digit) {
      bits |= kDigit | kIdentPart | kNumberWord | kHexLetter;
    }
    if (c == '.') {
      bits |= kNumberWord;
    }
    if ((c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F')) {
      bits |= kHexLetter;
    }
    table[static_cast<size_t>(c)] = bits;
  }
  return table;
}

inline constexpr std::array<uint8_t, 256> kCharClass = makeCharClasses();

inline bool hasClass(char c, uint8_t bits) {
  return (kCharClass[static_cast<unsigned char>(c)] & bits) != 0;
}

// --- text for messages ----------------------------------------------------------------------

/// A fragment of source for a message, shortened when long (a 1 MB token must not give a 1 MB
/// message). Callers pass ASCII words or cut at a character boundary.
std::string shortened(std::string_view text);

/// "U+00A0": a code point as people look it up.
std::string codePointName(uint32_t codePoint);

inline char closerOf(char opener) {
  return opener == '(' ? ')' : ']';
}
inline TokenKind closerKind(char opener) {
  return opener == '(' ? TokenKind::RParen : TokenKind::RBracket;
}

// --- the lexer ------------------------------------------------------------------------------

struct Indentation {
  uint32_t column = 0;    // tabs to the next multiple of 8
  uint32_t altColumn = 0; // tabs count 1: disagreeing orders mean inconsistent tabs
  TextRange whitespace;   // the leading whitespace of the physical line
};

struct Level {
  static constexpr uint32_t kNoAlias = UINT32_MAX;
  uint32_t column = 0;
  uint32_t altColumn = 0;
  // A column reported by L008 that now counts as this level (see layout.cpp).
  uint32_t aliasColumn = kNoAlias;
  uint32_t aliasAltColumn = 0;
  // The leading whitespace of the line that opened the level: what the fix of an L009 on a
  // later line of the block writes instead of that line's mix of tabs and spaces.
  TextRange whitespace;

  bool matches(uint32_t c) const { return c == column || c == aliasColumn; }
  uint32_t highest() const { return aliasColumn == kNoAlias ? column : aliasColumn; }
};

struct OpenBracket {
  char opener; // '(' or '['
  uint32_t offset;
};

class Lexer {
public:
  Lexer(const SourceText& source, const CommandTable& commands, LexResult& out)
      : text_(source.text()), size_(source.size()), commands_(commands), keywords_(commands),
        out_(out) {}

  void run();

private:
  // Scanning; each starts at pos_ and leaves pos_ after what it consumed.
  void measureIndentation();
  void lineEnd(uint32_t length);
  void comment();
  void identifier();
  void number();
  [[gnu::noinline]] void malformedNumber(uint32_t begin, uint32_t integerEnd, uint32_t prefixEnd);
  void string();
  [[gnu::noinline]] void unknownEscape(uint32_t backslash, uint32_t length);
  [[gnu::noinline]] void unterminatedString(uint32_t begin, uint32_t end, uint8_t flags);
  void openBracket(char opener, TokenKind kind);
  void closeBracket(char closer);
  void statementEnd(TokenKind kind); // ';' or ':'
  void simpleOperator(char c);       // , + - * / % = == < <= > >= !=
  [[gnu::noinline]] void illegal();
  bool curlyQuotedString(uint32_t begin, uint32_t length, char family);
  /// Reports the maximal run of invalid UTF-8 at `begin`; returns the offset after it.
  [[gnu::noinline]] uint32_t invalidUtf8(uint32_t begin);
  /// Reports every run of invalid UTF-8 in [begin, end): inside text the lexer reads on from
  /// (a string in curly quotes or backticks, a C comment, a docstring) it is its own error, as
  /// it is in a normal string.
  void invalidUtf8In(uint32_t begin, uint32_t end);
  void finish();

  // Text from other languages (foreign_syntax.cpp).
  /// At the first character of a physical line outside brackets: a markdown fence or a line of
  /// prose is reported and skipped whole. True when the line was consumed.
  bool foreignLine();
  bool markdownFence(uint32_t lineEnd);
  bool proseLine(uint32_t lineEnd);
  /// At '/': the operator, or a '//' or '/*' comment written the C way.
  void slash();
  /// At a quote that starts three of them: a docstring or triple-quoted string. False when the
  /// quotes are an empty string followed by another.
  bool tripleQuoted();
  /// At an identifier of one or two letters right before a quote: f"...", r'...'.
  bool prefixedString(uint32_t begin, uint32_t quote);
  /// 'if' right after 'else' (or the word elseif/elsif): one 'elif' token and one S017.
  bool elseIf(uint32_t begin, uint32_t end, TokenKind kind);
  /// Offset of the end of the physical line holding `from` (its "\n", "\r\n" or the end).
  uint32_t physicalLineEnd(uint32_t from) const;
  /// Line start and end (after its line break) of the physical line holding `at`, for a fix-it
  /// that deletes the whole line.
  TextRange wholeLine(uint32_t at) const;

  // Illegal characters that stand for something RCL has (character_advice.cpp).
  bool backtickString(uint32_t begin);
  bool methodCall(uint32_t dot);

  // Emission.
  [[gnu::always_inline]] void push(TokenKind kind, TextRange range, uint8_t flags = 0,
                                   uint16_t command = 0) {
    out_.tokens.push_back(Token{kind, flags, command, range});
  }
  /// Hands on a real token: starts its logical line (indentation) if it is the first.
  [[gnu::always_inline]] void token(TokenKind kind, uint32_t begin, uint32_t end, uint8_t flags = 0,
                                    uint16_t command = 0) {
    if (!lineHasToken_) [[unlikely]] {
      startLogicalLine();
    }
    hasJoinedLineEnd_ = false;
    push(kind, TextRange{begin, end}, flags, command);
    lastTokenEnd_ = end;
  }
  [[gnu::noinline]] void startLogicalLine() {
    lineHasToken_ = true;
    applyIndentation();
  }
  void applyIndentation();
  void checkTabs(Level& level, const Indentation& line);
  void reportMixedTabs(const Indentation& line, const Level* level = nullptr);
  bool startsStatement(TokenKind kind, uint32_t end) const;
  /// Inside brackets, at the first token of a continuation line that starts a statement:
  /// closes the brackets (S008) and hands on the NEWLINE the joining swallowed.
  void endLineIfStatementStarts(TokenKind kind, uint32_t end);
  /// S008 at the bracket; `closers` (may be empty: no fix) are inserted at `fixRange`.
  void reportUnclosed(const OpenBracket& bracket, TextRange fixRange, const std::string& closers);
  void closeUnclosedBrackets();

  Diagnostic* report(std::string_view code, TextRange range, std::string message,
                     std::string hint = {}, Phase phase = Phase::Lexical);
  static void addFix(Diagnostic* diagnostic, std::string title, TextRange range,
                     std::string newText) {
    if (diagnostic != nullptr) {
      diagnostic->fixes.push_back(FixIt{std::move(title), range, std::move(newText)});
    }
  }

  unsigned char byteAt(uint32_t i) const { return static_cast<unsigned char>(text_[i]); }
  /// LF, CRLF and a lone CR end a line (spec section 1).
  bool isLineEndAt(uint32_t i) const { return text_[i] == '\n' || text_[i] == '\r'; }

  std::string_view text_;
  uint32_t size_;
  const CommandTable& commands_;
  KeywordTable keywords_;
  LexResult& out_;
  uint32_t pos_ = 0;

  bool lineHasToken_ = false; // the current logical line has handed on a token
  Indentation indentation_;   // of the current physical line
  std::vector<Level> levels_;
  std::vector<OpenBracket> brackets_;
  // Inside brackets: the first line end after the last token, which joining swallowed. It is
  // handed on as the NEWLINE if the next line turns out to start a statement.
  TextRange joinedLineEnd_;
  bool hasJoinedLineEnd_ = false;
  uint32_t lastTokenEnd_ = 0;       // end of the last real token: where a missing closer goes
  uint64_t omittedDiagnostics_ = 0; // reported past kMaxLexDiagnostics
};

} // namespace rcl::lexer_detail
