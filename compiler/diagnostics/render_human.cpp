// The terminal renderer (render.h, "Terminal").

#include "diagnostics/render.h"
#include "diagnostics/render_text.h"

#include <algorithm>

namespace rcl {
namespace {

namespace ansi {
constexpr std::string_view kReset = "\033[0m";
constexpr std::string_view kBold = "\033[1m";
constexpr std::string_view kRed = "\033[1;31m";
constexpr std::string_view kMagenta = "\033[1;35m";
constexpr std::string_view kCyan = "\033[1;36m";
constexpr std::string_view kGreen = "\033[1;32m";
} // namespace ansi

class HumanWriter {
public:
  HumanWriter(const SourceText& source, const HumanRenderOptions& options, std::string& out)
      : source_(source), positions_(source), options_(options), out_(out),
        path_(render::displayText(source.path())) {}

  void diagnostic(const Diagnostic& d) {
    std::string_view style = ansi::kCyan;
    std::string label = "info";
    if (d.severity == Severity::Error) {
      style = ansi::kRed;
      label = "error";
    } else if (d.severity == Severity::Warning) {
      style = ansi::kMagenta;
      label = "warning";
    }
    if (!d.code.empty()) {
      label += "[" + render::displayText(d.code) + "]";
    }
    header(d.range, label, style, d.message);
    snippet(d.range);
    if (!d.hint.empty()) {
      out_ += "  " + paint(ansi::kCyan, "hint:") + " " + render::displayText(d.hint) + "\n";
    }
    const uint32_t begin = render::clampRange(source_, d.range).begin;
    for (const FixIt& fix : d.fixes) {
      std::string where;
      const uint32_t fixBegin = render::clampRange(source_, fix.range).begin;
      if (fixBegin != begin) {
        const LineColumn at = positions_.at(fixBegin);
        where = " at " + std::to_string(at.line) + ":" + std::to_string(at.column);
      }
      out_ += "  " + paint(ansi::kGreen, "fix:") + " " + render::describeFix(source_, fix) + where +
              "\n";
    }
    for (const RelatedLocation& related : d.related) {
      header(related.range, "note", ansi::kCyan, related.message);
      snippet(related.range);
    }
  }

  /// The line that stands for what a DiagnosticCap dropped. It has no position (and so no
  /// source line): editors' problem matchers should not jump anywhere for it.
  void omitted(const DiagnosticCounts& counts) {
    const Diagnostic d = tooManyDiagnostics(source_, counts);
    out_ += paint(ansi::kBold, path_ + ":") + " " + paint(ansi::kCyan, "info[" + d.code + "]:") +
            " " + paint(ansi::kBold, d.message) + "\n";
  }

private:
  std::string paint(std::string_view style, std::string_view text) const {
    if (!options_.color) {
      return std::string(text);
    }
    return std::string(style) + std::string(text) + std::string(ansi::kReset);
  }

  void header(TextRange range, std::string_view label, std::string_view style,
              std::string_view message) {
    const LineColumn at = positions_.at(render::clampRange(source_, range).begin);
    out_ += paint(ansi::kBold,
                  path_ + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ":");
    out_ += " " + paint(style, std::string(label) + ":");
    out_ += " " + paint(ansi::kBold, render::displayText(message)) + "\n";
  }

  void snippet(TextRange range) {
    const render::LineExcerpt excerpt =
        render::excerptLine(source_, range, {options_.maxLineWidth, options_.tabWidth});
    const std::string number = std::to_string(excerpt.line0 + 1);
    const size_t width = std::max<size_t>(4, number.size());
    out_ += std::string(width - number.size(), ' ') + number + " |";
    if (!excerpt.text.empty()) {
      out_ += " " + excerpt.text;
    }
    out_ += "\n";
    std::string caret = "^" + std::string(excerpt.caretWidth - 1, '~');
    out_ += std::string(width, ' ') + " | " + std::string(excerpt.caretColumn, ' ') +
            paint(ansi::kGreen, caret) + "\n";
  }

  const SourceText& source_;
  render::PositionMap positions_;
  const HumanRenderOptions& options_;
  std::string& out_;
  std::string path_;
};

/// Renders one file without a summary; returns what it counted (kept and omitted).
DiagnosticCounts renderFile(const FileDiagnostics& file, const HumanRenderOptions& options,
                            std::string& out) {
  HumanWriter writer(file.source, options, out);
  for (const Diagnostic* d : render::sortedView(file.diagnostics)) {
    writer.diagnostic(*d);
  }
  if (file.omitted.total() > 0) {
    writer.omitted(file.omitted);
  }
  DiagnosticCounts counts = countDiagnostics(file.diagnostics);
  counts += file.omitted;
  return counts;
}

} // namespace

std::string renderHumanSummary(const DiagnosticCounts& counts, bool color) {
  std::string text;
  if (counts.errors > 0) {
    text = render::countOf(counts.errors, "error", "errors");
  }
  if (counts.warnings > 0) {
    text += (text.empty() ? "" : ", ") + render::countOf(counts.warnings, "warning", "warnings");
  }
  if (text.empty()) {
    return "";
  }
  text += " generated.";
  if (color) {
    text = std::string(ansi::kBold) + text + std::string(ansi::kReset);
  }
  return text + "\n";
}

std::string renderHumanFiles(const std::vector<FileDiagnostics>& files,
                             const HumanRenderOptions& options) {
  std::string out;
  DiagnosticCounts total;
  for (const FileDiagnostics& file : files) {
    total += renderFile(file, options, out);
  }
  if (options.summary) {
    out += renderHumanSummary(total, options.color);
  }
  return out;
}

std::string renderHuman(const FileDiagnostics& file, const HumanRenderOptions& options) {
  return renderHumanFiles({file}, options);
}

std::string renderHuman(const SourceText& source, const std::vector<Diagnostic>& diagnostics,
                        const HumanRenderOptions& options) {
  return renderHuman(FileDiagnostics{source, diagnostics}, options);
}

} // namespace rcl
