#include "rcl-mcp/line_transport.h"

#include "transport/json_rpc.h"
#include "transport/logger.h"

#include <istream>
#include <ostream>

namespace rcl::lsp {

LineTransport::LineTransport(std::istream& in, std::ostream& out, Logger& log,
                             std::size_t maxLineBytes, std::size_t maxNestingDepth)
    : bytes_(*in.rdbuf()), out_(out), log_(log), maxLineBytes_(maxLineBytes),
      maxNestingDepth_(maxNestingDepth) {}

void LineTransport::writeBody(const std::string& body) {
  // The bodies are compact JSON: strings escape their newlines, so one body is one line.
  std::lock_guard lock(writeMutex_);
  out_.write(body.data(), static_cast<std::streamsize>(body.size()));
  out_.put('\n');
  out_.flush();
  if (!out_ && !outputFailed_) {
    outputFailed_ = true;
    log_.error("mcp: writing to the output failed");
  }
}

LoopExit LineTransport::loop(MessageHandler& handler) {
  std::string line;
  while (!outputFailed_) {
    const ByteReader::LineStatus status = bytes_.readLine(line, maxLineBytes_);
    if (status == ByteReader::LineStatus::EndOfInput) {
      return LoopExit::EndOfInput;
    }
    if (status == ByteReader::LineStatus::TooLong) {
      writeBody(
          errorBodyWithoutId(ErrorCode::InvalidRequest,
                             "message longer than " + std::to_string(maxLineBytes_) + " bytes"));
      continue;
    }
    if (line.find_first_not_of(" \t\r") == std::string::npos) {
      if (status == ByteReader::LineStatus::TruncatedAtEnd) {
        return LoopExit::EndOfInput;
      }
      continue; // blank lines between messages are harmless
    }
    if (!dispatchMessage(line, handler, *this, log_, maxNestingDepth_)) {
      return LoopExit::Stopped;
    }
    if (status == ByteReader::LineStatus::TruncatedAtEnd) {
      return LoopExit::EndOfInput;
    }
  }
  return LoopExit::OutputFailed;
}

} // namespace rcl::lsp
