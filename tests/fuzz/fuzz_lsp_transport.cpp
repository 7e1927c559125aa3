// rcl-fuzz-lsp-transport: any byte stream through the JSON-RPC framing of lsp/transport
// (Content-Length framing, or the delimited transcript style when the first byte is odd).
//
// Invariants beyond no crash: the loop ends at the end of input; the output is a sequence of
// exactly-sized Content-Length frames, each a JSON-RPC 2.0 response; the successful responses are
// exactly the handler's replies, one per onCall, in order, with the call's id; every other
// response is an error whose id is null, an integer or a string; ids handed to onCall are
// integers or strings.
#include "transport/logger.h"
#include "transport/stream_transport.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using rcl::lsp::Json;

[[noreturn]] void fail(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "invariant broken: %s %s\n", what, detail.c_str());
  std::abort();
}

void require(bool condition, const char* what, const std::string& detail = {}) {
  if (!condition) {
    fail(what, detail);
  }
}

class Handler final : public rcl::lsp::MessageHandler {
public:
  rcl::lsp::Transport* transport = nullptr;
  std::vector<Json> repliedIds;

  bool onNotify(std::string_view method, Json) override {
    if (method == "throw") {
      throw std::runtime_error("handler failure");
    }
    return true;
  }
  bool onCall(std::string_view method, Json, Json id) override {
    require(id.is_number_integer() || id.is_string(), "onCall id is not an integer or string",
            id.dump());
    if (method == "throw") {
      throw std::runtime_error("handler failure"); // no reply, by the transport's contract
    }
    transport->reply(id, Json{{"n", repliedIds.size()}});
    repliedIds.push_back(id);
    return true;
  }
  bool onReply(Json, Json) override { return true; }
  bool onReplyError(Json id, int, std::string, Json) override {
    require(id.is_null() || id.is_number_integer() || id.is_string(), "onReplyError id",
            id.dump());
    return true;
  }
};

std::vector<Json> parseFrames(const std::string& output) {
  std::vector<Json> messages;
  std::size_t pos = 0;
  const std::string prefix = "Content-Length: ";
  while (pos < output.size()) {
    require(output.compare(pos, prefix.size(), prefix) == 0, "output frame without header");
    pos += prefix.size();
    const std::size_t end = output.find("\r\n\r\n", pos);
    require(end != std::string::npos, "unterminated output header");
    const std::size_t length = std::stoul(output.substr(pos, end - pos));
    pos = end + 4;
    require(pos + length <= output.size(), "Content-Length runs past the output");
    Json message = Json::parse(output.substr(pos, length), nullptr, false);
    require(!message.is_discarded(), "output frame is not JSON", output.substr(pos, length));
    messages.push_back(std::move(message));
    pos += length;
  }
  return messages;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) {
    return 0;
  }
  rcl::lsp::TransportOptions options;
  options.inputStyle =
      (data[0] & 1) != 0 ? rcl::lsp::InputStyle::Delimited : rcl::lsp::InputStyle::Standard;
  options.limits.maxMessageBytes = 1 << 16;
  options.limits.maxSkipBytes = 1 << 20;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  std::ostringstream out;
  std::ostringstream logs;
  rcl::lsp::Logger logger(logs, rcl::lsp::LogLevel::Debug);
  Handler handler;
  rcl::lsp::StreamTransport transport(in, out, logger, options);
  handler.transport = &transport;
  require(transport.loop(handler) == rcl::lsp::LoopExit::EndOfInput, "loop did not end at EOF");

  size_t results = 0;
  for (const Json& message : parseFrames(out.str())) {
    require(message.is_object() && message.value("jsonrpc", "") == "2.0", "not JSON-RPC 2.0",
            message.dump());
    require(message.contains("id") && !message.contains("method"), "not a response",
            message.dump());
    const Json& id = message["id"];
    if (message.contains("result")) {
      require(!message.contains("error"), "result and error", message.dump());
      require(results < handler.repliedIds.size() && id == handler.repliedIds[results] &&
                  message["result"]["n"] == results,
              "a result the handler did not send", message.dump());
      ++results;
    } else {
      require(message.contains("error") && message["error"]["code"].is_number_integer() &&
                  message["error"]["message"].is_string(),
              "malformed error response", message.dump());
      require(id.is_null() || id.is_number_integer() || id.is_string(), "error id", id.dump());
    }
  }
  require(results == handler.repliedIds.size(), "a reply went missing");
  return 0;
}
