// rclc feedback FILE [--world W]: the text an LLM gets in the repair loop: every error with its
// phase, line, cause, fragment and fix, and a request for the whole corrected program. The language
// server's rcl.llmFeedback command returns exactly this text.
#include "diagnostics/render.h"
#include "driver/commands.h"
#include "driver/source_input.h"
#include "driver/world_support.h"
#include "pipeline/compilation.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

namespace rcl::driver {

namespace {

struct FeedbackOptions {
  std::string file;
  std::string world;
  bool noWarnings = false;
};

int runFeedback(const FeedbackOptions& options) {
  const WorldSupport* world = worldSupport();
  if (!options.world.empty() && world == nullptr) {
    std::cerr << "rclc: --world needs the runtime verifier, and this rclc is built without it "
                 "(RCL_BUILD_VERIFIER=OFF); run without --world for the compile-time feedback\n";
    return 2;
  }
  CompileOptions compileOptions;
  compileOptions.warnings = !options.noWarnings;
  const auto compiled = compileFile(options.file, compileOptions);
  if (!compiled) {
    return 2;
  }
  const Compilation& compilation = *compiled;
  std::vector<Diagnostic> diagnostics = compilation.diagnostics();
  bool runtimeErrors = false;
  // The runtime verifier only runs on a program that compiles: its errors come after the
  // compile errors are fixed, as in the VeBot loop.
  if (!options.world.empty() && !compilation.hasErrors()) {
    std::string error;
    auto runtime = world->runtimeDiagnostics(compilation, options.world, error);
    if (!runtime) {
      std::cerr << "rclc: " << error << "\n";
      return 2;
    }
    runtimeErrors = hasErrors(*runtime);
    diagnostics.insert(diagnostics.end(), runtime->begin(), runtime->end());
    sortDiagnostics(diagnostics);
  }
  std::cout << renderLlmFeedback(
      FileDiagnostics{compilation.source(), diagnostics, compilation.omitted()});
  return compilation.hasErrors() || runtimeErrors ? 1 : 0;
}

} // namespace

Runner addFeedbackCommand(CLI::App& app) {
  auto options = std::make_shared<FeedbackOptions>();
  CLI::App* feedback = app.add_subcommand(
      "feedback", "Print the feedback text for an LLM: every error with its line, cause, "
                  "fragment and fix");
  feedback->add_option("file", options->file, "RCL file ('-' reads standard input)")->required();
  feedback->add_option("--world", options->world,
                       "World file: add the runtime verifier's errors (from the world's start)");
  feedback->add_flag("--no-warnings", options->noWarnings, "Leave warnings out");
  feedback->footer("Exit status: 0 no errors, 1 errors reported, 2 usage or I/O error.");
  return [feedback, options]() { return feedback->parsed() ? runFeedback(*options) : -1; };
}

} // namespace rcl::driver
