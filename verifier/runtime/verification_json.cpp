#include "runtime/verification_json.h"

#include "diagnostics/render_json.h"

#include <cmath>

namespace rcl::verifier {

namespace {

double rounded(double v, double scale = 1000.0) {
  const double r = std::round(v * scale) / scale;
  return r == 0 ? 0.0 : r;
}

} // namespace

std::vector<Diagnostic> allDiagnostics(const std::vector<Diagnostic>& compile,
                                       const VerificationResult& result) {
  std::vector<Diagnostic> all = compile;
  all.insert(all.end(), result.diagnostics.begin(), result.diagnostics.end());
  sortDiagnostics(all);
  return all;
}

nlohmann::ordered_json verificationToJson(const SourceText& source,
                                          const VerificationResult& result,
                                          const std::vector<Diagnostic>& diagnostics) {
  nlohmann::ordered_json out;
  out["status"] = std::string(toString(result.status));
  nlohmann::ordered_json verified = nlohmann::ordered_json::array();
  for (const VerifiedStep& step : result.verified) {
    verified.push_back(source.lineColumn(step.range.begin).line);
  }
  out["verified"] = std::move(verified);
  nlohmann::ordered_json explore = nlohmann::ordered_json::array();
  for (const ExplorationStep& step : result.explore) {
    nlohmann::ordered_json e;
    e["x"] = rounded(step.target.x);
    e["y"] = rounded(step.target.y);
    e["yaw"] = rounded(normalizedDegrees(step.target.yaw), 10);
    e["line"] = source.lineColumn(step.instruction.begin).line;
    explore.push_back(std::move(e));
  }
  out["explore"] = std::move(explore);
  if (result.suspendedAt) {
    const LineColumn at = source.lineColumn(result.suspendedAt->range.begin);
    nlohmann::ordered_json s;
    s["line"] = at.line;
    s["column"] = at.column;
    s["reason"] = result.suspendedAt->message;
    s["kind"] = std::string(toString(result.suspendedAt->reason));
    out["suspendedAt"] = std::move(s);
  } else {
    out["suspendedAt"] = nullptr;
  }
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Diagnostic& d : diagnostics) {
    list.push_back(diagnosticToJson(source, d));
  }
  out["diagnostics"] = std::move(list);
  nlohmann::ordered_json robot;
  robot["x"] = rounded(result.state.pose.x);
  robot["y"] = rounded(result.state.pose.y);
  robot["yaw"] = rounded(normalizedDegrees(result.state.pose.yaw), 10);
  robot["holding"] = result.state.holding ? nlohmann::ordered_json(*result.state.holding)
                                          : nlohmann::ordered_json(nullptr);
  out["robot"] = std::move(robot);
  return out;
}

} // namespace rcl::verifier
