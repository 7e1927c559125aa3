// rclc: the RCL compiler's command line. Subcommands live in their own files (commands.h).
#include <CLI/CLI.hpp>
#include <iostream>

#include "driver/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"rclc - compiler for RCL, the Robot Control Language"};
  app.set_version_flag("--version,-V", std::string("rclc ") + RCL_VERSION);
  app.require_subcommand(1);
  std::vector<rcl::driver::Runner> runners;
  runners.push_back(rcl::driver::addCheckCommand(app));
  runners.push_back(rcl::driver::addCfgCommand(app));
  runners.push_back(rcl::driver::addFeedbackCommand(app));
  runners.push_back(rcl::driver::addCompileCommand(app));
  runners.push_back(rcl::driver::addPromptCommand(app));
  runners.push_back(rcl::driver::addFormatCommand(app));
#ifdef RCL_HAVE_VERIFIER
  runners.push_back(rcl::driver::addVerifyCommand(app));
  runners.push_back(rcl::driver::addRepairCommand(app));
  runners.push_back(rcl::driver::addRunCommand(app));
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a usage error exits 2, as documented.
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  }
  for (const auto& run : runners) {
    const int status = run();
    if (status >= 0) {
      return status;
    }
  }
  return 2;
}
