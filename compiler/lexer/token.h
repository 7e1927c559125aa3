#pragma once
// Tokens of RCL (spec section 2). The grammar in grammar/rcl.grammar names these kinds as its
// terminals; the grammar tool fails the build if it names a kind that does not exist here.

#include "source/source_text.h"

#include <cstdint>
#include <string_view>

namespace rcl {

// X-macro: kind, the name the grammar uses, how people see it in a message.
#define RCL_TOKEN_KINDS(X)                                                                         \
  X(EndOfFile, "EOF", "end of file")                                                               \
  X(Newline, "NEWLINE", "end of line")                                                             \
  X(Indent, "INDENT", "indent")                                                                    \
  X(Dedent, "DEDENT", "dedent")                                                                    \
  X(Identifier, "IDENT", "name")                                                                   \
  X(Number, "NUMBER", "number")                                                                    \
  X(String, "STRING", "string")                                                                    \
  X(If, "'if'", "'if'")                                                                            \
  X(Elif, "'elif'", "'elif'")                                                                      \
  X(Else, "'else'", "'else'")                                                                      \
  X(While, "'while'", "'while'")                                                                   \
  X(For, "'for'", "'for'")                                                                         \
  X(In, "'in'", "'in'")                                                                            \
  X(Not, "'not'", "'not'")                                                                         \
  X(And, "'and'", "'and'")                                                                         \
  X(Or, "'or'", "'or'")                                                                            \
  X(True, "'True'", "'True'")                                                                      \
  X(False, "'False'", "'False'")                                                                   \
  X(Break, "'break'", "'break'")                                                                   \
  X(Continue, "'continue'", "'continue'")                                                          \
  X(Pass, "'pass'", "'pass'")                                                                      \
  /* Commands and perception keywords come from the command table; the kind says their shape. */   \
  X(Command0, "COMMAND0", "command")     /* slam [()] */                                           \
  X(Command1, "COMMAND1", "command")     /* forward expr */                                        \
  X(Command3, "COMMAND3", "command")     /* goto expr [, expr, expr] */                            \
  X(Query0, "QUERY0", "perception call") /* get_objects [()] */                                    \
  X(Query1, "QUERY1", "perception call") /* get_position ( expr ) */                               \
  X(Plus, "'+'", "'+'")                                                                            \
  X(Minus, "'-'", "'-'")                                                                           \
  X(Star, "'*'", "'*'")                                                                            \
  X(Slash, "'/'", "'/'")                                                                           \
  X(Percent, "'%'", "'%'")                                                                         \
  X(EqualEqual, "'=='", "'=='")                                                                    \
  X(NotEqual, "'!='", "'!='")                                                                      \
  X(Less, "'<'", "'<'")                                                                            \
  X(LessEqual, "'<='", "'<='")                                                                     \
  X(Greater, "'>'", "'>'")                                                                         \
  X(GreaterEqual, "'>='", "'>='")                                                                  \
  X(Assign, "'='", "'='")                                                                          \
  X(LParen, "'('", "'('")                                                                          \
  X(RParen, "')'", "')'")                                                                          \
  X(LBracket, "'['", "'['")                                                                        \
  X(RBracket, "']'", "']'")                                                                        \
  X(Comma, "','", "','")                                                                           \
  X(Colon, "':'", "':'")                                                                           \
  X(Semicolon, "';'", "';'")

enum class TokenKind : uint8_t {
#define RCL_X(kind, grammarName, display) kind,
  RCL_TOKEN_KINDS(RCL_X)
#undef RCL_X
      Count
};

inline constexpr int kTokenKindCount = static_cast<int>(TokenKind::Count);

/// The terminal's name in the grammar file: "IDENT", "';'", "COMMAND1".
std::string_view grammarName(TokenKind kind);
/// How a message names the kind: "';'", "end of line", "name".
std::string_view displayName(TokenKind kind);

enum TokenFlags : uint8_t {
  /// The lexer reported an error inside this token (1var, 4.5.0, "unterminated): later phases
  /// skip the statement that holds it.
  TokenHasError = 1 << 0,
  /// Not in the text: inserted so the parser sees a well-formed stream (the NEWLINE and DEDENTs
  /// at end of file, the ')' that closes an unclosed '('). Its range is empty.
  TokenSynthetic = 1 << 1,
};

struct Token {
  TokenKind kind = TokenKind::EndOfFile;
  uint8_t flags = 0;
  /// For Command*/Query* kinds: index into the CommandTable the lexer was given.
  uint16_t command = 0;
  TextRange range;

  bool hasError() const { return (flags & TokenHasError) != 0; }
  bool synthetic() const { return (flags & TokenSynthetic) != 0; }
};

/// The layout tokens the lexer makes of line structure: NEWLINE, INDENT, DEDENT and the end of
/// the file. Folding, symbols and the formatter skip them to find the text's own tokens.
inline bool isLayout(TokenKind kind) {
  return kind == TokenKind::Newline || kind == TokenKind::Indent || kind == TokenKind::Dedent ||
         kind == TokenKind::EndOfFile;
}

static_assert(kTokenKindCount <= 64, "tokenBit: a set of kinds is one 64-bit word");

/// The kind as one bit of a 64-bit set of kinds.
constexpr uint64_t tokenBit(TokenKind kind) {
  return uint64_t{1} << static_cast<int>(kind);
}

inline bool isCommandKind(TokenKind kind) {
  return kind == TokenKind::Command0 || kind == TokenKind::Command1 ||
         kind == TokenKind::Command3 || kind == TokenKind::Query0 || kind == TokenKind::Query1;
}

} // namespace rcl
