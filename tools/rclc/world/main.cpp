// rclc-world: the part of rclc that runs what needs the runtime verifier (verify, run,
// eval, feedback --world, prompt --world), started by rclc with the user's command line (part.h),
// and rcl-lsp's rcl.runtimeVerify (lsp-verify), started by the language server.
#include "api/environment.h"
#include "api/verify.h"
#include "rclc/commands.h"
#include "rclc/world/world_commands.h"
#include "world/load_error.h"
#include "world/world_loader.h"

#include <CLI/CLI.hpp>

namespace {

using namespace rcl;

std::optional<std::vector<Diagnostic>> runtimeDiagnostics(const Compilation& compilation,
                                                          const std::string& worldFile,
                                                          std::string& error) {
  try {
    const verifier::World world = verifier::loadWorld(worldFile);
    return verifier::verifyCompiled(compilation, world).diagnostics;
  } catch (const verifier::LoadError& e) {
    error = e.what();
    return std::nullopt;
  }
}

std::optional<EnvironmentDescription> describeWorld(const std::string& worldFile,
                                                    std::string& error) {
  try {
    return verifier::describeEnvironment(verifier::loadWorld(worldFile));
  } catch (const verifier::LoadError& e) {
    error = e.what();
    return std::nullopt;
  }
}

} // namespace

int main(int argc, char** argv) {
  using namespace rcl::rclc;
  const auto app = makeRclcApp();
  const std::vector<Subcommand> table = {
      addFeedbackCommand(*app, runtimeDiagnostics),
      addPromptCommand(*app, describeWorld),
      addVerifyCommand(*app, runVerify),
      addRunCommand(*app, runClosedLoop),
      addEvalCommand(*app, runEval),
      addLspVerifyCommand(*app),
  };
  return runSubcommands(*app, table, Part::World, argc, argv);
}
