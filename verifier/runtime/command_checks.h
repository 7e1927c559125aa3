#pragma once
// check(D, I) and update(D, I) of Algorithm 1 for one command: its environment precondition
// against the runtime data (spec section 8), and on success its predicted effect on D.
#include "motion/search_budget.h"
#include "pipeline/compilation.h"
#include "runtime/verification.h"
#include "world/world.h"

#include <optional>
#include <string>

namespace rcl::verifier {

struct CheckOutcome {
  /// Undecided: the planner's budget ran out (R102 in `error`, a warning); not verified.
  enum class Verdict { Verified, Explore, Error, NeedsValue, Undecided };
  Verdict verdict = Verdict::Verified;
  std::optional<Diagnostic> error;        // Error, Undecided
  std::optional<Point2> errorAt;          // Error: where it happened, when it has a place
  std::optional<ExplorationStep> explore; // Explore: I*
  std::string reason;                 // NeedsValue / Explore / Undecided: why, for the suspension
  const Node* pendingQuery = nullptr; // NeedsValue straight from a query in the arguments
  std::vector<Pose2D> path;           // Verified motion: what the robot will follow
  std::optional<ClearanceMargin> clearance; // Verified motion: its margin (none in range: unset)
};

/// Checks one Command statement against `data` and, when it passes, applies its effect. Its
/// planning spends `budget` (motion/search_budget.h), which also carries the cancellation.
CheckOutcome checkCommand(const Compilation& compilation, const World& world, const Node* command,
                          RuntimeData& data, SearchBudget& budget);

/// The evaluation context over `data` for expressions of `compilation`.
EvaluationContext evaluationContext(const Compilation& compilation, const RuntimeData& data);

} // namespace rcl::verifier
