#pragma once
// A request that fails in a way the client should hear about: the dispatcher turns it into
// exactly one error response with this code.

#include "transport/error_codes.h"

#include <stdexcept>
#include <string>

namespace rcl::lsp {

class ProtocolError : public std::runtime_error {
public:
  ProtocolError(ErrorCode code, const std::string& message)
      : std::runtime_error(message), code_(code) {}
  ErrorCode code() const { return code_; }

private:
  ErrorCode code_;
};

} // namespace rcl::lsp
