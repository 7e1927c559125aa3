#pragma once
// What the formatter tests format with: a text checked as "t.rcl", then formatted.

#include "format/formatter.h"
#include "pipeline/compilation.h"

#include <optional>
#include <string>

namespace rcl::test {

/// The canonical layout of `text`, or nothing when it does not format (it has errors).
inline std::optional<std::string> format(const std::string& text) {
  const Compilation compilation(SourceText("t.rcl", text));
  return formatSource(compilation);
}

} // namespace rcl::test
