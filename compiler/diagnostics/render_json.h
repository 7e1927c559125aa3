#pragma once
// The JSON forms of render.h as objects, for code that embeds diagnostics in a bigger document
// (the verifier's JSON output, the language server). The shapes and rules are the ones
// documented in render.h; ordered_json keeps the keys in the documented order (it converts
// implicitly to nlohmann::json).

#include "diagnostics/render.h"

#include <nlohmann/json.hpp>
#include <vector>

namespace rcl {

/// One entry of "diagnostics": {"phase", "severity", "code", "line", ...}.
nlohmann::ordered_json diagnosticToJson(const SourceText& source, const Diagnostic& diagnostic);

/// {"file", "diagnostics": [...] (sorted), "omitted"?}.
nlohmann::ordered_json fileToJson(const FileDiagnostics& file);

/// One file: fileToJson; otherwise {"files": [...]}.
nlohmann::ordered_json filesToJson(const std::vector<FileDiagnostics>& files);

/// The SARIF 2.1.0 log of renderSarif.
nlohmann::ordered_json sarifLog(const std::vector<FileDiagnostics>& files,
                                const SarifOptions& options);

} // namespace rcl
