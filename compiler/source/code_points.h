#pragma once
// Code points of UTF-8 text that may hold invalid bytes (already reported by the lexer): each
// such byte counts as one code point, as SourceText's columns count it.

#include "source/source_text.h"

#include <cstddef>
#include <string_view>

namespace rcl {

/// The byte offset of code point `index` in `text` (text.size() past the end).
inline size_t codePointOffset(std::string_view text, size_t index) {
  size_t at = 0;
  for (size_t i = 0; i < index && at < text.size(); ++i) {
    const uint32_t length = utf8SequenceLength(text, at);
    at += length == 0 ? 1 : length;
  }
  return at;
}

} // namespace rcl
