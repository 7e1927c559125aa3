#include "api/closed_loop.h"

#include "runtime/runtime_diagnostics.h"
#include "runtime/segment_python.h"
#include "runtime/verifier.h"
#include "support/enum_names.h"
#include "support/number_format.h"

#include <cmath>
#include <numbers>

namespace rcl::verifier {

std::string_view toString(LoopStatus status) {
  static constexpr std::string_view kNames[] = {"complete", "error", "stuck"};
  return enumName<LoopStatus::Stuck>(status, kNames);
}

namespace {

/// A round made no progress: nothing verified, nothing explored, the robot and its map as
/// before (the same suspension will come again).
bool madeNoProgress(const VerificationResult& result, const ExecutionReport& execution) {
  return result.verified.empty() && execution.cellsRevealed == 0 &&
         execution.revealedObjects.empty() && result.suspendedAt.has_value() &&
         result.suspendedAt->pendingQueries.empty();
}

/// The command as written, on one line, without its `;`.
std::string commandText(const SourceText& source, TextRange range) {
  std::string text(source.text().substr(range.begin, range.end - range.begin));
  if (const size_t end = text.find('\n'); end != std::string::npos) {
    text.resize(end);
  }
  while (!text.empty() && (text.back() == ';' || text.back() == ' ' || text.back() == '\r')) {
    text.pop_back();
  }
  return text;
}

} // namespace

std::string describeEnvironmentChange(const SourceText& source, const EnvironmentChange& change,
                                      size_t round) {
  const std::string moved =
      change.driven > 0 || change.turned <= 0
          ? formatMetres(change.driven) + " m"
          : formatNumber(std::round(change.turned * 180 / std::numbers::pi)) + "°";
  return "environment changed at line " +
         std::to_string(source.lineColumn(change.instruction.begin).line) + " (round " +
         std::to_string(round) + "): `" + commandText(source, change.instruction) + "`" +
         (change.step ? "" : " (exploring toward it)") + " stopped after " + moved +
         ", an obstacle the map showed as free at " +
         formatPoint(change.obstacle.x, change.obstacle.y) + "; re-verifying on the updated map";
}

LoopReport runClosedLoop(const Compilation& compilation, const World& world,
                         const LoopOptions& options) {
  LoopReport report;
  report.diagnostics = compilation.diagnostics();
  Simulator simulator(compilation, world);
  if (compilation.hasErrors()) {
    report.status = LoopStatus::Error;
    report.reason = "the program has compile errors";
  } else {
    RuntimeVerifier verifier(compilation, world, options.verify);
    bool ended = false;
    std::optional<EnvironmentChange> changed; // the last round's stop, if any
    for (int r = 0; r < options.maxRounds && !ended; ++r) {
      const RuntimeData before = simulator.runtimeData();
      LoopRound round;
      if (r == 0) {
        round.result = verifier.verify(before);
      } else if (changed && changed->step) {
        round.result = verifier.resumeFrom(*changed->step, before);
      } else {
        round.result = verifier.resume(before); // an exploration drive stopped: the same wait
      }
      const CodegenResult python = segmentPython(compilation, round.result.verified, before);
      round.python = python.ok() ? python.python : "# not generated: " + python.error->message;
      round.execution = simulator.execute(round.result);
      changed = round.execution.environmentChange;
      if (changed) { // verify again from the stop; this pass's verdict is void
        report.rounds.push_back(std::move(round));
        continue;
      }
      for (const Diagnostic& d : round.result.diagnostics) {
        if (d.severity == Severity::Error) {
          report.diagnostics.push_back(d);
        }
      }
      const VerificationStatus status = round.result.status;
      const bool stuck =
          status == VerificationStatus::Suspended && madeNoProgress(round.result, round.execution);
      // The planner ran out of budget (R102): the same data would not decide it either.
      const bool undecided = status == VerificationStatus::Suspended &&
                             round.result.suspendedAt->reason == Suspension::Reason::Undecided;
      report.rounds.push_back(std::move(round));
      ended = true;
      if (status == VerificationStatus::Complete) {
        report.status = LoopStatus::Complete;
      } else if (status == VerificationStatus::Error) {
        report.status = LoopStatus::Error;
        report.reason = "the verifier found an error";
      } else if (undecided) {
        report.status = LoopStatus::Stuck;
        report.reason = "undecided: " + report.rounds.back().result.suspendedAt->message;
      } else if (stuck) {
        report.status = LoopStatus::Stuck;
        report.reason = "no progress: " + report.rounds.back().result.suspendedAt->message;
      } else {
        ended = false;
      }
    }
    if (!ended) {
      report.status = LoopStatus::Stuck;
      report.reason = "the round limit (" + std::to_string(options.maxRounds) + ") was reached";
    }
  }
  sortDiagnostics(report.diagnostics);
  report.collisions = simulator.collisions();
  report.environmentChanges = simulator.environmentChanges();
  report.final = simulator.runtimeData();
  return report;
}

} // namespace rcl::verifier
