#include "format/spacing.h"

namespace rcl {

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
