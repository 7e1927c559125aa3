// Document synchronisation and diagnostics: didOpen / didChange / didClose, the diagnostics
// pushed after each change (textDocument/publishDiagnostics, with the version) and pulled
// (textDocument/diagnostic).
#include "protocol/conversions.h"
#include "protocol/protocol_error.h"
#include "protocol/server_state.h"
#include "transport/logger.h"
#include "transport/transport.h"

#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>

namespace rcl::lsp {

std::shared_ptr<const Snapshot> ServerState::snapshotOf(const std::string& uri) {
  auto snapshot = documents.snapshot(uri);
  if (!snapshot) {
    throw ProtocolError(ErrorCode::RequestFailed,
                        "document '" + uri + "' is not open: send textDocument/didOpen first");
  }
  return snapshot;
}

void publishDiagnostics(ServerState& state, const std::string& uri) {
  if (state.client.pullDiagnostics) {
    return;
  }
  auto snapshot = state.documents.snapshot(uri);
  if (!snapshot) {
    return; // closed meanwhile; the close already cleared its diagnostics
  }
  state.log.debug("compiled " + uri + " v" + std::to_string(snapshot->version) + " in " +
                  std::to_string(snapshot->buildTime.count()) + " us");
  state.transport.notify(
      "textDocument/publishDiagnostics",
      {{"uri", uri},
       {"version", snapshot->version},
       {"diagnostics", diagnosticsJson(*snapshot, state.encoding, state.docsUri(),
                                       state.runtimeDiagnostics(uri, snapshot->version))}});
}

void diagnosticsChanged(ServerState& state) {
  const std::vector<std::string> open = state.documents.uris();
  if (open.empty()) {
    return;
  }
  if (!state.client.pullDiagnostics) {
    state.unpublished.insert(open.begin(), open.end());
  } else if (state.client.diagnosticRefresh) {
    state.transport.call("workspace/diagnostic/refresh", nullptr,
                         "rcl/" + std::to_string(state.nextRequestId++));
  }
}

namespace {

void didOpen(ServerState& state, const Json& params) {
  const Json& document = params.at("textDocument");
  const std::string uri = document.at("uri").get<std::string>();
  state.documents.open(uri, document.at("version").get<int64_t>(),
                       document.at("text").get<std::string>());
  state.unpublished.insert(uri);
}

void didChange(ServerState& state, const Json& params) {
  const Json& document = params.at("textDocument");
  const std::string uri = document.at("uri").get<std::string>();
  const int64_t version = document.at("version").get<int64_t>();
  std::vector<TextChange> changes;
  for (const Json& change : params.at("contentChanges")) {
    TextChange c;
    if (change.contains("range")) {
      c.range = rangeFromJson(change.at("range"));
    }
    c.text = change.at("text").get<std::string>();
    changes.push_back(std::move(c));
  }
  switch (state.documents.change(uri, version, changes, state.encoding)) {
  case ChangeResult::Applied:
    state.unpublished.insert(uri);
    break;
  case ChangeResult::NotOpen:
    state.log.warning("didChange for " + uri + ", which is not open: ignored");
    break;
  case ChangeResult::Stale:
    state.log.warning("didChange for " + uri + " version " + std::to_string(version) +
                      " is not newer than version " +
                      std::to_string(state.documents.version(uri).value_or(0)) + ": ignored");
    break;
  }
}

void didClose(ServerState& state, const Json& params) {
  const std::string uri = documentUri(params);
  if (!state.documents.close(uri)) {
    state.log.warning("didClose for " + uri + ", which is not open: ignored");
    return;
  }
  state.unpublished.erase(uri);
  state.sentTokens.erase(uri);
  state.runtime.erase(uri);
  if (!state.client.pullDiagnostics) {
    // An empty list clears the editor's diagnostics of the closed document (a pulling client
    // forgets them itself).
    state.transport.notify("textDocument/publishDiagnostics",
                           {{"uri", uri}, {"diagnostics", Json::array()}});
  }
}

/// The result id names the diagnostics themselves (a hash of what would be sent), not the
/// version: a settings change or rcl.runtimeVerify changes them without a new version, and an
/// edit that leaves them as they were (a comment typed) lets the client keep what it has.
std::string resultIdOf(const Json& items) {
  const size_t hash =
      std::hash<std::string>{}(items.dump(-1, ' ', false, Json::error_handler_t::replace));
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016zx", hash);
  return hex;
}

Json pullDiagnostics(ServerState& state, const Json& params) {
  auto snapshot = state.snapshotOf(documentUri(params));
  Json items = diagnosticsJson(*snapshot, state.encoding, state.docsUri(),
                               state.runtimeDiagnostics(snapshot->uri, snapshot->version));
  std::string resultId = resultIdOf(items);
  const Json* previous =
      params.contains("previousResultId") ? &params["previousResultId"] : nullptr;
  if (previous && previous->is_string() && previous->get<std::string>() == resultId) {
    return {{"kind", "unchanged"}, {"resultId", std::move(resultId)}};
  }
  return {{"kind", "full"}, {"resultId", std::move(resultId)}, {"items", std::move(items)}};
}

} // namespace

void addTextSyncHandlers(HandlerTable& table) {
  // Incremental changes (2); didSave without the text: the server has it already.
  table.capabilities["textDocumentSync"] = {
      {"openClose", true}, {"change", 2}, {"save", {{"includeText", false}}}};
  table.notifications["textDocument/didOpen"] = didOpen;
  table.notifications["textDocument/didChange"] = didChange;
  table.notifications["textDocument/didClose"] = didClose;
  table.notifications["textDocument/didSave"] = [](ServerState&, const Json&) {};
  table.capabilities["diagnosticProvider"] = {
      {"identifier", "rcl"}, {"interFileDependencies", false}, {"workspaceDiagnostics", false}};
  table.requests["textDocument/diagnostic"] = pullDiagnostics;
}

} // namespace rcl::lsp
