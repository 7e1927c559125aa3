#pragma once
// The smallest clearance margin of a verification or a closed loop: the one figure `rclc run`,
// `rclc verify` and `rclc eval` report per program (each motion's own margin is
// VerifiedStep::clearance, motion/clearance_margin.h defines it).
#include "api/closed_loop.h"

#include <cstddef>
#include <optional>
#include <string>

namespace rcl::verifier {

struct SmallestClearance {
  const VerifiedStep* step = nullptr; // the motion that came closest (its margin is set)
  std::size_t round = 0;              // its round, 0-based (a single pass: 0)
  double metres() const { return step->clearance->distance; }
};

/// The motion with the smallest margin; unset when no verified motion had a known obstacle
/// within kMarginRange (or the pass verified no motion). Ties go to the first.
std::optional<SmallestClearance> smallestClearance(const VerificationResult& result);
std::optional<SmallestClearance> smallestClearance(const LoopReport& report);

/// Whether a pass verified a motion (a step with a path), i.e. whether a margin was measured.
bool verifiedAMotion(const VerificationResult& result);

/// For a person: "0.144 m to a known obstacle (line 3)" (", round 2" when `withRound`), or
/// "no known obstacle within 1 m"; metres rounded down to the millimetre.
std::string clearanceText(const SourceText& source, const std::optional<SmallestClearance>& best,
                          bool withRound = false);

} // namespace rcl::verifier
