#include "diagnostics/render_text.h"

#include "diagnostics/render.h"
#include "source/code_points.h"
#include "support/trim.h"

#include <algorithm>
#include <optional>

namespace rcl::render {
namespace {

struct Decoded {
  char32_t value = 0;
  uint32_t length = 1; // bytes consumed; an invalid byte is consumed alone
  bool valid = false;
};

Decoded decodeAt(std::string_view text, size_t i) {
  const Utf8Char decoded = decodeUtf8(text, i);
  if (decoded.length == 0) {
    return {0xFFFD, 1, false};
  }
  return {decoded.codePoint, decoded.length, true};
}

/// Characters that must not reach a terminal or a prompt raw: controls (they can move the
/// cursor or start escape sequences), line separators and bidirectional overrides, which make
/// shown code read differently from what it is ("trojan source").
bool unsafeToShow(char32_t c) {
  return c < 0x20 || c == 0x7F || (c >= 0x80 && c <= 0x9F) || c == 0x2028 || c == 0x2029 ||
         (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069);
}

/// Terminal cells of a printable character: a small wcwidth covering what source text holds.
uint32_t cellWidth(char32_t c) {
  const auto in = [c](char32_t lo, char32_t hi) { return c >= lo && c <= hi; };
  if (in(0x0300, 0x036F) || in(0x1AB0, 0x1AFF) || in(0x1DC0, 0x1DFF) || in(0x200B, 0x200F) ||
      in(0x20D0, 0x20FF) || in(0xFE00, 0xFE0F) || in(0xFE20, 0xFE2F) || c == 0xFEFF ||
      in(0xE0100, 0xE01EF)) {
    return 0;
  }
  if (in(0x1100, 0x115F) || in(0x2E80, 0x303E) || in(0x3041, 0x33FF) || in(0x3400, 0x4DBF) ||
      in(0x4E00, 0x9FFF) || in(0xA000, 0xA4CF) || in(0xAC00, 0xD7A3) || in(0xF900, 0xFAFF) ||
      in(0xFE30, 0xFE4F) || in(0xFF00, 0xFF60) || in(0xFFE0, 0xFFE6) || in(0x1F300, 0x1F64F) ||
      in(0x1F680, 0x1F6FF) || in(0x1F900, 0x1F9FF) || in(0x20000, 0x2FFFD) ||
      in(0x30000, 0x3FFFD)) {
    return 2;
  }
  return 1;
}

/// Start of the code point that ends just before `pos`, not before `lower`.
uint32_t stepBack(std::string_view text, uint32_t lower, uint32_t pos) {
  for (uint32_t k = 1; k <= 4 && pos >= lower + k; ++k) {
    if (utf8SequenceLength(text, pos - k) == k) {
      return pos - k;
    }
  }
  return pos - 1;
}

/// The blanks of a line that renderers trim: a line end is never inside the text they trim.
constexpr std::string_view kBlanks = " \t\f\v";

std::string_view trimView(std::string_view text) {
  return trimmed(text, kBlanks);
}

} // namespace

std::string validUtf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const uint32_t length = utf8SequenceLength(text, i);
    if (length == 0) {
      out += kReplacement;
      ++i;
    } else {
      out.append(text.substr(i, length));
      i += length;
    }
  }
  return out;
}

std::string displayText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const Decoded d = decodeAt(text, i);
    if (d.valid && (d.value == '\n' || d.value == '\r' || d.value == '\t')) {
      out += ' ';
    } else if (!d.valid || unsafeToShow(d.value)) {
      out += kReplacement;
    } else {
      out.append(text.substr(i, d.length));
    }
    i += d.length;
  }
  return out;
}

TextRange clampRange(const SourceText& source, TextRange range) {
  const uint32_t begin = std::min(range.begin, source.size());
  const uint32_t end = std::min(std::max(range.end, begin), source.size());
  return {begin, end};
}

LineColumn PositionMap::at(uint32_t offset) {
  offset = std::min(offset, source_.size());
  const uint32_t line0 = source_.lineOf(offset);
  const Cursor* best = nullptr;
  for (const Cursor& c : cursors_) {
    if (c.line0 == line0 && c.offset <= offset && (best == nullptr || c.offset > best->offset)) {
      best = &c;
    }
  }
  Cursor cursor = best != nullptr ? *best : Cursor{line0, source_.columnOneOffset(line0), 1};
  const std::string& text = source_.text();
  while (cursor.offset < offset) {
    const uint32_t length = utf8SequenceLength(text, cursor.offset);
    cursor.offset += length == 0 ? 1 : length;
    ++cursor.column;
  }
  // Keep several positions: begins and ends of overlapping ranges interleave.
  if (best == nullptr || best->offset != cursor.offset) {
    cursors_[next_] = cursor;
    next_ = (next_ + 1) % std::size(cursors_);
  }
  return {line0 + 1, cursor.column};
}

std::string fragmentOf(const SourceText& source, TextRange range) {
  range = clampRange(source, range);
  const std::string_view text = source.text();
  const uint32_t line0 = source.lineOf(range.begin);
  const uint32_t lineStart = source.lineStart(line0);
  const uint32_t lineEnd = source.lineEnd(line0);
  const uint32_t visibleEnd = std::min(range.end, lineEnd);

  if (range.begin < visibleEnd) {
    const std::string_view visible = text.substr(range.begin, visibleEnd - range.begin);
    const size_t kept = codePointOffset(visible, kMaxFragmentCodePoints);
    const bool spansLines = range.end > lineEnd && source.lineOf(range.end - 1) != line0;
    std::string out = validUtf8(visible.substr(0, kept));
    if (kept < visible.size() || spansLines) {
      out += " ...";
    }
    return out;
  }

  // An empty range: the line up to it, trimmed, keeping the end when it is long.
  const uint32_t upTo = std::min(range.begin, lineEnd);
  const std::string_view before = trimView(text.substr(lineStart, upTo - lineStart));
  const auto beforeStart = static_cast<uint32_t>(before.data() - text.data());
  uint32_t from = beforeStart + static_cast<uint32_t>(before.size());
  uint32_t count = 0;
  while (from > beforeStart && count < kMaxFragmentCodePoints) {
    from = stepBack(text, beforeStart, from);
    ++count;
  }
  std::string out = from > beforeStart ? "... " : "";
  out += validUtf8(text.substr(from, beforeStart + before.size() - from));
  return out;
}

LineExcerpt excerptLine(const SourceText& source, TextRange range, const ExcerptOptions& options) {
  range = clampRange(source, range);
  const std::string_view text = source.text();
  LineExcerpt excerpt;
  excerpt.line0 = source.lineOf(range.begin);
  const uint32_t lineStart = source.lineStart(excerpt.line0);
  const uint32_t lineEnd = source.lineEnd(excerpt.line0);
  const uint32_t begin = std::min(range.begin, lineEnd);
  const uint32_t end = std::clamp(range.end, begin, lineEnd);

  struct Emitted {
    std::string text;
    uint32_t caretStart = 0;
    uint32_t caretEnd = 0;
    bool cut = false;
  };
  // Shows [from, lineEnd) until maxCells cells are used.
  const auto emit = [&](uint32_t from) {
    Emitted out;
    std::optional<uint32_t> caretStart;
    std::optional<uint32_t> caretEnd;
    uint32_t cells = 0;
    uint32_t pos = from;
    while (pos < lineEnd) {
      if (!caretStart && pos >= begin) {
        caretStart = cells;
      }
      if (!caretEnd && pos >= end) {
        caretEnd = cells;
      }
      const Decoded d = decodeAt(text, pos);
      std::string_view shown = text.substr(pos, d.length);
      uint32_t width = 1;
      std::string spaces;
      if (d.valid && d.value == '\t') {
        width = options.tabWidth == 0 ? 1 : options.tabWidth - cells % options.tabWidth;
        spaces.assign(width, ' ');
        shown = spaces;
      } else if (!d.valid || unsafeToShow(d.value)) {
        shown = kReplacement;
      } else {
        width = cellWidth(d.value);
      }
      if (cells + width > options.maxCells) {
        out.cut = true;
        break;
      }
      out.text.append(shown);
      cells += width;
      pos += d.length;
    }
    out.caretStart = caretStart.value_or(cells);
    out.caretEnd = caretEnd.value_or(cells);
    return out;
  };

  Emitted shown = emit(lineStart);
  bool cutLeft = false;
  if (shown.cut) {
    // Too wide: start a third of the window before the range.
    uint32_t from = begin;
    for (uint32_t n = 0; n < options.maxCells / 3 && from > lineStart; ++n) {
      from = stepBack(text, lineStart, from);
    }
    cutLeft = from > lineStart;
    shown = emit(from);
  }
  const uint32_t lead = cutLeft ? 3 : 0;
  excerpt.text = (cutLeft ? "..." : "") + shown.text + (shown.cut ? "..." : "");
  excerpt.caretColumn = lead + shown.caretStart;
  excerpt.caretWidth = std::max<uint32_t>(1, shown.caretEnd - shown.caretStart);
  return excerpt;
}

std::vector<const Diagnostic*> sortedView(const std::vector<Diagnostic>& diagnostics) {
  std::vector<const Diagnostic*> view;
  view.reserve(diagnostics.size());
  for (const Diagnostic& d : diagnostics) {
    view.push_back(&d);
  }
  std::stable_sort(view.begin(), view.end(),
                   [](const Diagnostic* a, const Diagnostic* b) { return comesBefore(*a, *b); });
  return view;
}

namespace {

/// Quoted text for a fix description: escapes for line breaks and tabs, cut when long.
std::string quoted(std::string_view text) {
  constexpr uint32_t kMaxCodePoints = 60;
  const size_t kept = codePointOffset(text, kMaxCodePoints);
  std::string escaped;
  for (const char c : text.substr(0, kept)) {
    if (c == '\n') {
      escaped += "\\n";
    } else if (c == '\r') {
      escaped += "\\r";
    } else if (c == '\t') {
      escaped += "\\t";
    } else {
      escaped += c;
    }
  }
  std::string out = "'" + displayText(escaped);
  if (kept < text.size()) {
    out += "...";
  }
  return out + "'";
}

} // namespace

std::string describeFix(const SourceText& source, const FixIt& fix) {
  const TextRange range = clampRange(source, fix.range);
  if (range.empty()) {
    // "slam;\n    " puts a statement on a line of its own: say so rather than show "\n".
    const size_t lineBreak = fix.newText.find('\n');
    const uint32_t lineStart = source.lineStart(source.lineOf(range.begin));
    const bool atLineStart =
        source.slice({lineStart, range.begin}).find_first_not_of(" \t") == std::string_view::npos;
    if (atLineStart && lineBreak != std::string::npos && lineBreak > 0 &&
        fix.newText.find_first_not_of(" \t", lineBreak + 1) == std::string::npos) {
      return "insert " + quoted(std::string_view(fix.newText).substr(0, lineBreak)) +
             " on a line of its own";
    }
    return "insert " + quoted(fix.newText);
  }
  const std::string_view old = source.slice(range);
  if (fix.newText.empty()) {
    return "remove " + quoted(old);
  }
  return "replace " + quoted(old) + " with " + quoted(fix.newText);
}

std::string sentence(std::string_view text) {
  text = trimView(text);
  std::string out(text);
  // A text that ends in code ("e.g. goto 1, 4, 90;") gets no '.', which a model might copy.
  if (!out.empty() && std::string_view(".!?;:").find(out.back()) == std::string_view::npos) {
    out += '.';
  }
  return out;
}

std::string countOf(uint64_t count, std::string_view singular, std::string_view plural) {
  return std::to_string(count) + " " + std::string(count == 1 ? singular : plural);
}

std::string trim(std::string_view text) {
  return std::string(trimView(text));
}

} // namespace rcl::render

namespace rcl {

std::string diagnosticFragment(const SourceText& source, const Diagnostic& diagnostic) {
  return render::fragmentOf(source, diagnostic.range);
}

} // namespace rcl
