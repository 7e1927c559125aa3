#pragma once
// The hostile program texts of issue 8, by size, shared by the hostile tests (which assert what
// each one leads to, and that the work it costs grows linearly between two sizes) and the
// hostile rows of the benchmark table (tests/bench/hostile, which time them).

#include <cstddef>
#include <string>

namespace rcl {
class Compilation;
}

namespace rcl::hostile {

inline constexpr size_t kMiB = size_t{1} << 20;

/// The codes of every diagnostic, space-separated, in order.
std::string codesOf(const Compilation& c);

/// `x = 1 + 1 + …;` with `additions` additions on one line, then `say x;`.
std::string additionsLine(size_t additions);
/// `x = ((…(1)…));` nested `depth` deep, then `say x;`.
std::string nestedParentheses(size_t depth);
/// A list nested `depth` deep, `depth` unary minuses and `depth + 1` nots, then a say of each.
std::string nestedListsNotsAndMinuses(size_t depth);
/// An if with `arms - 1` elif arms and an else; x selects arm `arms - 3456`.
std::string elifArms(size_t arms);
/// `depth` ifs (or whiles), each indented one space more than the last, around one say.
std::string nestedBlocks(size_t depth, const std::string& keyword);
/// `line` repeated `count` times.
std::string repeatedLines(const std::string& line, size_t count);
/// `a_000000 = 1;` … for `names` names, then `say b_000000;` … for as many misspellings.
std::string namesAndMisspellings(size_t names);
/// `s = "ab";` and then `s = s + s;` `times` times, then a comparison of s.
std::string doublingString(size_t times);
/// A 2000-byte s, then `t = s + s;` `count` times.
std::string concatenations(size_t count);

} // namespace rcl::hostile
