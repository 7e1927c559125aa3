#include "transport/stream_transport.h"

#include "transport/json_rpc.h"
#include "transport/logger.h"

#include <istream>
#include <ostream>

namespace rcl::lsp {
namespace {

std::unique_ptr<MessageReader> makeReader(std::istream& in, const TransportOptions& options,
                                          Logger& log) {
  if (options.inputStyle == InputStyle::Delimited) {
    return std::make_unique<DelimitedReader>(*in.rdbuf(), options.limits, log);
  }
  return std::make_unique<ContentLengthReader>(*in.rdbuf(), options.limits, log);
}

} // namespace

StreamTransport::StreamTransport(std::istream& in, std::ostream& out, Logger& log,
                                 TransportOptions options)
    : out_(out), log_(log), options_(options), reader_(makeReader(in, options_, log)) {}

StreamTransport::~StreamTransport() = default;

void StreamTransport::writeBody(const std::string& body) {
  const std::string header = "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n";
  std::lock_guard lock(writeMutex_);
  out_.write(header.data(), static_cast<std::streamsize>(header.size()));
  out_.write(body.data(), static_cast<std::streamsize>(body.size()));
  out_.flush();
  if (!out_ && !outputFailed_.exchange(true)) {
    log_.error("transport: writing to the output failed; dropping this and later messages");
  }
}

LoopExit StreamTransport::loop(MessageHandler& handler) {
  while (!outputFailed_) {
    ReadEvent event = reader_->next();
    switch (event.kind) {
    case ReadEvent::Kind::EndOfInput:
      log_.info("transport: end of input");
      return LoopExit::EndOfInput;
    case ReadEvent::Kind::Oversized:
      writeBody(errorBodyWithoutId(ErrorCode::InvalidRequest,
                                   "message of " + std::to_string(event.declaredBytes) +
                                       " bytes exceeds the limit of " +
                                       std::to_string(options_.limits.maxMessageBytes) + " bytes"));
      break;
    case ReadEvent::Kind::Message:
      if (!dispatchMessage(event.body, handler, *this, log_, options_.maxNestingDepth)) {
        return LoopExit::Stopped;
      }
      break;
    }
  }
  return LoopExit::OutputFailed;
}

} // namespace rcl::lsp
