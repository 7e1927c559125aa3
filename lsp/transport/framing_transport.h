#pragma once

#include "transport/transport.h"

#include <string>

namespace rcl::lsp {

// A Transport that serialises each message once (transport/json_rpc.h) and leaves only the
// framing to its subclass: Content-Length frames (StreamTransport), one line a message (rcl-mcp's
// LineTransport). A Transport that wraps another one (a test's recorder) derives from Transport.
class FramingTransport : public Transport {
public:
  void notify(std::string_view method, const Json& params) final;
  void call(std::string_view method, const Json& params, const Json& id) final;
  void reply(const Json& id, const Json& result) final;

protected:
  // Writes one serialised message in the subclass's framing and flushes it; from any thread.
  virtual void writeBody(const std::string& body) = 0;

private:
  void sendError(const Json& id, ErrorCode code, std::string_view message, const Json* data) final;
};

} // namespace rcl::lsp
