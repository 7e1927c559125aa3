#pragma once
// The one writer of verification results as JSON (docs/verification-json.md describes the
// shapes): `rclc verify --format json`, the MCP tool rcl_verify, the language server's
// rcl.runtimeVerify (which adds "world" and "svg") and the repair log print verificationJson;
// `rclc run --format json` prints closedLoopJson, whose rounds are built from the same fields.
#include "api/closed_loop.h"
#include "api/verify.h"

#include <nlohmann/json.hpp>
#include <string>

namespace rcl::verifier {

/// {"status", "verified", "clearance", "minClearance", "explore", "suspendedAt", "diagnostics",
/// "robot"} of one pass;
/// "diagnostics" are allDiagnostics(compilation, result).
nlohmann::ordered_json verificationJson(const Compilation& compilation,
                                        const VerificationResult& result);

/// {"status", "reason"?, "rounds": [{"verified", "clearance", "python", "explore", "suspendedAt",
/// "said", "revealedObjects", "environmentChanged"}], "collisions", "environmentChanges",
/// "minClearance", "diagnostics", "robot"} of a closed loop.
nlohmann::ordered_json closedLoopJson(const Compilation& compilation, const LoopReport& report);

/// A JSON document as the tools print it: indented by 2, ending in a newline.
std::string jsonText(const nlohmann::ordered_json& document);

} // namespace rcl::verifier
