#pragma once
// The one walk over the tokens of a simple statement, for the recovery and the messages about
// a syntax error: where a statement ends, and which of its tokens stand outside brackets (the
// commas between a command's arguments).
//
// A statement ends at the first line end, or at a ';' or ':' outside brackets. The lexer hands
// on balanced brackets (it drops an unmatched closer and closes what is left open), so a
// closer with no opener inside the walk can only close a bracket opened before it started:
// the ')' after a call's arguments when the walk starts inside them.

#include "lexer/token.h"

#include <cstddef>
#include <vector>

namespace rcl {

/// A token that ends a line: NEWLINE, INDENT, DEDENT or the end of the file.
inline bool endsLine(TokenKind kind) {
  return kind == TokenKind::Newline || kind == TokenKind::EndOfFile || kind == TokenKind::Dedent ||
         kind == TokenKind::Indent;
}

/// A token after which the next statement starts: a line end, ';' or ':' (a ';' or ':' inside
/// brackets makes the lexer close them first). The parser resynchronises at one after an
/// error; completion offers statements after one.
inline bool endsStatement(TokenKind kind) {
  return endsLine(kind) || kind == TokenKind::Semicolon || kind == TokenKind::Colon;
}

/// Walks the statement from token `from` and returns the index of the token that ends it
/// (tokens.size() when none does). `visit(i, depth)` sees each token before that end, `depth`
/// being how many brackets opened inside the walk are open when it is reached (a bracket
/// stands outside itself; a closer with no opener in the walk stands at 0); a visit that
/// returns false ends the walk at `i`.
template <typename Visit>
size_t walkStatement(const std::vector<Token>& tokens, size_t from, Visit&& visit) {
  int depth = 0;
  size_t i = from;
  for (; i < tokens.size(); ++i) {
    const TokenKind k = tokens[i].kind;
    if (endsLine(k) || (depth == 0 && (k == TokenKind::Semicolon || k == TokenKind::Colon))) {
      break;
    }
    if (!visit(i, depth)) {
      break;
    }
    if (k == TokenKind::LParen || k == TokenKind::LBracket) {
      ++depth;
    } else if ((k == TokenKind::RParen || k == TokenKind::RBracket) && depth > 0) {
      --depth;
    }
  }
  return i;
}

/// The index of the token that ends the statement from token `from` (tokens.size() when none
/// does).
inline size_t statementTerminator(const std::vector<Token>& tokens, size_t from) {
  return walkStatement(tokens, from, [](size_t, int) { return true; });
}

} // namespace rcl
