#pragma once
// Text helpers the renderers share (not part of the public API): UTF-8 repair, display-safe
// text, positions, fragments, windows of long lines and wording common to several formats.

#include "diagnostics/diagnostic.h"
#include "source/source_text.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rcl::render {

inline constexpr std::string_view kReplacement = "\xEF\xBF\xBD"; // U+FFFD

/// `text` as valid UTF-8: every byte that does not begin a valid sequence becomes U+FFFD, one
/// per byte, so a repaired line has as many code points as SourceText counts columns.
std::string validUtf8(std::string_view text);

/// `text` fit for a terminal or a prompt, on one line: valid UTF-8, line breaks and tabs as
/// spaces, other control and bidirectional-override characters as U+FFFD.
std::string displayText(std::string_view text);

/// The range clamped to the text: begin <= end <= size.
TextRange clampRange(const SourceText& source, TextRange range);

/// SourceText::lineColumn with memory: a renderer asks for offsets that mostly grow within a
/// line, so continuing from an earlier answer avoids rescanning a long line for every
/// diagnostic on it (1000 diagnostics on a 1 MB line stay linear). Gives exactly what
/// lineColumn gives.
class PositionMap {
public:
  explicit PositionMap(const SourceText& source) : source_(source) {}
  LineColumn at(uint32_t offset);

private:
  struct Cursor {
    uint32_t line0 = UINT32_MAX;
    uint32_t offset = 0; // a code point boundary reached by stepping from the line start
    uint32_t column = 1;
  };
  const SourceText& source_;
  Cursor cursors_[4];
  uint32_t next_ = 0;
};

/// The fragment rules of render.h.
std::string fragmentOf(const SourceText& source, TextRange range);

/// A window of one source line, ready to show, with where the range falls in it.
struct LineExcerpt {
  std::string text;         // display-safe, tabs expanded, "..." where cut
  uint32_t caretColumn = 0; // 0-based cell where the range starts in `text`
  uint32_t caretWidth = 1;  // cells the range covers on this line (at least 1)
  uint32_t line0 = 0;
};

struct ExcerptOptions {
  uint32_t maxCells = 120;
  uint32_t tabWidth = 4; // 0: a tab shows as one space
};

/// The line holding range.begin, cut to maxCells around the range when it is longer. The range
/// is taken on that line only (a longer range ends at the line's end).
LineExcerpt excerptLine(const SourceText& source, TextRange range, const ExcerptOptions& options);

/// Pointers to `diagnostics` in sortDiagnostics order.
std::vector<const Diagnostic*> sortedView(const std::vector<Diagnostic>& diagnostics);

/// A fix-it in words: "insert ';'", "replace 'graps' with 'grasp'", "remove ','".
std::string describeFix(const SourceText& source, const FixIt& fix);

/// `text`, trimmed, as a sentence: a '.' is added unless it ends in '.', '!', '?', ';' or ':'.
std::string sentence(std::string_view text);

/// "1 error", "2 errors".
std::string countOf(uint64_t count, std::string_view singular, std::string_view plural);

std::string trim(std::string_view text);

} // namespace rcl::render
