// rclc verify FILE --world W [--format human|json|llm]: one pass of the runtime verifier
// (Algorithm 1) from the world's start state. A program with compile errors is not verified:
// its diagnostics are reported, with status "error".
#include "commands/world_input.h"
#include "diagnostics/render.h"
#include "driver/commands.h"
#include "driver/source_input.h"
#include "driver/terminal.h"
#include "picture/output_file.h"
#include "picture/picture_input.h"
#include "runtime/runtime_diagnostics.h"
#include "runtime/verification_json.h"
#include "runtime/verifier.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

namespace rcl::driver {

namespace {

struct VerifyOptions : ProgramWorldOptions {
  bool noWarnings = false;
  std::string svg; // --svg FILE: the picture of the pass
};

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

int runVerify(const VerifyOptions& options) {
  CompileOptions compileOptions;
  compileOptions.warnings = !options.noWarnings;
  const auto compiled = compileFile(options.file, compileOptions);
  if (!compiled) {
    return 2;
  }
  const Compilation& compilation = *compiled;
  const std::unique_ptr<verifier::World> world = loadWorldFile(options.world);
  if (!world) {
    return 2;
  }
  verifier::VerificationResult result;
  if (compilation.hasErrors()) {
    result.status = verifier::VerificationStatus::Error;
    result.state = verifier::initialRuntimeData(*world);
  } else {
    result = verifier::verifyProgram(compilation, *world);
  }
  const std::vector<Diagnostic> all = verifier::allDiagnostics(compilation.diagnostics(), result);
  if (!options.svg.empty()) {
    const verifier::PictureInput picture = verifier::verificationPicture(
        *world, compilation.source(), result,
        compilation.source().path() + ": " + std::string(verifier::toString(result.status)));
    std::string error;
    if (!verifier::writeOutputFile(
            options.svg, verifier::renderVerificationSvg(*world, world->map, picture), error)) {
      std::cerr << "rclc: " << error << "\n";
      return 2;
    }
  }
  const FileDiagnostics file{compilation.source(), all, compilation.omitted()};
  if (options.format == "json") {
    std::cout << verifier::verificationToJson(compilation.source(), result, all).dump(2) << "\n";
  } else if (options.format == "llm") {
    std::cout << renderLlmFeedback(file);
  } else {
    HumanRenderOptions human;
    human.color = useColor(options.color);
    if (!all.empty()) {
      std::cout << renderHuman(file, human);
    }
    printSummary(compilation.source(), result);
  }
  std::cout.flush();
  if (!std::cout) {
    return 2;
  }
  return result.status == verifier::VerificationStatus::Error || compilation.hasErrors() ? 1 : 0;
}

} // namespace

Runner addVerifyCommand(CLI::App& app) {
  auto options = std::make_shared<VerifyOptions>();
  CLI::App* verify = app.add_subcommand(
      "verify", "Verify a program against a world: collisions, reachability, arm workspace and "
                "gripper state, from the world's start (one pass of VeBot's Algorithm 1)");
  addProgramWorldOptions(*verify, *options, {"human", "json", "llm"});
  verify->add_flag("--no-warnings", options->noWarnings, "Leave warnings out");
  verify
      ->add_option("--svg", options->svg,
                   "Also draw the pass as SVG: map, paths, footprints, exploration, failure")
      ->type_name("FILE.svg");
  verify->footer("Exit status: 0 verified or suspended without errors, 1 compile or runtime "
                 "errors, 2 usage, I/O or world-file error.");
  return [verify, options]() { return verify->parsed() ? runVerify(*options) : -1; };
}

} // namespace rcl::driver
