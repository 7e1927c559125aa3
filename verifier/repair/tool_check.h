#pragma once
// The texts rclc prints for one program, as library calls, so the repair loop and the MCP
// server give an LLM exactly what the command line gives a person:
//   checkJson     = rclc check FILE --format json
//   verifyJson    = rclc verify FILE --world W --format json
//   feedbackText  = rclc feedback FILE [--world W]
// Every diagnostic is formatted by compiler/diagnostics/render.h; nothing here formats one.
#include "pipeline/compilation.h"
#include "runtime/verification.h"
#include "world/world.h"

#include <string>
#include <vector>

namespace rcl::verifier {

/// One verification pass as `rclc verify` runs it: a program with compile errors is not
/// verified (status Error, the world's start state, no steps).
VerificationResult verifyCompiled(const Compilation& compilation, const World& world);

/// True when the program would be handed to the robot: it compiles and the pass found no
/// runtime error (complete, or suspended waiting for execution).
bool passes(const Compilation& compilation, const VerificationResult& result);

std::string checkJson(const Compilation& compilation);

/// The verify JSON of `result` (from verifyCompiled), indented by 2, ending in a newline.
std::string verifyJson(const Compilation& compilation, const VerificationResult& result);

/// The LLM feedback: the compile diagnostics, and when the program compiles and a world is
/// given, the runtime diagnostics of one pass (`result`, from verifyCompiled) too.
std::string feedbackText(const Compilation& compilation, const VerificationResult* result);

} // namespace rcl::verifier
