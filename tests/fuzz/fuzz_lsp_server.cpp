// rcl-fuzz-lsp-server: any byte stream through the whole language server (transport framing,
// lifecycle, dispatch, every handler, the analysis), as rcl-lsp runs it on stdin.
//
// Invariant beyond no crash (lsp/protocol/lsp_server.h: "guarantees exactly one reply per
// request"): every request the transport hands the server (onCall, seen here by a proxy
// handler) gets exactly one reply or error from it, with its id, by the time finish() returns.
// Errors the transport itself sends for unreadable messages are not requests and not counted.
#include "protocol/lsp_server.h"
#include "transport/logger.h"
#include "transport/stream_transport.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <sstream>
#include <string>

namespace {

using rcl::lsp::Json;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "invariant broken: %s\n", what.c_str());
  std::abort();
}

/// The server's transport: forwards everything to the real one, counting replies by id.
class CountingTransport final : public rcl::lsp::Transport {
public:
  explicit CountingTransport(rcl::lsp::Transport& inner) : inner_(inner) {}
  std::map<std::string, int> replies;

  void notify(std::string_view method, const Json& params) override { inner_.notify(method, params); }
  void call(std::string_view method, const Json& params, const Json& id) override {
    inner_.call(method, params, id);
  }
  void reply(const Json& id, const Json& result) override {
    count(id);
    inner_.reply(id, result);
  }
  rcl::lsp::LoopExit loop(rcl::lsp::MessageHandler& handler) override { return inner_.loop(handler); }

private:
  void sendError(const Json& id, rcl::lsp::ErrorCode code, std::string_view message,
                 const Json* data) override {
    count(id);
    if (data != nullptr) {
      inner_.replyError(id, code, message, *data);
    } else {
      inner_.replyError(id, code, message);
    }
  }
  void count(const Json& id) {
    const std::lock_guard<std::mutex> lock(mutex_); // replies come from the server's worker
    ++replies[id.dump()];
  }
  rcl::lsp::Transport& inner_;
  std::mutex mutex_;
};

/// Between the transport and the server: records every request id, forwards everything.
class Proxy final : public rcl::lsp::MessageHandler {
public:
  explicit Proxy(rcl::lsp::MessageHandler& server) : server_(server) {}
  std::map<std::string, int> requests;

  bool onNotify(std::string_view method, Json params) override {
    return server_.onNotify(method, std::move(params));
  }
  bool onCall(std::string_view method, Json params, Json id) override {
    ++requests[id.dump()];
    return server_.onCall(method, std::move(params), std::move(id));
  }
  bool onReply(Json id, Json result) override { return server_.onReply(std::move(id), std::move(result)); }
  bool onReplyError(Json id, int code, std::string message, Json data) override {
    return server_.onReplyError(std::move(id), code, std::move(message), std::move(data));
  }

private:
  rcl::lsp::MessageHandler& server_;
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) {
    return 0;
  }
  rcl::lsp::TransportOptions options;
  options.inputStyle =
      (data[0] & 1) != 0 ? rcl::lsp::InputStyle::Delimited : rcl::lsp::InputStyle::Standard;
  options.limits.maxMessageBytes = 1 << 20;
  options.limits.maxSkipBytes = 1 << 20;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  std::ostringstream out;
  std::ostringstream logs;
  rcl::lsp::Logger logger(logs, rcl::lsp::LogLevel::Debug);
  rcl::lsp::StreamTransport stream(in, out, logger, options);
  CountingTransport transport(stream);
  std::map<std::string, int> requests;
  {
    rcl::lsp::LspServer server(transport, logger, rcl::lsp::ServerOptions{});
    Proxy proxy(server);
    transport.loop(proxy);
    server.finish();
    requests = proxy.requests;
  }
  for (const auto& [id, count] : requests) {
    const auto it = transport.replies.find(id);
    const int replied = it == transport.replies.end() ? 0 : it->second;
    if (replied != count) {
      fail("request id " + id + " was sent " + std::to_string(count) + " times and answered " +
           std::to_string(replied) + " times");
    }
  }
  for (const auto& [id, count] : transport.replies) {
    if (requests.find(id) == requests.end()) {
      fail("a reply to id " + id + ", which no request had");
    }
  }
  return 0;
}
