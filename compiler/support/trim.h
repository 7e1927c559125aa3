#pragma once
// Trimming text, for the readers of line-based input (message headers, transcripts, program
// folders, an LLM's reply) and the renderers. Each caller names the characters it trims: what
// counts as blank differs (a header line keeps its '\n' out, a reply may hold them).

#include <cstddef>
#include <string_view>

namespace rcl {

/// `text` without the characters of `blanks` at its start and end: always a view into `text`
/// (all blank: the empty view at its end, never a null one), so callers may take offsets from it.
inline std::string_view trimmed(std::string_view text, std::string_view blanks) {
  const std::size_t begin = text.find_first_not_of(blanks);
  if (begin == std::string_view::npos) {
    return text.substr(text.size());
  }
  return text.substr(begin, text.find_last_not_of(blanks) - begin + 1);
}

} // namespace rcl
