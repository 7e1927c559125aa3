#pragma once
// Small text helpers of the prompt generator: strings exactly as RCL writes them, independent of
// the C++ locale, so the prompt is the same bytes everywhere. Numbers are written with
// formatNumber (support/number_format.h), NumberFormat::decimals: 0.5, 90, -1.25.

#include "lexer/units.h"

#include <string>
#include <string_view>
#include <vector>

namespace rcl::prompt {

/// `text` as an RCL string literal: "kitchen \"table\"". Characters RCL cannot escape (other
/// control characters) are dropped, so the literal always stays on one line.
std::string stringLiteral(std::string_view text);

/// A unit of the command table in words (lexer/units.h), as the prompt says it.
using rcl::unitWord;

/// "a", "a and b", "a, b and c".
std::string joinWords(const std::vector<std::string>& words,
                      std::string_view lastSeparator = " and ");

/// `text` with each element on its own line, every line prefixed by `indent`.
std::string indentLines(std::string_view text, std::string_view indent);

} // namespace rcl::prompt
