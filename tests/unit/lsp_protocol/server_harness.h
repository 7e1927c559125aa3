#pragma once
// Runs the real server (LspServer over a StreamTransport) on a byte string and collects what
// it wrote: each frame parsed, plus the exit status and the log. No part of the server is
// replaced; only stdin and stdout are strings.

#include "protocol/lsp_server.h"
#include "transport/logger.h"
#include "transport/stream_transport.h"

#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rcl::lsp::testing {

struct ServerRun {
  std::vector<nlohmann::json> messages; // every frame the server wrote, in order
  int exitStatus = -1;
  std::string log;
};

/// Splits Content-Length framed output into JSON bodies; throws on a malformed frame (the
/// server must never write one).
inline std::vector<nlohmann::json> parseFrames(const std::string& out) {
  std::vector<nlohmann::json> messages;
  size_t at = 0;
  while (at < out.size()) {
    const size_t headerEnd = out.find("\r\n\r\n", at);
    if (headerEnd == std::string::npos || out.compare(at, 16, "Content-Length: ") != 0) {
      throw std::runtime_error("malformed frame at byte " + std::to_string(at));
    }
    const size_t length = std::stoul(out.substr(at + 16, headerEnd - at - 16));
    messages.push_back(nlohmann::json::parse(out.substr(headerEnd + 4, length)));
    at = headerEnd + 4 + length;
  }
  return messages;
}

/// The options the tests run the server with: rcl.runtimeVerify runs the built rclc-world
/// (RCL_WORLD_PART, set by the tests' CMakeLists.txt) when the test binary knows it.
inline ServerOptions testServerOptions() {
  ServerOptions options{"file:///docs/diagnostics.md", {}};
#ifdef RCL_WORLD_PART
  options.worldPart = RCL_WORLD_PART;
#endif
  return options;
}

inline ServerRun runServerOn(const std::string& input, InputStyle style, ReaderLimits limits = {},
                             ServerOptions serverOptions = testServerOptions()) {
  std::istringstream in(input);
  std::ostringstream out;
  std::ostringstream logText;
  ServerRun run;
  {
    Logger log(logText, LogLevel::Debug);
    TransportOptions options;
    options.inputStyle = style;
    options.limits = limits;
    StreamTransport transport(in, out, log, options);
    run.exitStatus = runServer(transport, log, std::move(serverOptions));
  }
  run.messages = parseFrames(out.str());
  run.log = logText.str();
  return run;
}

/// A Content-Length frame around `body`.
inline std::string frame(const std::string& body) {
  return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

/// The server's response to request `id`, or null when there is none; fails the test when
/// there are several.
inline const nlohmann::json* responseTo(const ServerRun& run, const nlohmann::json& id) {
  const nlohmann::json* found = nullptr;
  for (const auto& m : run.messages) {
    if (!m.contains("method") && m.contains("id") && m["id"] == id) {
      if (found) {
        throw std::runtime_error("two responses to " + id.dump());
      }
      found = &m;
    }
  }
  return found;
}

/// A JSON-RPC request; a null `params` is left out.
inline nlohmann::json request(int id, const std::string& method,
                              nlohmann::json params = nlohmann::json::object()) {
  nlohmann::json m = {{"jsonrpc", "2.0"}, {"id", id}, {"method", method}};
  if (!params.is_null()) {
    m["params"] = std::move(params);
  }
  return m;
}

/// A JSON-RPC notification; a null `params` is left out.
inline nlohmann::json notification(const std::string& method,
                                   nlohmann::json params = nlohmann::json::object()) {
  nlohmann::json m = {{"jsonrpc", "2.0"}, {"method", method}};
  if (!params.is_null()) {
    m["params"] = std::move(params);
  }
  return m;
}

/// The result of request `id`; throws when the server sent none (or an error).
inline const nlohmann::json& resultOf(const ServerRun& run, int id) {
  const nlohmann::json* response = responseTo(run, id);
  if (response == nullptr || !response->contains("result")) {
    throw std::runtime_error("no result for request " + std::to_string(id));
  }
  return (*response)["result"];
}

/// The meta model cannot check a response to a method it does not define; a MethodNotFound
/// error is exactly the right answer to one, so that one complaint is dropped.
inline std::vector<std::string> withoutUnknownMethod(std::vector<std::string> violations,
                                                     const nlohmann::json& message) {
  if (message.contains("error") && message["error"].value("code", 0) == -32601) {
    std::erase_if(violations, [](const std::string& v) {
      return v.find("is not in the model") != std::string::npos;
    });
  }
  return violations;
}

} // namespace rcl::lsp::testing
