#pragma once
// The JSON of one verification pass, as `rclc verify --format json` prints it and the language
// server's rcl.runtimeVerify returns it:
//   {"status": "complete|suspended|error", "verified": [lines], "explore": [{"x", "y", "yaw",
//    "line"}], "suspendedAt": {"line", "column", "reason", "kind"} | null, "diagnostics": [...],
//    "robot": {"x", "y", "yaw", "holding"}}
// "verified" lists the 1-based line of each verified step in execution order (a loop body's
// lines repeat); "yaw" is in degrees; "diagnostics" holds the compile diagnostics and the
// runtime ones, sorted, in the form of `rclc check --format json`.
#include "runtime/verification.h"

#include <nlohmann/json.hpp>
#include <vector>

namespace rcl::verifier {

nlohmann::ordered_json verificationToJson(const SourceText& source,
                                          const VerificationResult& result,
                                          const std::vector<Diagnostic>& diagnostics);

/// The compile diagnostics and the runtime ones of `result`, sorted: what every consumer shows.
std::vector<Diagnostic> allDiagnostics(const std::vector<Diagnostic>& compile,
                                       const VerificationResult& result);

} // namespace rcl::verifier
