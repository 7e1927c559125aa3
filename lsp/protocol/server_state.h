#pragma once
// What the request handlers share: the negotiated protocol details, the settings, the open
// documents. Owned by LspServer and touched only from its worker thread, so it needs no locks;
// work handed to the background lane (BackgroundWork) gets copies of what it reads.

#include "analysis/positions.h"
#include "server/document_store.h"
#include "server/settings.h"
#include "server/world_objects.h"
#include "transport/json_value.h"

#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <stop_token>
#include <string>
#include <vector>

namespace rcl::lsp {

class Logger;
class Transport;

/// The parts of the client's capabilities the server acts on.
struct ClientCapabilities {
  bool snippets = false; // completionItem.snippetSupport
  /// Documentation formats (hover.contentFormat, completionItem.documentationFormat,
  /// signatureInformation.documentationFormat): Markdown when the list names it, or for hover
  /// when no list is given; otherwise plain text, never Markdown sent as plain text.
  bool markdownCompletion = false;
  bool markdownHover = true;
  bool markdownSignature = false;
  bool relatedInformation = true;
  bool workDoneProgress = false; // window.workDoneProgress
  /// textDocument.diagnostic is declared: the client pulls diagnostics, so none are pushed
  /// (a client that did both would show every diagnostic twice).
  bool pullDiagnostics = false;
  /// workspace.diagnostics.refreshSupport: the server may ask a pulling client to pull again
  /// when diagnostics change without an edit (settings, rcl.runtimeVerify).
  bool diagnosticRefresh = false;
};

struct ServerState;

/// A request's work that runs off the worker thread (a verification), so the worker answers
/// other requests meanwhile: `work` runs on the background lane (one thread, jobs in arrival
/// order), with a stop token that the client's $/cancelRequest requests; then, back on the
/// worker thread, `finally` runs however it ended, and `then` after `work` returned, before the
/// reply is sent. `work` returns the reply's result or throws as a handler does; one that ends
/// by throwing after a cancellation is answered RequestCancelled. Every request is still
/// answered exactly once.
struct BackgroundWork {
  std::function<Json(std::stop_token)> work;
  std::function<void(ServerState&)> then;
  std::function<void(ServerState&)> finally;
};

struct ServerState {
  ServerState(Transport& transport, Logger& log, std::string defaultDocsUri, std::string worldPart)
      : transport(transport), log(log), worlds(log), defaultDocsUri(std::move(defaultDocsUri)),
        worldPart(std::move(worldPart)) {}

  Transport& transport;
  Logger& log;
  PositionEncoding encoding = PositionEncoding::Utf16;
  ClientCapabilities client;
  Settings settings;
  DocumentStore documents;
  WorldObjects worlds;
  std::string defaultDocsUri;
  /// rclc-world, for rcl.runtimeVerify (ServerOptions::worldPart).
  std::string worldPart;
  /// Documents changed since their diagnostics were last published.
  std::set<std::string> unpublished;
  /// The last semantic tokens sent per document, for semanticTokens/full/delta.
  struct SentTokens {
    std::string resultId;
    std::vector<uint32_t> data;
  };
  std::map<std::string, SentTokens, std::less<>> sentTokens;
  uint64_t nextResultId = 1;
  /// Ids of the requests the server sent the client ("rcl/1", ...), for their responses.
  uint64_t nextRequestId = 1;
  /// Runtime diagnostics of the last rcl.runtimeVerify per document, for the version they
  /// were computed on: published beside the compile diagnostics until the document changes.
  struct RuntimeDiagnostics {
    int64_t version = 0;
    std::vector<Diagnostic> diagnostics;
  };
  std::map<std::string, RuntimeDiagnostics, std::less<>> runtime;
  /// The runtime diagnostics still valid for this version of a document, or null.
  const std::vector<Diagnostic>* runtimeDiagnostics(const std::string& uri, int64_t version) const {
    const auto it = runtime.find(uri);
    return it != runtime.end() && it->second.version == version ? &it->second.diagnostics : nullptr;
  }

  /// While a request handler runs: hands the request to the background lane (the handler then
  /// returns, its value is ignored, and the reply comes when the work ends). Set by LspServer.
  std::function<void(BackgroundWork)> runInBackground;

  const std::string& docsUri() const {
    return settings.docsUri.empty() ? defaultDocsUri : settings.docsUri;
  }
  /// The snapshot of an open document; a ProtocolError (RequestFailed) naming the document when
  /// it is not open.
  std::shared_ptr<const Snapshot> snapshotOf(const std::string& uri);
};

using RequestHandler = std::function<Json(ServerState&, const Json& params)>;
using NotificationHandler = std::function<void(ServerState&, const Json& params)>;

struct HandlerTable {
  std::map<std::string, RequestHandler, std::less<>> requests;
  std::map<std::string, NotificationHandler, std::less<>> notifications;
  /// The ServerCapabilities initialize answers. Whoever adds a feature's handler declares its
  /// capability in the same place, so a feature is never advertised without its handler or
  /// handled without being advertised.
  Json capabilities = Json::object();
};

// Each file of the protocol layer adds its methods and the capabilities that announce them.
void addTextSyncHandlers(HandlerTable& table);
void addLanguageFeatureHandlers(HandlerTable& table);
void addWorkspaceHandlers(HandlerTable& table);

/// initialize: reads the client's capabilities and options into `state`, returns the result
/// with the server's `capabilities` (HandlerTable::capabilities).
Json initialize(ServerState& state, const Json& params, const Json& capabilities);
/// Reads rcl settings (an object, or one with an "rcl" member) into `state` and recompiles.
void applySettings(ServerState& state, const Json& settings);
/// Publishes the current diagnostics of `uri` with its version; to a client that pulls them,
/// nothing (it asks with textDocument/diagnostic after each change).
void publishDiagnostics(ServerState& state, const std::string& uri);
/// Diagnostics of open documents changed without an edit: a pushing client gets them published
/// after the current message, a pulling one a workspace/diagnostic/refresh request (when it
/// supports it).
void diagnosticsChanged(ServerState& state);

} // namespace rcl::lsp
