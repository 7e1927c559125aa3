#pragma once
// Hover: a command's documentation from the command table (syntax, argument types, units and
// ranges, prerequisites, example), or a variable's inferred type and where it is defined.

#include "pipeline/compilation.h"

#include <cstdint>
#include <optional>
#include <string>

namespace rcl::lsp {

struct HoverInfo {
  std::string markdown;
  TextRange range; // the word hovered
};

std::optional<HoverInfo> hover(const Compilation& unit, uint32_t offset);

/// The Markdown documentation of a command, shared with completion.
std::string commandDocumentation(const CommandInfo& command);

} // namespace rcl::lsp
