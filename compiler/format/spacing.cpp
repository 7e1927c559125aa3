#include "format/spacing.h"

namespace rcl {

bool endsOperand(TokenKind kind) {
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

bool spaceBetween(TokenKind previous, bool previousIsUnary, TokenKind next) {
  switch (next) {
  case TokenKind::Comma:
  case TokenKind::Semicolon:
  case TokenKind::Colon:
  case TokenKind::RParen:
  case TokenKind::RBracket:
    return false;
  default:
    break;
  }
  if (previous == TokenKind::LParen || previous == TokenKind::LBracket || previousIsUnary) {
    return false;
  }
  if (next == TokenKind::LParen) {
    // The parentheses of a call are part of it: `slam()`, `get_objects()`, `get_position(x)`.
    // After a command that takes arguments they open an expression: `forward (3);`.
    return previous != TokenKind::Command0 && previous != TokenKind::Query0 &&
           previous != TokenKind::Query1;
  }
  if (next == TokenKind::LBracket) {
    return !endsOperand(previous); // `a[i]` indexes; `x = [1, 2]` is a list
  }
  return true;
}

} // namespace rcl
