#pragma once

#include "transport/byte_reader.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <streambuf>
#include <string>

namespace rcl::lsp {

class Logger;

struct ReaderLimits {
  // Bodies up to this size are read; bigger ones are refused without being allocated.
  std::size_t maxMessageBytes = std::size_t{64} << 20;
  // A refused body up to this size is streamed away so the stream stays in sync; a bigger
  // Content-Length (2^63, say) is taken for garbage and the reader rescans for a header instead.
  std::uint64_t maxSkipBytes = std::uint64_t{1} << 30;
};

struct ReadEvent {
  enum class Kind {
    Message,    // `body` holds one message's bytes (not yet known to be JSON)
    Oversized,  // a message of `declaredBytes` was refused; the peer should be told
    EndOfInput, // the input ended (possibly inside a message: that was logged)
  };
  Kind kind = Kind::EndOfInput;
  std::string body;
  std::uint64_t declaredBytes = 0;
};

// Splits a byte stream into message bodies. Framing problems are logged and recovered from;
// they never reach the caller except as the messages that could not be read.
class MessageReader {
public:
  virtual ~MessageReader() = default;
  virtual ReadEvent next() = 0;
  // Framing problems seen so far (each was logged as an error).
  std::size_t errorCount() const { return errors_; }

protected:
  void countError() { ++errors_; }

private:
  std::size_t errors_ = 0;
};

// The LSP base protocol: "Content-Length: N" headers (CRLF or bare LF, names case-insensitive,
// Content-Type and unknown headers ignored), an empty line, then N bytes.
class ContentLengthReader final : public MessageReader {
public:
  ContentLengthReader(std::streambuf& in, ReaderLimits limits, Logger& log);
  ReadEvent next() override;

private:
  struct HeaderBlock;
  HeaderBlock readHeaderBlock();
  bool resynchronise(const std::string& offendingLine);
  void reportError(const std::string& problem);

  ByteReader bytes_;
  ReaderLimits limits_;
  Logger& log_;
  // A header line already taken from the input by resynchronisation, read before the input.
  std::optional<std::string> pendingLine_;
  bool resyncBeforeNext_ = false;
};

// Test transcripts: JSON texts separated by lines holding only "---"; lines starting with "//"
// are comments. Like clangd's -input-style=delimited.
class DelimitedReader final : public MessageReader {
public:
  DelimitedReader(std::streambuf& in, ReaderLimits limits, Logger& log);
  ReadEvent next() override;

private:
  ByteReader bytes_;
  ReaderLimits limits_;
  Logger& log_;
};

} // namespace rcl::lsp
