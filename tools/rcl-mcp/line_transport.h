#pragma once
// JSON-RPC over the MCP stdio transport: one message per line, in and out (no Content-Length
// headers, no embedded newlines). The transport's own StreamTransport always writes
// Content-Length frames, so this is a second Transport over the same parsing and dispatch
// (transport/json_rpc.h): bodies that are not JSON get ParseError, non-requests
// InvalidRequest, and the loop goes on.
#include "transport/byte_reader.h"
#include "transport/framing_transport.h"

#include <cstddef>
#include <iosfwd>
#include <mutex>

namespace rcl::lsp {

class Logger;

class LineTransport final : public FramingTransport {
public:
  /// Lines longer than `maxLineBytes` are refused (InvalidRequest, id null) and skipped.
  LineTransport(std::istream& in, std::ostream& out, Logger& log,
                std::size_t maxLineBytes = std::size_t{16} << 20,
                std::size_t maxNestingDepth = 200);

  LoopExit loop(MessageHandler& handler) override;

private:
  void writeBody(const std::string& body) override;

  ByteReader bytes_;
  std::ostream& out_;
  Logger& log_;
  std::size_t maxLineBytes_;
  std::size_t maxNestingDepth_;
  std::mutex writeMutex_;
  bool outputFailed_ = false;
};

} // namespace rcl::lsp
