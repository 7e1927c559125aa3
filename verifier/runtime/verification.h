#pragma once
// What one pass of the runtime verifier returns (VeBot Algorithm 1: Lv, I*, E), shared by
// `rclc verify`, the language server's rcl.runtimeVerify, the closed loop and the MCP tool.
#include "diagnostics/diagnostic.h"
#include "motion/clearance_margin.h"
#include "runtime/runtime_data.h"

#include <optional>
#include <string>
#include <vector>

namespace rcl::verifier {

/// One verified step of Lv: a simple statement (Assign, Command, Pass), or the binding of a
/// `for` variable to the element the loop takes next (statement = the For node).
struct VerifiedStep {
  const Node* statement = nullptr;
  bool isLoopBinding = false;
  std::string bindName; // loop binding: the variable
  RuntimeValue bindValue;
  TextRange range; // the statement, or the for header
  /// A motion's planned path (goto/approach), or its start and end poses (forward, turn...):
  /// what the executor follows and the picture draws.
  std::vector<Pose2D> path;
  /// A motion's (a step with a path) clearance margin to the known obstacles of the map it was
  /// proved on (motion/clearance_margin.h); unset when no occupied cell lies within
  /// kMarginRange of it, and for steps that are not motions.
  std::optional<ClearanceMargin> clearance;
};

/// I*: drive to a known free pose toward a target in unknown space, so the map gets updated.
struct ExplorationStep {
  Pose2D target;
  Pose2D goal; // the pose the instruction wanted
  TextRange instruction;
  std::vector<Pose2D> path;
};

struct Suspension {
  /// Undecided: the planner's search budget ran out before it decided a motion (R102);
  /// resuming on the same data would not decide it either.
  enum class Reason { NeedsValue, Explore, StepLimit, Undecided };
  Reason reason = Reason::NeedsValue;
  TextRange range;     // the instruction or branch condition it waits at
  std::string message; // "the branch needs 'objs', which holds what get_objects on line 3 returns"
  /// Queries the robot must evaluate before the verifier can resume (their nodes).
  std::vector<const Node*> pendingQueries;
};

enum class VerificationStatus { Complete, Suspended, Error };
std::string_view toString(VerificationStatus status);
std::string_view toString(Suspension::Reason reason);

struct VerificationResult {
  VerificationStatus status = VerificationStatus::Complete;
  std::vector<VerifiedStep> verified;   // Lv
  std::vector<ExplorationStep> explore; // I*
  std::optional<Suspension> suspendedAt;
  std::vector<Diagnostic> diagnostics; // phase runtime: the error E and info notes
  /// Where in the plane the error E happened (a collision's contact, the obstacle under a
  /// blocked target), for the picture (verifier/picture/); unset when E has no place.
  std::optional<Point2> errorAt;
  RuntimeData state; // D after Lv (and I*), as the verifier predicts it
};

} // namespace rcl::verifier
