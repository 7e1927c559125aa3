#pragma once
// The runtime verifier: VeBot's Algorithm 1 over the compiler's CFG.
//
//   N <- entry; Lv <- []
//   while N != exit:
//     I <- next instruction of N
//     if I: (ver, new, E) <- check(D, I)
//           ver: Lv += I; D <- update(D, I)
//           new: Lv += I*; suspend          (target in unknown space: explore first)
//           else: stop with E               (collision, unreachable, ...)
//     else: N <- next node; if it depends on a value only execution gives: suspend
//
// Decisions the spec leaves open:
// - A command whose arguments are unknown (they come from perception) suspends before it; an
//   assignment of an unknown value passes (its variable is unknown from then on).
// - A branch or loop condition that calls a query directly (`if "cup" in get_objects:`)
//   suspends with that query pending: the executor evaluates it and hands the result back in
//   RuntimeData::queryResults.
// - `for` loops are unrolled: each iteration's binding is a step of Lv, so a verified segment
//   is straight-line code.
// - A pass stops after kMaxSteps verified steps (an endless loop the program itself allows)
//   with a StepLimit suspension; executing what was verified and resuming goes on from there.
// - The verifier refuses a program with compile errors: check it first.
// - VerifyOptions::stop is checked before each instruction and branch, and after each command's
//   check (whose planning sees it through its SearchBudget): a requested stop throws
//   VerificationCancelled, so a cancelled pass never reports a verdict.
//
// Tools call the verifier API (verifier/api/verify.h, closed_loop.h), which adds the rules
// around this class (compile errors first, the loop on the simulated robot).
#include "pipeline/compilation.h"
#include "runtime/verification.h"
#include "runtime/verify_options.h"
#include "world/world.h"

#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

namespace rcl::verifier {

inline constexpr size_t kMaxSteps = 10000;

class RuntimeVerifier {
public:
  /// `compilation` and `world` must outlive the verifier.
  RuntimeVerifier(const Compilation& compilation, const World& world, VerifyOptions options = {});
  ~RuntimeVerifier();

  /// One pass of Algorithm 1 from the program's entry with runtime data `data`.
  VerificationResult verify(RuntimeData data);
  /// Continues from where the last pass suspended, with the runtime data execution reported
  /// (the robot has run the verified steps and any exploration step). After Complete or Error
  /// there is nothing to resume: it returns the same status with no steps.
  VerificationResult resume(RuntimeData data);
  /// Goes back to verified step `step` of the last pass, a command the robot did not finish
  /// (a changed environment stopped its motion: simulator/simulator.h), and verifies from
  /// there again with the runtime data execution reported: that command as written, from where
  /// the robot stands, on the updated map, and everything after it. `step` must index a
  /// command of the last pass's `verified`.
  VerificationResult resumeFrom(size_t step, RuntimeData data);

  bool finished() const;

private:
  struct Cursor;
  VerificationResult walk(RuntimeData data);

  /// Throws VerificationCancelled once the stop was requested.
  void throwIfCancelled() const;

  const Compilation& compilation_;
  const World& world_;
  VerifyOptions options_;
  std::unique_ptr<Cursor> cursor_;
  /// The cursor before each verified command of the last pass, by its index in `verified`:
  /// where resumeFrom() goes back to.
  std::vector<std::pair<size_t, Cursor>> commandCursors_;
};

/// One pass from the world's start state of an error-free program (verifier/api/verify.h's
/// verifyCompiled adds the rule for a program with compile errors).
VerificationResult verifyProgram(const Compilation& compilation, const World& world,
                                 const VerifyOptions& options = {});

} // namespace rcl::verifier
