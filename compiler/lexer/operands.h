#pragma once
// Which tokens end an operand. The lexer asks to tell `//` floor division from a comment,
// the formatter to tell a binary '-' from a unary one, and the server to offer operators
// after a value rather than the start of an expression.

#include "lexer/token.h"

namespace rcl {

/// A token that can end an operand (`x`, `3`, `"a"`, `)`, `]`, `True`, `get_objects`): after
/// one, '-' and '+' are binary, '[' indexes and `//` divides; what follows is an operator.
inline bool endsOperand(TokenKind kind) {
  switch (kind) {
  case TokenKind::Identifier:
  case TokenKind::Number:
  case TokenKind::String:
  case TokenKind::True:
  case TokenKind::False:
  case TokenKind::RParen:
  case TokenKind::RBracket:
  case TokenKind::Query0: // `get_objects` is a whole primary without its optional "()"
    return true;
  default:
    return false;
  }
}

} // namespace rcl
