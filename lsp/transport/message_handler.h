#pragma once

#include "transport/json_value.h"

#include <string>
#include <string_view>

namespace rcl::lsp {

// Receives the messages the transport reads. Each callback returns false to end the loop (the
// protocol layer does so after "exit"). `params` is null when the message had none.
//
// The transport does not track requests: answering every onCall exactly once (clangd's
// ReplyOnce) and matching onReply ids to calls are the protocol layer's job. An exception that
// escapes a callback is logged and the loop goes on, but no reply is sent for it.
class MessageHandler {
public:
  virtual ~MessageHandler() = default;

  virtual bool onNotify(std::string_view method, Json params) = 0;
  // `id` is an integer or a string.
  virtual bool onCall(std::string_view method, Json params, Json id) = 0;
  // A successful response to one of our calls.
  virtual bool onReply(Json id, Json result) = 0;
  // An error response; `data` is null when absent. `id` may be null (the peer could not read it).
  virtual bool onReplyError(Json id, int code, std::string message, Json data) = 0;
};

} // namespace rcl::lsp
