#pragma once
// A re2c-generated scanner for RCL's token classes (identifiers and keywords, numbers, strings,
// operators, whitespace, comments), without indentation, bracket tracking or error recovery:
// the best case for re2c, to compare with the hand-written rcl::lex on the same text.

#include "lexer/token.h"

#include <string>
#include <vector>

namespace rcl::bench {

/// Appends the tokens of `text` to `out` (NEWLINE for every line end, no INDENT/DEDENT);
/// characters outside the token classes are skipped. `text` must be NUL-terminated, which a
/// std::string is.
void re2cScan(const std::string& text, std::vector<Token>& out);

} // namespace rcl::bench
