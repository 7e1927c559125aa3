#pragma once

#include "transport/error_codes.h"
#include "transport/json_value.h"
#include "transport/message_handler.h"

#include <string_view>

namespace rcl::lsp {

enum class LoopExit {
  Stopped,      // a handler returned false
  EndOfInput,   // the input ended, possibly inside a message
  OutputFailed, // writing failed: nobody is listening any more
};

// The bottom layer of the server, as in clangd's Transport.h: moves JSON-RPC messages, knows no
// LSP method. The protocol layer sends through it and receives through a MessageHandler.
class Transport {
public:
  virtual ~Transport() = default;

  // Each message is serialised once and written as one frame, then flushed. Safe to call from
  // any thread (diagnostics are published from workers). A null `params` is left out.
  virtual void notify(std::string_view method, const Json& params) = 0;
  virtual void call(std::string_view method, const Json& params, const Json& id) = 0;
  virtual void reply(const Json& id, const Json& result) = 0;
  void replyError(const Json& id, ErrorCode code, std::string_view message) {
    sendError(id, code, message, nullptr);
  }
  void replyError(const Json& id, ErrorCode code, std::string_view message, const Json& data) {
    sendError(id, code, message, &data);
  }

  // Reads and dispatches messages until a handler returns false, the input ends or the output
  // fails. Runs on one thread.
  virtual LoopExit loop(MessageHandler& handler) = 0;

protected:
  // `data` may be null: then the error has no "data" member.
  virtual void sendError(const Json& id, ErrorCode code, std::string_view message,
                         const Json* data) = 0;
};

} // namespace rcl::lsp
