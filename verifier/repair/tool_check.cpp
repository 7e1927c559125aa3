#include "repair/tool_check.h"

#include "diagnostics/render.h"
#include "runtime/verification_json.h"
#include "runtime/verifier.h"

#include <nlohmann/json.hpp>

namespace rcl::verifier {

VerificationResult verifyCompiled(const Compilation& compilation, const World& world) {
  if (compilation.hasErrors()) {
    VerificationResult result;
    result.status = VerificationStatus::Error;
    result.state = initialRuntimeData(world);
    return result;
  }
  return verifyProgram(compilation, world);
}

bool passes(const Compilation& compilation, const VerificationResult& result) {
  return !compilation.hasErrors() && result.status != VerificationStatus::Error;
}

std::string checkJson(const Compilation& compilation) {
  return renderJsonFiles(
      {FileDiagnostics{compilation.source(), compilation.diagnostics(), compilation.omitted()}});
}

std::string verifyJson(const Compilation& compilation, const VerificationResult& result) {
  const std::vector<Diagnostic> all = allDiagnostics(compilation.diagnostics(), result);
  return verificationToJson(compilation.source(), result, all).dump(2) + "\n";
}

std::string feedbackText(const Compilation& compilation, const VerificationResult* result) {
  // As rclc feedback: the runtime verifier's errors come only once the program compiles.
  if (result == nullptr || compilation.hasErrors()) {
    return renderLlmFeedback(
        FileDiagnostics{compilation.source(), compilation.diagnostics(), compilation.omitted()});
  }
  const std::vector<Diagnostic> all = allDiagnostics(compilation.diagnostics(), *result);
  return renderLlmFeedback(FileDiagnostics{compilation.source(), all, compilation.omitted()});
}

} // namespace rcl::verifier
