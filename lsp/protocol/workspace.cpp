// initialize (capabilities and position encoding), settings, and workspace/executeCommand.
#include "protocol/conversions.h"
#include "protocol/optional_features.h"
#include "protocol/protocol_error.h"
#include "protocol/server_state.h"
#include "server/robot_profile.h"
#include "server/workspace_commands.h"
#include "transport/logger.h"
#include "transport/transport.h"

#include <nlohmann/json.hpp>

#ifndef RCL_VERSION
#define RCL_VERSION "0.0.0"
#endif

namespace rcl::lsp {

namespace {

/// value at a '/'-separated path, or null.
const Json* find(const Json& value, std::initializer_list<const char*> path) {
  const Json* at = &value;
  for (const char* key : path) {
    if (!at->is_object() || !at->contains(key)) {
      return nullptr;
    }
    at = &(*at)[key];
  }
  return at;
}

bool flag(const Json& value, std::initializer_list<const char*> path, bool otherwise) {
  const Json* at = find(value, path);
  return at && at->is_boolean() ? at->get<bool>() : otherwise;
}

bool listHas(const Json* list, std::string_view wanted) {
  if (!list || !list->is_array()) {
    return false;
  }
  for (const Json& item : *list) {
    if (item.is_string() && item.get<std::string>() == wanted) {
      return true;
    }
  }
  return false;
}

/// Whether a MarkupKind list (in order of preference) puts "markdown" before "plaintext"; a
/// list that names neither gets plain text, an absent one `whenAbsent`.
bool prefersMarkdown(const Json* formats, bool whenAbsent) {
  if (formats == nullptr || !formats->is_array()) {
    return whenAbsent;
  }
  for (const Json& format : *formats) {
    if (format == "markdown") {
      return true;
    }
    if (format == "plaintext") {
      return false;
    }
  }
  return false;
}

void readClientCapabilities(ServerState& state, const Json& capabilities) {
  // utf-8 when the client offers it (no conversion needed); utf-16 otherwise, the default
  // every client must support.
  state.encoding = listHas(find(capabilities, {"general", "positionEncodings"}), "utf-8")
                       ? PositionEncoding::Utf8
                       : PositionEncoding::Utf16;
  ClientCapabilities& client = state.client;
  client.snippets =
      flag(capabilities, {"textDocument", "completion", "completionItem", "snippetSupport"}, false);
  // Each list is in the client's order of preference: the first format known here wins.
  client.markdownCompletion = prefersMarkdown(
      find(capabilities, {"textDocument", "completion", "completionItem", "documentationFormat"}),
      false);
  client.markdownHover =
      prefersMarkdown(find(capabilities, {"textDocument", "hover", "contentFormat"}), true);
  client.markdownSignature =
      prefersMarkdown(find(capabilities, {"textDocument", "signatureHelp", "signatureInformation",
                                          "documentationFormat"}),
                      false);
  client.workDoneProgress = flag(capabilities, {"window", "workDoneProgress"}, false);
  const Json* pull = find(capabilities, {"textDocument", "diagnostic"});
  client.pullDiagnostics = pull != nullptr && pull->is_object();
  client.diagnosticRefresh =
      flag(capabilities, {"workspace", "diagnostics", "refreshSupport"}, false);
}

/// A command's reply: its JSON value as it is, or its text as a string.
Json resultOf(CommandOutput& output) {
  return output.json ? Json(*output.json) : Json(std::move(output.text));
}

/// Keeps rcl.runtimeVerify's diagnostics for the version they were computed on, and publishes
/// them beside the compile ones.
void keepRuntimeDiagnostics(ServerState& state, const Snapshot& snapshot,
                            std::optional<std::vector<Diagnostic>>& diagnostics) {
  if (diagnostics) {
    state.runtime[snapshot.uri] = {snapshot.version, std::move(*diagnostics)};
    // A client that pulls diagnostics is asked to pull again; one that does not is pushed them.
    if (state.client.pullDiagnostics) {
      diagnosticsChanged(state);
    } else {
      publishDiagnostics(state, snapshot.uri);
    }
  }
}

Json executeCommand(ServerState& state, const Json& params) {
  const std::string name = params.at("command").get<std::string>();
  const WorkspaceCommand* command = findWorkspaceCommand(name);
  if (!command) {
    throw ProtocolError(ErrorCode::InvalidParams, "unknown command '" + name + "'");
  }
  const Json* arguments = find(params, {"arguments"});
  if (!arguments || !arguments->is_array() || arguments->empty() || !(*arguments)[0].is_string()) {
    throw ProtocolError(ErrorCode::InvalidParams,
                        name + " takes the document URI as its first argument");
  }
  auto snapshot = state.snapshotOf((*arguments)[0].get<std::string>());
  std::vector<std::string> strings;
  for (size_t i = 1; i < arguments->size(); ++i) {
    const Json& argument = (*arguments)[i];
    strings.push_back(argument.is_string() ? argument.get<std::string>() : argument.dump());
  }
  // Work-done progress when the client asked for it with a token (LSP 3.15+).
  const Json* given = find(params, {"workDoneToken"});
  const bool progress = !command->progressTitle.empty() && given &&
                        (given->is_string() || given->is_number_integer());
  const Json token = progress ? *given : Json();
  if (progress) {
    state.transport.notify(
        "$/progress",
        {{"token", token}, {"value", {{"kind", "begin"}, {"title", command->progressTitle}}}});
  }
  const auto endProgress = [progress, token](ServerState& s) {
    if (progress) {
      s.transport.notify("$/progress", {{"token", token}, {"value", {{"kind", "end"}}}});
    }
  };

  if (command->background && state.runInBackground) {
    // The work gets its own copies: the worker goes on changing the state meanwhile.
    struct Owned {
      std::shared_ptr<const Snapshot> snapshot;
      Settings settings;
      std::vector<std::string> arguments;
      std::optional<std::vector<Diagnostic>> runtime;
    };
    auto owned = std::make_shared<Owned>(Owned{snapshot, state.settings, std::move(strings), {}});
    // A copy too: the part's path is the state's.
    std::string worldPart = state.worldPart;
    BackgroundWork background;
    background.work = [owned, command, worldPart](std::stop_token stop) {
      CommandOutput output = command->run(
          CommandContext{*owned->snapshot, owned->settings, owned->arguments, stop, worldPart});
      owned->runtime = std::move(output.runtimeDiagnostics);
      return resultOf(output);
    };
    background.then = [owned](ServerState& s) {
      keepRuntimeDiagnostics(s, *owned->snapshot, owned->runtime);
    };
    background.finally = endProgress;
    state.runInBackground(std::move(background));
    return nullptr;
  }

  CommandOutput output;
  try {
    output = command->run(
        CommandContext{*snapshot, state.settings, std::move(strings), {}, state.worldPart});
  } catch (...) {
    endProgress(state);
    throw;
  }
  endProgress(state);
  keepRuntimeDiagnostics(state, *snapshot, output.runtimeDiagnostics);
  return resultOf(output);
}

void didChangeConfiguration(ServerState& state, const Json& params) {
  applySettings(state, params.is_object() && params.contains("settings") ? params["settings"]
                                                                         : Json::object());
}

} // namespace

void applySettings(ServerState& state, const Json& value) {
  const Json& settings = value.is_object() && value.contains("rcl") ? value["rcl"] : value;
  if (!settings.is_object()) {
    return;
  }
  Settings next = state.settings;
  if (settings.contains("world") && settings["world"].is_string()) {
    next.worldPath = settings["world"].get<std::string>();
  }
  if (settings.contains("warnings") && settings["warnings"].is_boolean()) {
    next.warnings = settings["warnings"].get<bool>();
  }
  if (settings.contains("robotProfile") && settings["robotProfile"].is_string()) {
    next.robotProfile = settings["robotProfile"].get<std::string>();
  }
  if (settings.contains("docsUri") && settings["docsUri"].is_string()) {
    next.docsUri = settings["docsUri"].get<std::string>();
  }
  std::shared_ptr<const CommandTable> table;
  if (!next.robotProfile.empty()) {
    std::string error;
    table = loadRobotProfile(next.robotProfile, error);
    if (!table) {
      state.log.error(error + "; using the built-in command table");
      state.transport.notify(
          "window/showMessage",
          {{"type", 1}, {"message", "rcl: " + error + "; using the built-in commands"}});
    }
  }
  state.settings = std::move(next);
  state.documents.setCompileSettings(std::move(table), state.settings.warnings);
  diagnosticsChanged(state);
}

Json initialize(ServerState& state, const Json& params, const Json& capabilities) {
  if (!params.is_object()) {
    throw ProtocolError(ErrorCode::InvalidParams, "initialize takes an InitializeParams object");
  }
  readClientCapabilities(state,
                         params.contains("capabilities") ? params["capabilities"] : Json::object());
  if (params.contains("initializationOptions")) {
    applySettings(state, params["initializationOptions"]);
  }
  Json caps = capabilities;
  caps["positionEncoding"] = state.encoding == PositionEncoding::Utf8 ? "utf-8" : "utf-16";
  state.log.info(std::string("initialized; positions in ") +
                 (state.encoding == PositionEncoding::Utf8 ? "utf-8" : "utf-16"));
  return {{"capabilities", std::move(caps)},
          {"serverInfo", {{"name", "rcl-lsp"}, {"version", RCL_VERSION}}}};
}

void addWorkspaceHandlers(HandlerTable& table) {
  Json commands = Json::array();
  for (const WorkspaceCommand& command : workspaceCommands()) {
    commands.push_back(command.name);
  }
  table.capabilities["executeCommandProvider"] = {{"commands", std::move(commands)},
                                                  {"workDoneProgress", true}};
  table.requests["workspace/executeCommand"] = executeCommand;
  table.notifications["workspace/didChangeConfiguration"] = didChangeConfiguration;
  addOptionalFeatureHandlers(table);
}

} // namespace rcl::lsp
