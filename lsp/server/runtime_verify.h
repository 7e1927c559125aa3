#pragma once
// rcl.runtimeVerify: one pass of the runtime verifier on a document, against a world (the
// command's argument, else the rcl.world setting, else an rcl-world.yaml found upward from the
// document). It returns what `rclc verify --format json` prints for the same text and world,
// plus "world" (the file used) and "svg" (the picture of `rclc verify --svg`), and hands the
// runtime diagnostics to the protocol layer, which publishes them beside the compile ones.
#include "server/workspace_commands.h"

namespace rcl::lsp {

/// Whether this server is built with the verifier (rcl.runtimeVerify is then advertised).
bool runtimeVerifyAvailable();

CommandOutput runtimeVerify(const CommandContext& context);

} // namespace rcl::lsp
