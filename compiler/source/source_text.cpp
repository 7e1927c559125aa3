#include "source/source_text.h"

#include <algorithm>
#include <cstring>

namespace rcl {

uint32_t utf8SequenceLength(std::string_view text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) {
    return 1;
  }
  uint32_t length = 0;
  uint32_t codePoint = 0;
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    length = 2;
    codePoint = b0 & 0x1F;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    length = 3;
    codePoint = b0 & 0x0F;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    length = 4;
    codePoint = b0 & 0x07;
  } else {
    return 0;
  }
  if (i + length > text.size()) {
    return 0;
  }
  for (uint32_t k = 1; k < length; ++k) {
    const unsigned char b = byte(i + k);
    if ((b & 0xC0) != 0x80) {
      return 0;
    }
    codePoint = (codePoint << 6) | (b & 0x3F);
  }
  // Reject overlong forms, surrogates and values past U+10FFFF.
  if ((length == 3 && codePoint < 0x800) || (length == 4 && codePoint < 0x10000) ||
      (codePoint >= 0xD800 && codePoint <= 0xDFFF) || codePoint > 0x10FFFF) {
    return 0;
  }
  return length;
}

SourceText::SourceText(std::string path, std::string text)
    : path_(std::move(path)), text_(std::move(text)) {
  lineStarts_.reserve(text_.size() / 32 + 1); // a guess; lines of real programs are ~30 bytes
  lineStarts_.push_back(0);
  // memchr rather than a byte loop: this runs on every keystroke in the editor.
  const char* const begin = text_.data();
  const char* const end = begin + text_.size();
  for (const char* p = begin; p < end;) {
    const auto* newline =
        static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
    if (newline == nullptr || newline + 1 >= end) {
      break;
    }
    lineStarts_.push_back(static_cast<uint32_t>(newline + 1 - begin));
    p = newline + 1;
  }
}

uint32_t SourceText::lineEnd(uint32_t line0) const {
  uint32_t end = line0 + 1 < lineStarts_.size() ? lineStarts_[line0 + 1] : size();
  if (end > lineStarts_[line0] && text_[end - 1] == '\n') {
    --end;
  }
  if (end > lineStarts_[line0] && text_[end - 1] == '\r') {
    --end;
  }
  return end;
}

std::string_view SourceText::lineText(uint32_t line0) const {
  return std::string_view(text_).substr(lineStart(line0), lineEnd(line0) - lineStart(line0));
}

uint32_t SourceText::lineOf(uint32_t offset) const {
  auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
  return static_cast<uint32_t>(it - lineStarts_.begin()) - 1;
}

namespace {
uint32_t columnStart(const std::string& text, uint32_t line0, uint32_t lineStart) {
  return line0 == 0 && text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : lineStart;
}
} // namespace

uint32_t SourceText::columnOneOffset(uint32_t line0) const {
  return columnStart(text_, line0, lineStarts_[line0]);
}

LineColumn SourceText::lineColumn(uint32_t offset) const {
  offset = std::min(offset, size());
  const uint32_t line0 = lineOf(offset);
  uint32_t column = 1;
  for (uint32_t i = std::min(offset, columnStart(text_, line0, lineStarts_[line0])); i < offset;) {
    const uint32_t length = utf8SequenceLength(text_, i);
    i += length == 0 ? 1 : length;
    ++column;
  }
  return {line0 + 1, column};
}

uint32_t SourceText::offsetOf(LineColumn position) const {
  if (position.line == 0) {
    return 0;
  }
  if (position.line > lineCount()) {
    return size();
  }
  const uint32_t line0 = position.line - 1;
  const uint32_t end = lineEnd(line0);
  uint32_t i = std::min(end, columnStart(text_, line0, lineStarts_[line0]));
  for (uint32_t column = 1; column < position.column && i < end; ++column) {
    const uint32_t length = utf8SequenceLength(text_, i);
    i += length == 0 ? 1 : length;
  }
  return std::min(i, end);
}

uint32_t SourceText::utf16Column(uint32_t offset) const {
  offset = std::min(offset, size());
  const uint32_t line0 = lineOf(offset);
  uint32_t units = 0;
  for (uint32_t i = std::min(offset, columnStart(text_, line0, lineStarts_[line0])); i < offset;) {
    const uint32_t length = utf8SequenceLength(text_, i);
    units += length == 4 ? 2 : 1;
    i += length == 0 ? 1 : length;
  }
  return units;
}

uint32_t SourceText::offsetOfUtf16(uint32_t line0, uint32_t utf16Column) const {
  if (line0 >= lineCount()) {
    return size();
  }
  const uint32_t end = lineEnd(line0);
  uint32_t i = std::min(end, columnStart(text_, line0, lineStarts_[line0]));
  uint32_t units = 0;
  while (i < end) {
    const uint32_t length = utf8SequenceLength(text_, i);
    const uint32_t width = length == 4 ? 2 : 1;
    if (units + width > utf16Column) {
      break;
    }
    units += width;
    i += length == 0 ? 1 : length;
  }
  return i;
}

std::string_view SourceText::slice(TextRange range) const {
  const uint32_t begin = std::min(range.begin, size());
  const uint32_t end = std::min(std::max(range.end, begin), size());
  return std::string_view(text_).substr(begin, end - begin);
}

} // namespace rcl
