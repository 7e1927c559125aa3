#pragma once

#include "transport/framing_transport.h"
#include "transport/message_reader.h"

#include <atomic>
#include <cstddef>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <string>

namespace rcl::lsp {

class Logger;

enum class InputStyle {
  Standard,  // Content-Length framing, as editors send it
  Delimited, // JSON texts separated by "---" lines, "//" comments: hand-written test transcripts
};

struct TransportOptions {
  InputStyle inputStyle = InputStyle::Standard;
  ReaderLimits limits;
  // Deeper bodies are answered with ParseError before they reach the JSON parser.
  std::size_t maxNestingDepth = 1000;
};

// JSON-RPC over a pair of streams (stdin/stdout through FdInputBuffer/FdOutputBuffer, or string
// streams in tests). Output is always Content-Length framed, whatever the input style.
class StreamTransport final : public FramingTransport {
public:
  // The streams and the logger must outlive the transport.
  StreamTransport(std::istream& in, std::ostream& out, Logger& log, TransportOptions options = {});
  ~StreamTransport() override;

  LoopExit loop(MessageHandler& handler) override;

  // Framing problems the reader recovered from (each was logged).
  std::size_t framingErrors() const { return reader_->errorCount(); }

private:
  void writeBody(const std::string& body) override;

  std::ostream& out_;
  Logger& log_;
  TransportOptions options_;
  std::unique_ptr<MessageReader> reader_;
  std::mutex writeMutex_;
  std::atomic<bool> outputFailed_{false};
};

} // namespace rcl::lsp
