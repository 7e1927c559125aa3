// rclc verify FILE --world W [--format human|json|llm] [--svg FILE]: one pass of the runtime
// verifier (Algorithm 1) from the world's start state. A program with compile errors is not
// verified: its diagnostics are reported, with status "error".
#include "api/clearance.h"
#include "api/feedback.h"
#include "api/verification_json.h"
#include "api/verify.h"
#include "cli/cli.h"
#include "cli/output_file.h"
#include "diagnostics/render.h"
#include "picture/picture_input.h"
#include "rclc/world/world_commands.h"
#include "rclc/world_input.h"
#include "runtime/runtime_diagnostics.h"

#include <algorithm>
#include <iostream>
#include <memory>

namespace rcl::rclc {

namespace {

/// "1-3, 5, 7-8": the verified lines, each once, in order.
std::string lineList(const SourceText& source, const verifier::VerificationResult& result) {
  std::vector<uint32_t> lines;
  for (const auto& step : result.verified) {
    lines.push_back(source.lineColumn(step.range.begin).line);
  }
  std::sort(lines.begin(), lines.end());
  lines.erase(std::unique(lines.begin(), lines.end()), lines.end());
  std::string out;
  for (size_t i = 0; i < lines.size();) {
    size_t j = i;
    while (j + 1 < lines.size() && lines[j + 1] == lines[j] + 1) {
      ++j;
    }
    out += (out.empty() ? "" : ", ") + std::to_string(lines[i]);
    if (j > i) {
      out += "-" + std::to_string(lines[j]);
    }
    i = j + 1;
  }
  return out.empty() ? "none" : out;
}

void printSummary(const SourceText& source, const verifier::VerificationResult& result) {
  std::cout << "status: " << verifier::toString(result.status) << "\n";
  std::cout << "verified: lines " << lineList(source, result) << " (" << result.verified.size()
            << " step" << (result.verified.size() == 1 ? "" : "s") << ")\n";
  if (verifier::verifiedAMotion(result)) {
    std::cout << "smallest clearance: "
              << verifier::clearanceText(source, verifier::smallestClearance(result)) << "\n";
  }
  for (const auto& step : result.explore) {
    std::cout << "explore: drive to " << verifier::formatPoint(step.target.x, step.target.y)
              << " first (line " << source.lineColumn(step.instruction.begin).line
              << " targets unknown space)\n";
  }
  if (result.suspendedAt) {
    std::cout << "suspended at line " << source.lineColumn(result.suspendedAt->range.begin).line
              << ": " << result.suspendedAt->message << "\n";
  }
  std::cout << "then " << verifier::describeRobot(result.state) << "\n";
}

} // namespace

int runVerify(const VerifyCommandOptions& options) {
  const auto loaded =
      loadProgramInWorld(options.file, options.world, {.warnings = !options.noWarnings});
  if (!loaded) {
    return 2;
  }
  const Compilation& compilation = *loaded->compilation;
  const verifier::World& world = *loaded->world;
  const verifier::VerificationResult result = verifier::verifyCompiled(compilation, world);
  if (!options.svg.empty()) {
    const verifier::PictureInput picture = verifier::verificationPicture(
        world, compilation.source(), result,
        compilation.source().path() + ": " + std::string(verifier::toString(result.status)));
    std::string error;
    if (!cli::writeOutputFile(options.svg,
                              verifier::renderVerificationSvg(world, world.map, picture), error)) {
      std::cerr << "rclc: " << error << "\n";
      return 2;
    }
  }
  if (options.format == "json") {
    std::cout << verifier::jsonText(verifier::verificationJson(compilation, result));
  } else if (options.format == "llm") {
    std::cout << verifier::feedbackText(compilation, &result);
  } else {
    const std::vector<Diagnostic> all = verifier::allDiagnostics(compilation, result);
    if (!all.empty()) {
      HumanRenderOptions human;
      human.color = cli::useColor(options.color);
      std::cout << renderHuman(FileDiagnostics{compilation.source(), all, compilation.omitted()},
                               human);
    }
    printSummary(compilation.source(), result);
  }
  std::cout.flush();
  if (!std::cout) {
    return 2;
  }
  return result.status == verifier::VerificationStatus::Error || compilation.hasErrors() ? 1 : 0;
}

} // namespace rcl::rclc
