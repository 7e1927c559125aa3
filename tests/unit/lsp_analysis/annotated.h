#pragma once
// Test sources with marked places, as clangd's Annotations: `^` marks a point, `[[` and `]]`
// a range. `^` is not an RCL character, so markers cannot clash with the program text.

#include "pipeline/compilation.h"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace rcl::lsp::testing {

struct Annotated {
  std::string code;
  std::vector<uint32_t> points;
  std::vector<TextRange> ranges;

  explicit Annotated(std::string_view marked) {
    std::vector<uint32_t> open;
    for (size_t i = 0; i < marked.size(); ++i) {
      if (marked[i] == '^') {
        points.push_back(static_cast<uint32_t>(code.size()));
      } else if (marked.substr(i, 2) == "[[") {
        open.push_back(static_cast<uint32_t>(code.size()));
        ++i;
      } else if (marked.substr(i, 2) == "]]" && !open.empty()) {
        ranges.push_back({open.back(), static_cast<uint32_t>(code.size())});
        open.pop_back();
        ++i;
      } else {
        code += marked[i];
      }
    }
  }
  uint32_t point(size_t i = 0) const { return points.at(i); }
  TextRange range(size_t i = 0) const { return ranges.at(i); }
};

inline std::unique_ptr<Compilation> compile(const std::string& code) {
  return std::make_unique<Compilation>(SourceText("test.rcl", code));
}

/// `code` with every edit applied (ranges into the original; non-overlapping).
inline std::string applyEdits(std::string code,
                              std::vector<std::pair<TextRange, std::string>> edits) {
  std::sort(edits.begin(), edits.end(),
            [](const auto& a, const auto& b) { return a.first.begin > b.first.begin; });
  for (const auto& [range, text] : edits) {
    code.replace(range.begin, range.size(), text);
  }
  return code;
}

inline bool hasCode(const Compilation& unit, std::string_view code) {
  for (const Diagnostic& d : unit.diagnostics()) {
    if (d.code == code) {
      return true;
    }
  }
  return false;
}

} // namespace rcl::lsp::testing
