#pragma once

#include "transport/error_codes.h"
#include "transport/json_value.h"

#include <cstddef>
#include <string>
#include <string_view>

// The one translation unit of the transport that includes the JSON library: message bodies
// in and out.
namespace rcl::lsp {

class Logger;
class MessageHandler;
class Transport;

// JSON-RPC 2.0 bodies, serialised once (params are not copied). Never throws: strings that are
// not UTF-8 get U+FFFD replacements rather than failing the whole message.
std::string notificationBody(std::string_view method, const Json& params);
std::string callBody(std::string_view method, const Json& params, const Json& id);
std::string resultBody(const Json& id, const Json& result);
std::string errorBody(const Json& id, ErrorCode code, std::string_view message, const Json* data);
// An error response with "id": null, for a message whose id could not be read.
std::string errorBodyWithoutId(ErrorCode code, std::string_view message);

// Parses one message body and hands it to `handler`. Bodies that are not JSON get a ParseError
// response, JSON that is not a JSON-RPC request or notification an InvalidRequest response
// (written through `replies`); malformed responses are logged and dropped, since answering a
// response is not allowed. Returns false when the handler asked to stop.
bool dispatchMessage(std::string_view body, MessageHandler& handler, Transport& replies,
                     Logger& log, std::size_t maxNestingDepth);

} // namespace rcl::lsp
