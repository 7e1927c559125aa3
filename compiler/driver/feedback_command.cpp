// rclc feedback FILE: the text an LLM gets in the repair loop: every error with its phase,
// line, cause, fragment and fix, and a request for the whole corrected program. The language
// server's rcl.llmFeedback command returns exactly this text.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "diagnostics/render.h"
#include "driver/commands.h"
#include "driver/source_input.h"
#include "pipeline/compilation.h"

namespace rcl::driver {

namespace {

struct FeedbackOptions {
  std::string file;
  std::string world;
  bool noWarnings = false;
};

int runFeedback(const FeedbackOptions& options) {
  if (!options.world.empty()) {
    // The runtime verifier's diagnostics join the feedback once `rclc verify` lands.
    std::cerr << "rclc: --world is not supported yet: the runtime verifier is not built into "
                 "rclc feedback; run without --world for the compile-time feedback\n";
    return 2;
  }
  CompileOptions compileOptions;
  compileOptions.warnings = !options.noWarnings;
  const auto compiled = compileFile(options.file, compileOptions);
  if (!compiled) {
    return 2;
  }
  const Compilation& compilation = *compiled;
  std::cout << renderLlmFeedback(FileDiagnostics{compilation.source(), compilation.diagnostics(),
                                                 compilation.omitted()});
  return compilation.hasErrors() ? 1 : 0;
}

} // namespace

Runner addFeedbackCommand(CLI::App& app) {
  auto options = std::make_shared<FeedbackOptions>();
  CLI::App* feedback = app.add_subcommand(
      "feedback", "Print the feedback text for an LLM: every error with its line, cause, "
                  "fragment and fix");
  feedback->add_option("file", options->file, "RCL file ('-' reads standard input)")->required();
  feedback->add_option("--world", options->world, "World file for runtime feedback (not yet)");
  feedback->add_flag("--no-warnings", options->noWarnings, "Leave warnings out");
  feedback->footer("Exit status: 0 no errors, 1 errors reported, 2 usage or I/O error.");
  return [feedback, options]() { return feedback->parsed() ? runFeedback(*options) : -1; };
}

} // namespace rcl::driver
