#pragma once
// Units LLMs write after numbers (`0.5m`, `90deg`, `2 meters`, `30 seconds`). RCL numbers have
// none: distances are metres, angles degrees, times seconds. The lexer uses this table for a
// unit glued to a number (L003), the parser for a unit written as a word after one (S001); both
// offer the plain number in RCL's unit as the fix.

#include <string>
#include <string_view>

namespace rcl {

struct NumberUnit {
  std::string_view name; // as written, lower case: "cm", "meters"
  double factor;         // the RCL value is the written value times this
  std::string_view what; // "distances are plain numbers in metres"
  bool radians;          // the conversion needs rounding (to 2 decimals)
};

/// The unit named `word`, or nullptr. Words compare ignoring case ("Meters"); the one- and
/// two-letter units only in lower case, since "1M" may mean a million.
const NumberUnit* numberUnit(std::string_view word);

/// A unit of the command table in words: m -> metres, deg -> degrees, s -> seconds (any other
/// as it is written). The prompt and the range messages say units this way.
std::string unitWord(std::string_view unit);

} // namespace rcl
