#pragma once
// RCL values as Python 3 source text. Everything returned is printable ASCII, so no RCL text can
// end a literal early, open a comment or reach the Python tokenizer as anything but a constant.

#include <string>
#include <string_view>

namespace rcl {

/// A Python float for `value`, spelt as Python's own repr() spells it: the shortest digits that
/// read back as the same double, fixed notation with ".0" for whole numbers ("1.0", "0.25",
/// "1000000.0"), exponent notation only from 1e16 up or below 1e-4 ("1e+16", "1.5e-05"), so the
/// literal is always a float and never an int. +infinity is "1e999" (Python reads it as inf); a
/// negative value is the expression "(-1.5)". NaN has no literal: the result is empty.
std::string pythonFloatLiteral(double value);

/// A double-quoted Python str literal holding `utf8`, decoded as UTF-8. Only printable ASCII
/// appears between the quotes: `\` and `"` are escaped, LF, TAB and CR become \n \t \r, other
/// code points below U+0100 \xNN, the rest of the BMP \uNNNN and astral ones \UNNNNNNNN. A byte
/// that starts no valid UTF-8 sequence (the lexer has already reported it) becomes U+FFFD.
std::string pythonStringLiteral(std::string_view utf8);

} // namespace rcl
