#pragma once
// The protocol adapter, as clangd's ClangdLSPServer: receives JSON-RPC messages from the
// transport, follows the LSP lifecycle, dispatches each method to its handler and guarantees
// exactly one reply per request.
//
// Threads: the transport's loop (the caller's thread) only queues messages and records
// $/cancelRequest; one worker thread runs every handler in arrival order, so handlers share
// state without locks and a cancellation can overtake the request it cancels. A request still
// queued when its cancellation arrives is answered with RequestCancelled. A long request
// (rcl.runtimeVerify) hands its work to the background lane, one thread (BackgroundWork),
// so the worker answers other requests meanwhile; cancelling it requests its stop token and it
// is answered RequestCancelled. A quick request already running finishes normally. shutdown
// waits for the background work and answers it before it is answered itself.
//
// Replies: a handler returns its result or throws; ProtocolError becomes its error code, a
// malformed params value InvalidParams, anything else InternalError. The server never dies of
// a request.
//
// Lifecycle (LSP 3.17): requests before initialize get ServerNotInitialized and notifications
// are dropped; a second initialize is InvalidRequest; after shutdown every request is
// InvalidRequest; exit ends the loop with status 0 after shutdown, 1 without.

#include "transport/message_handler.h"

#include <memory>
#include <string>

namespace rcl::lsp {

class Logger;
class Transport;

struct ServerOptions {
  /// Where docs/diagnostics.md is, for codeDescription links; a setting can override it.
  std::string docsUri;
  /// The executable rclc-world, which runs the verifier for rcl.runtimeVerify in a child
  /// process (server/runtime_verify.h); empty: that command fails saying so.
  std::string worldPart;
};

class LspServer final : public MessageHandler {
public:
  LspServer(Transport& transport, Logger& log, ServerOptions options);
  ~LspServer() override;

  bool onNotify(std::string_view method, Json params) override;
  bool onCall(std::string_view method, Json params, Json id) override;
  bool onReply(Json id, Json result) override;
  bool onReplyError(Json id, int code, std::string message, Json data) override;

  /// Handles what is still queued, stops the worker and returns the exit status: 0 after
  /// shutdown and exit, 1 otherwise (exit without shutdown, or the input ended).
  int finish();

  struct Impl;

private:
  std::unique_ptr<Impl> impl_;
};

/// Runs a server on `transport` until exit or the end of the input; returns the exit status.
int runServer(Transport& transport, Logger& log, ServerOptions options);

} // namespace rcl::lsp
