#pragma once
// Inlay hints: the parameter names of the pose commands (`goto x: 1, y: 2, yaw: 90`), whose
// three numbers are easy to mix up, and the inferred type after each variable's first
// assignment (`objs: list = get_objects;`).

#include "pipeline/compilation.h"

#include <cstdint>
#include <string>
#include <vector>

namespace rcl::lsp {

enum class InlayHintKind { Type, Parameter };

struct InlayHintInfo {
  uint32_t offset = 0; // shown before the character at this offset
  std::string label;   // "x:", ": number"
  InlayHintKind kind = InlayHintKind::Parameter;
};

/// Hints inside `range`, in text order.
std::vector<InlayHintInfo> inlayHints(const Compilation& unit, TextRange range);

} // namespace rcl::lsp
