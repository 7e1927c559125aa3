#include "api/clearance.h"

#include "support/number_format.h"

#include <algorithm>

namespace rcl::verifier {

namespace {

void consider(const VerificationResult& result, std::size_t round,
              std::optional<SmallestClearance>& best) {
  for (const VerifiedStep& step : result.verified) {
    if (step.clearance && (!best || step.clearance->distance < best->metres())) {
      best = SmallestClearance{&step, round};
    }
  }
}

} // namespace

std::optional<SmallestClearance> smallestClearance(const VerificationResult& result) {
  std::optional<SmallestClearance> best;
  consider(result, 0, best);
  return best;
}

std::optional<SmallestClearance> smallestClearance(const LoopReport& report) {
  std::optional<SmallestClearance> best;
  for (std::size_t i = 0; i < report.rounds.size(); ++i) {
    consider(report.rounds[i].result, i, best);
  }
  return best;
}

bool verifiedAMotion(const VerificationResult& result) {
  return std::any_of(result.verified.begin(), result.verified.end(),
                     [](const VerifiedStep& step) { return !step.path.empty(); });
}

std::string clearanceText(const SourceText& source, const std::optional<SmallestClearance>& best,
                          bool withRound) {
  if (!best) {
    return "no known obstacle within " + formatNumber(kMarginRange) + " m";
  }
  return formatNumber(roundedDownToMillimetre(best->metres()), NumberFormat::decimals(3)) +
         " m to a known obstacle (line " +
         std::to_string(source.lineColumn(best->step->range.begin).line) +
         (withRound ? ", round " + std::to_string(best->round + 1) : "") + ")";
}

} // namespace rcl::verifier
