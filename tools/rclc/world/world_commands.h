#pragma once
// The bodies of rclc verify, rclc run and rclc eval (rclc-world), and the language server's
// verification (lsp-verify).
#include "rclc/commands.h"

namespace rcl::rclc {

/// rclc verify: one pass of the runtime verifier from the world's start.
int runVerify(const VerifyCommandOptions& options);
/// rclc run: the closed loop on the simulated robot.
int runClosedLoop(const RunCommandOptions& options);
/// rclc eval: the closed loop over folders of programs, or --merge of shard runs.
int runEval(const EvalCommandOptions& options);

/// rclc-world lsp-verify: the language server's rcl.runtimeVerify in this part (internal; not
/// a subcommand of rclc).
Subcommand addLspVerifyCommand(CLI::App& app);

} // namespace rcl::rclc
