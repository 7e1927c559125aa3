#pragma once
// A source file held as UTF-8 bytes with a line index.
//
// Every position inside the compiler is a byte offset into `text()`. People and LLMs see
// 1-based lines and 1-based columns counted in Unicode code points (spec section 1); the
// language server converts to UTF-16 or UTF-8 code units. All of those conversions live here
// so no consumer counts columns on its own.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rcl {

/// A half-open byte range [begin, end) into a SourceText.
struct TextRange {
  uint32_t begin = 0;
  uint32_t end = 0;

  uint32_t size() const { return end - begin; }
  bool empty() const { return begin == end; }
  bool contains(uint32_t offset) const { return offset >= begin && offset < end; }
  friend bool operator==(const TextRange&, const TextRange&) = default;
};

/// 1-based line and 1-based column counted in code points.
struct LineColumn {
  uint32_t line = 1;
  uint32_t column = 1;
  friend bool operator==(const LineColumn&, const LineColumn&) = default;
};

class SourceText {
public:
  SourceText() : SourceText("", "") {}
  /// `path` is how the file is named in diagnostics ("-" or "<stdin>" for standard input).
  SourceText(std::string path, std::string text);

  const std::string& path() const { return path_; }
  const std::string& text() const { return text_; }
  uint32_t size() const { return static_cast<uint32_t>(text_.size()); }

  /// Number of lines; a file ending in a newline does not get an extra empty line.
  uint32_t lineCount() const { return static_cast<uint32_t>(lineStarts_.size()); }
  /// Byte offset of the first byte of 0-based line `line0`.
  uint32_t lineStart(uint32_t line0) const { return lineStarts_[line0]; }
  /// Byte offset one past the last byte of 0-based line `line0`, excluding "\n" or "\r\n".
  uint32_t lineEnd(uint32_t line0) const;
  /// The text of 0-based line `line0` without its line terminator.
  std::string_view lineText(uint32_t line0) const;
  /// The byte offset of column 1 of 0-based line `line0`: the line start, or just after a
  /// UTF-8 BOM on the first line (the spec says a BOM is ignored).
  uint32_t columnOneOffset(uint32_t line0) const;
  /// 0-based line holding `offset` (an offset equal to size() belongs to the last line).
  uint32_t lineOf(uint32_t offset) const;

  /// 1-based line and code-point column of a byte offset. Invalid UTF-8 bytes count one column
  /// each, matching how the lexer reports them.
  LineColumn lineColumn(uint32_t offset) const;
  /// The inverse: byte offset of a 1-based line and code-point column, clamped to the line.
  uint32_t offsetOf(LineColumn position) const;

  /// Code units of `offset` within its line in UTF-16 (astral characters count 2).
  uint32_t utf16Column(uint32_t offset) const;
  /// Byte offset of a 0-based line and UTF-16 column, clamped to the line; a column inside a
  /// surrogate pair snaps to the start of that character.
  uint32_t offsetOfUtf16(uint32_t line0, uint32_t utf16Column) const;

  std::string_view slice(TextRange range) const;

private:
  std::string path_;
  std::string text_;
  std::vector<uint32_t> lineStarts_;
};

/// Length in bytes of the UTF-8 sequence starting at `text[i]`, or 0 when the bytes there are
/// not a valid, shortest-form UTF-8 encoding of a scalar value.
uint32_t utf8SequenceLength(std::string_view text, size_t i);

} // namespace rcl
