#pragma once
// The subcommands of rclc. Each registers its options on the CLI11 app and runs; main.cpp only
// wires them together.

#include <functional>

namespace CLI {
class App;
}

namespace rcl::driver {

/// Adds a subcommand to `app`; the returned function runs it once parsing succeeded and gives
/// the exit status.
using Runner = std::function<int()>;

Runner addCheckCommand(CLI::App& app);
Runner addCfgCommand(CLI::App& app);
Runner addFeedbackCommand(CLI::App& app);
Runner addCompileCommand(CLI::App& app);
Runner addPromptCommand(CLI::App& app);
Runner addFormatCommand(CLI::App& app);
/// rclc verify: defined by the verifier (verifier/commands/), present when RCL_HAVE_VERIFIER.
Runner addVerifyCommand(CLI::App& app);
/// rclc repair: the LLM repair loop (verifier/commands/repair_command.cpp), with the verifier.
Runner addRepairCommand(CLI::App& app);
/// rclc run: the closed loop on the simulated robot (verifier/commands/run_command.cpp).
Runner addRunCommand(CLI::App& app);

} // namespace rcl::driver
