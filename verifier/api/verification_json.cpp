#include "api/verification_json.h"

#include "api/clearance.h"
#include "diagnostics/render_json.h"

#include <cmath>
#include <numbers>

namespace rcl::verifier {

namespace {

using Json = nlohmann::ordered_json;

double rounded(double v, double scale = 1000.0) {
  const double r = std::round(v * scale) / scale;
  return r == 0 ? 0.0 : r;
}

/// The 1-based line of each verified step, in execution order (a loop body's lines repeat).
Json verifiedLines(const SourceText& source, const VerificationResult& result) {
  Json verified = Json::array();
  for (const VerifiedStep& step : result.verified) {
    verified.push_back(source.lineColumn(step.range.begin).line);
  }
  return verified;
}

/// A margin as printed: metres, rounded down to the millimetre, so never more than the truth.
Json metres(const std::optional<ClearanceMargin>& margin) {
  return margin ? Json(roundedDownToMillimetre(margin->distance)) : Json(nullptr);
}

/// One record per verified motion (a step with a path), in execution order: its line, its
/// margin ("metres", null when no known obstacle lies within range) and the obstacle point the
/// margin was measured to ("at", omitted with a null margin).
Json clearanceList(const SourceText& source, const VerificationResult& result) {
  Json list = Json::array();
  for (const VerifiedStep& step : result.verified) {
    if (step.path.empty()) {
      continue;
    }
    Json c;
    c["line"] = source.lineColumn(step.range.begin).line;
    c["metres"] = metres(step.clearance);
    if (step.clearance) {
      c["at"] = {{"x", rounded(step.clearance->obstacle.x)},
                 {"y", rounded(step.clearance->obstacle.y)}};
    }
    list.push_back(std::move(c));
  }
  return list;
}

Json smallest(const std::optional<SmallestClearance>& best) {
  return best ? metres(best->step->clearance) : Json(nullptr);
}

Json explorationSteps(const SourceText& source, const VerificationResult& result) {
  Json explore = Json::array();
  for (const ExplorationStep& step : result.explore) {
    Json e;
    e["x"] = rounded(step.target.x);
    e["y"] = rounded(step.target.y);
    e["yaw"] = rounded(normalizedDegrees(step.target.yaw), 10);
    e["line"] = source.lineColumn(step.instruction.begin).line;
    explore.push_back(std::move(e));
  }
  return explore;
}

Json suspension(const SourceText& source, const VerificationResult& result) {
  if (!result.suspendedAt) {
    return nullptr;
  }
  const LineColumn at = source.lineColumn(result.suspendedAt->range.begin);
  Json s;
  s["line"] = at.line;
  s["column"] = at.column;
  s["reason"] = result.suspendedAt->message;
  s["kind"] = std::string(toString(result.suspendedAt->reason));
  return s;
}

Json diagnosticList(const SourceText& source, const std::vector<Diagnostic>& diagnostics) {
  Json list = Json::array();
  for (const Diagnostic& d : diagnostics) {
    list.push_back(diagnosticToJson(source, d));
  }
  return list;
}

Json robot(const RuntimeData& state) {
  Json robot;
  robot["x"] = rounded(state.pose.x);
  robot["y"] = rounded(state.pose.y);
  robot["yaw"] = rounded(normalizedDegrees(state.pose.yaw), 10);
  robot["holding"] = state.holding ? Json(*state.holding) : Json(nullptr);
  return robot;
}

/// A motion stopped for a changed environment, or null.
Json environmentChange(const SourceText& source, const LoopRound& round, size_t number) {
  const std::optional<EnvironmentChange>& change = round.execution.environmentChange;
  if (!change) {
    return nullptr;
  }
  const LineColumn at = source.lineColumn(change->instruction.begin);
  Json out;
  out["line"] = at.line;
  out["column"] = at.column;
  out["exploring"] = !change->step.has_value();
  out["driven"] = rounded(change->driven);
  out["turned"] = rounded(change->turned * 180 / std::numbers::pi, 10);
  out["obstacle"] = {{"x", rounded(change->obstacle.x)}, {"y", rounded(change->obstacle.y)}};
  out["stoppedAt"] = {{"x", rounded(change->stoppedAt.x)},
                      {"y", rounded(change->stoppedAt.y)},
                      {"yaw", rounded(normalizedDegrees(change->stoppedAt.yaw), 10)}};
  out["cellsSeen"] = change->cellsSeen;
  out["message"] = describeEnvironmentChange(source, *change, number);
  return out;
}

Json round(const SourceText& source, const LoopRound& round, size_t number) {
  Json out;
  out["verified"] = verifiedLines(source, round.result);
  out["clearance"] = clearanceList(source, round.result);
  out["python"] = round.python;
  out["explore"] = explorationSteps(source, round.result);
  out["suspendedAt"] = suspension(source, round.result);
  out["said"] = round.execution.said;
  out["revealedObjects"] = round.execution.revealedObjects;
  out["environmentChanged"] = environmentChange(source, round, number);
  return out;
}

} // namespace

Json verificationJson(const Compilation& compilation, const VerificationResult& result) {
  const SourceText& source = compilation.source();
  Json out;
  out["status"] = std::string(toString(result.status));
  out["verified"] = verifiedLines(source, result);
  out["clearance"] = clearanceList(source, result);
  out["minClearance"] = smallest(smallestClearance(result));
  out["explore"] = explorationSteps(source, result);
  out["suspendedAt"] = suspension(source, result);
  out["diagnostics"] = diagnosticList(source, allDiagnostics(compilation, result));
  out["robot"] = robot(result.state);
  return out;
}

Json closedLoopJson(const Compilation& compilation, const LoopReport& report) {
  const SourceText& source = compilation.source();
  Json out;
  out["status"] = std::string(toString(report.status));
  if (!report.reason.empty() && report.status != LoopStatus::Complete) {
    out["reason"] = report.reason;
  }
  Json rounds = Json::array();
  for (size_t r = 0; r < report.rounds.size(); ++r) {
    rounds.push_back(round(source, report.rounds[r], r + 1));
  }
  out["rounds"] = std::move(rounds);
  out["collisions"] = report.collisions;
  out["environmentChanges"] = report.environmentChanges;
  out["minClearance"] = smallest(smallestClearance(report));
  out["diagnostics"] = diagnosticList(source, report.diagnostics);
  out["robot"] = robot(report.final);
  return out;
}

std::string jsonText(const nlohmann::ordered_json& document) {
  return document.dump(2) + "\n";
}

} // namespace rcl::verifier
