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

} // namespace rcl::driver
