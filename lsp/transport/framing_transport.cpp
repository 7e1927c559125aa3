#include "transport/framing_transport.h"

#include "transport/json_rpc.h"

namespace rcl::lsp {

void FramingTransport::notify(std::string_view method, const Json& params) {
  writeBody(notificationBody(method, params));
}

void FramingTransport::call(std::string_view method, const Json& params, const Json& id) {
  writeBody(callBody(method, params, id));
}

void FramingTransport::reply(const Json& id, const Json& result) {
  writeBody(resultBody(id, result));
}

void FramingTransport::sendError(const Json& id, ErrorCode code, std::string_view message,
                                 const Json* data) {
  writeBody(errorBody(id, code, message, data));
}

} // namespace rcl::lsp
