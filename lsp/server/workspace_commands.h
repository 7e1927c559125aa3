#pragma once
// The commands of workspace/executeCommand, as a table: a name and one function each. Adding
// one is one entry in workspace_commands.cpp (rcl.runtimeVerify lives in runtime_verify.h);
// the server advertises exactly the commands in the table. A command returns text, or a JSON
// value (the verifier API's verification JSON, the CFG's JSON) that the protocol layer sends
// as it is.

#include "analysis/snapshot.h"
#include "server/settings.h"

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <vector>

namespace rcl::lsp {

struct CommandContext {
  const Snapshot& snapshot;
  const Settings& settings;
  std::vector<std::string> arguments; // the string arguments after the document URI
  /// Requested when the client cancels the request ($/cancelRequest): a command that runs in
  /// the background (WorkspaceCommand::background) stops early and throws.
  std::stop_token stop;
  /// The executable rclc-world, which runs the verifier for rcl.runtimeVerify
  /// (runtime_verify.h); empty when the server was not told (ServerOptions::worldPart).
  std::string worldPart;
};

struct CommandOutput {
  std::string text;
  /// The reply is this JSON value rather than `text`.
  std::optional<nlohmann::ordered_json> json;
  /// rcl.runtimeVerify: runtime diagnostics for the protocol layer to publish beside the
  /// compile ones, until the document changes.
  std::optional<std::vector<Diagnostic>> runtimeDiagnostics;
};

/// A command that cannot run on this document (a program with errors has no Python).
class CommandFailed : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct WorkspaceCommand {
  std::string name;
  std::function<CommandOutput(const CommandContext&)> run;
  /// Shown as work-done progress while it runs, when the client asked for progress.
  std::string progressTitle;
  /// Runs off the server's worker thread, so other requests are answered meanwhile, and can be
  /// cancelled (`run` must then honour CommandContext::stop). For the long ones: a
  /// verification.
  bool background = false;
};

/// Every command the server implements (the first argument of each is the document URI).
const std::vector<WorkspaceCommand>& workspaceCommands();
const WorkspaceCommand* findWorkspaceCommand(std::string_view name);

} // namespace rcl::lsp
