#pragma once
// Which tokens of one line are written with a space between them (docs/formatting.md).

#include "lexer/operands.h"

namespace rcl {

/// Whether a space separates `next` from `previous` on the same line. `previousIsUnary` says
/// `previous` is a prefix '-' or '+' (decided by the token before it, see endsOperand).
bool spaceBetween(TokenKind previous, bool previousIsUnary, TokenKind next);

} // namespace rcl
