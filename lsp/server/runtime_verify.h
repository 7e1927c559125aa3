#pragma once
// rcl.runtimeVerify: one pass of the runtime verifier on a document, against a world (the
// command's argument, else the rcl.world setting, else an rcl-world.yaml found upward from the
// document). It returns the verification JSON of `rclc verify --format json` for the same text
// and world (verifier/api/verification_json.h), plus "world" (the file used) and "svg" (the
// picture of `rclc verify --svg`), and hands the runtime diagnostics to the protocol layer,
// which publishes them beside the compile ones. It runs in the background and stops when the
// client cancels it (CommandContext::stop).
//
// The verifier runs in rclc's part rclc-world (`rclc-world lsp-verify`,
// tools/rclc/world/lsp_verify_command.cpp), a child process (child_process.h), so that rcl-lsp
// links none of the verifier's libraries and starts without loading them (issue 16): the
// document's text goes to its standard input, the reply is the one JSON document it prints, and
// the runtime diagnostics are read back from that JSON's "diagnostics" (diagnostics/read_json.h).
// A cancellation kills the child. A world file that does not load fails the command with the
// part's message naming the file; so does a part that is missing (CommandContext::worldPart).
#include "server/workspace_commands.h"

namespace rcl::lsp {

CommandOutput runtimeVerify(const CommandContext& context);

} // namespace rcl::lsp
