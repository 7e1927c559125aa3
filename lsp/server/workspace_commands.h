#pragma once
// The commands of workspace/executeCommand, as a table: a name and one function each. Adding
// one is one entry in workspace_commands.cpp (rcl.runtimeVerify lives in runtime_verify.h);
// the server advertises exactly the commands in the table. No JSON here: a command returns
// text, or a JSON document as text for the protocol layer to embed as a value.

#include "analysis/snapshot.h"
#include "server/settings.h"

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rcl::lsp {

struct CommandContext {
  const Snapshot& snapshot;
  const Settings& settings;
  std::vector<std::string> arguments; // the string arguments after the document URI
};

struct CommandOutput {
  std::string text;
  bool isJson = false; // `text` is a JSON document: returned as a value, not as a string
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
};

/// Every command the server implements (the first argument of each is the document URI).
const std::vector<WorkspaceCommand>& workspaceCommands();
const WorkspaceCommand* findWorkspaceCommand(std::string_view name);

} // namespace rcl::lsp
