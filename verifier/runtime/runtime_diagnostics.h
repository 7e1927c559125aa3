#pragma once
// Runtime diagnostics (codes R0xx, R1xx in diagnostics/codes.h) in the shared model: the message
// says what blocks and ends with the robot's state, so a reader (or an LLM) sees where the
// robot stands when the check fails.
#include "diagnostics/diagnostic.h"
#include "runtime/evaluator.h"
#include "runtime/runtime_data.h"
#include "runtime/verification.h"

#include <string>
#include <string_view>

namespace rcl::verifier {

/// "(2.35, 1.00)": metres with two decimals.
std::string formatPoint(double x, double y);
/// "2.35"
std::string formatMetres(double value);
/// "the robot is at (3.00, 2.00) facing 90°, gripper empty"
std::string describeRobot(const RuntimeData& data);

/// A runtime-phase error; the message gets the robot's state appended.
Diagnostic runtimeError(std::string_view code, TextRange range, std::string message,
                        const RuntimeData& data, std::string hint = {});

Diagnostic evaluationErrorDiagnostic(const SourceText& source, const EvaluationError& error,
                                     const RuntimeData& data);

/// The R100 / R101 info note at a suspension point.
Diagnostic suspensionNote(const SourceText& source, const Suspension& suspension);

} // namespace rcl::verifier
