#pragma once
// The closed loop of VeBot Fig. 4 on the simulated robot (`rclc run`, and `rclc eval` over many
// programs): verify, generate the verified segment's Python, execute it on the world's truth
// map (simulator/simulator.h), hand the runtime data the robot reports back to the verifier,
// resume, until the program completes, fails, or stops making progress.
//
// A changed environment (the simulator stopped a motion short of an obstacle the robot's map
// showed free, simulator/simulator.h) is no failure: the next round verifies again from the
// interrupted command (RuntimeVerifier::resumeFrom) on the map the stop's scan updated, from
// where the robot stands, so a goto or approach plans around the obstacle and a drive straight
// into it is refused with the verifier's own diagnostic. That round's own verdict about the
// instructions after the stop is dropped: it was proved on a map the world no longer matches.
//
// Nothing here prints. A World is only read, so loops over one World may run in parallel
// threads (verify.h).
#include "api/verify.h"
#include "simulator/simulator.h"

#include <string>
#include <string_view>
#include <vector>

namespace rcl::verifier {

struct LoopOptions {
  /// Give up after this many rounds (status Stuck, "the round limit (N) was reached").
  int maxRounds = 50;
  /// Each round's verification runs with these (cancellation, search budget).
  VerifyOptions verify;
};

enum class LoopStatus { Complete, Error, Stuck };
/// "complete", "error", "stuck"
std::string_view toString(LoopStatus status);

struct LoopRound {
  VerificationResult result; // the pass, from the runtime data the robot reported
  std::string python;        // its verified segment's Python, or "# not generated: <why>"
  ExecutionReport execution; // what the simulated robot did with it
};

struct LoopReport {
  LoopStatus status = LoopStatus::Stuck;
  /// Why the loop ended short of Complete ("the program has compile errors", "the verifier
  /// found an error", "no progress: <suspension>", "undecided: <suspension>" when the
  /// planner's search budget ran out (R102), "the round limit (N) was reached"); empty when it
  /// completed.
  std::string reason;
  std::vector<LoopRound> rounds; // none when the program has compile errors
  /// Motions that hit the truth map: verifier soundness bugs, never expected (`rclc run` exits
  /// 3).
  size_t collisions = 0;
  /// Motions stopped short of an obstacle the robot's map showed free (furniture moved): the
  /// rounds' ExecutionReport::environmentChange. Never collisions, never failures.
  size_t environmentChanges = 0;
  /// The compile diagnostics and every round's runtime errors, sorted.
  std::vector<Diagnostic> diagnostics;
  /// The simulated robot at the end: pose, gripper, the map as revealed, detected objects.
  RuntimeData final;
};

/// "environment changed at line L (round R): `forward 3` stopped after 1.20 m, an obstacle the
/// map showed as free at (x, y); re-verifying on the updated map" (`round`: 1-based); the
/// motion's words are the command as written, " (exploring toward it)" added when the stopped
/// motion was an exploration drive toward that command's target.
std::string describeEnvironmentChange(const SourceText& source, const EnvironmentChange& change,
                                      size_t round);

/// Runs the loop. Throws VerificationCancelled once `options.verify.stop` is requested.
LoopReport runClosedLoop(const Compilation& compilation, const World& world,
                         const LoopOptions& options = {});

} // namespace rcl::verifier
