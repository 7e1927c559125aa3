#pragma once
// The inverse of render_json.h's diagnosticToJson: a diagnostic read back from its JSON form,
// given the same source text it was written against. The language server reads the runtime
// diagnostics of rcl.runtimeVerify this way from the verification JSON that rclc-world prints
// (lsp/server/runtime_verify.h). Lines and code-point columns map back to the byte offsets
// they were written from (SourceText::offsetOf); "fragment" is derived, so it is not read.

#include "diagnostics/diagnostic.h"

#include <nlohmann/json.hpp>

namespace rcl {

/// Throws std::runtime_error (or nlohmann's json::exception for a member of the wrong type)
/// when `json` is not a diagnostic in that form.
Diagnostic diagnosticFromJson(const SourceText& source, const nlohmann::ordered_json& json);

} // namespace rcl
