#include "transport/message_reader.h"

#include "support/ascii.h"
#include "support/trim.h"
#include "transport/logger.h"

#include <limits>
#include <string_view>

namespace rcl::lsp {
namespace {

// Real headers are a few dozen bytes; these caps bound what garbage can make us buffer.
constexpr std::size_t kMaxHeaderLineBytes = std::size_t{8} * 1024;
constexpr std::size_t kMaxHeaderLines = 64;
constexpr std::string_view kLengthHeader = "content-length:";

/// A header line or a transcript line without its spaces, tabs and a CRLF's '\r'.
std::string_view trim(std::string_view text) {
  return trimmed(text, " \t\r");
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (lowerAscii(a[i]) != lowerAscii(b[i])) {
      return false;
    }
  }
  return true;
}

std::size_t findIgnoringCase(std::string_view haystack, std::string_view needle, std::size_t from) {
  for (std::size_t i = from; i + needle.size() <= haystack.size(); ++i) {
    if (equalsIgnoringCase(haystack.substr(i, needle.size()), needle)) {
      return i;
    }
  }
  return std::string_view::npos;
}

// RFC 9110 token characters: a header name made of anything else means we are not looking at
// a header at all (typically the tail of a body whose Content-Length was too small).
bool isHeaderName(std::string_view name) {
  if (name.empty()) {
    return false;
  }
  for (const char c : name) {
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!alnum && std::string_view("!#$%&'*+-.^_`|~").find(c) == std::string_view::npos) {
      return false;
    }
  }
  return true;
}

// Printable excerpt of a rejected line for the log.
std::string excerpt(std::string_view line) {
  constexpr std::size_t kMax = 80;
  std::string out;
  for (const char c : line.substr(0, kMax)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out.push_back(c);
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out.push_back(kHex[byte >> 4]);
      out.push_back(kHex[byte & 0xf]);
    }
  }
  if (line.size() > kMax) {
    out += "...";
  }
  return out;
}

struct ParsedLength {
  bool valid = false;
  bool overflowed = false; // more digits than a uint64 holds: certainly garbage
  std::uint64_t value = 0;
};

ParsedLength parseLength(std::string_view text) {
  ParsedLength parsed;
  if (text.empty()) {
    return parsed;
  }
  for (const char c : text) {
    if (c < '0' || c > '9') {
      return parsed;
    }
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (parsed.value > (std::numeric_limits<std::uint64_t>::max() - digit) / 10) {
      parsed.overflowed = true;
      parsed.value = std::numeric_limits<std::uint64_t>::max();
    } else if (!parsed.overflowed) {
      parsed.value = parsed.value * 10 + digit;
    }
  }
  parsed.valid = true;
  return parsed;
}

} // namespace

struct ContentLengthReader::HeaderBlock {
  enum class Status { Complete, Malformed, EndOfInput };
  Status status = Status::EndOfInput;
  std::uint64_t length = 0;
  std::string offendingLine; // for Malformed: where resynchronisation starts looking
};

ContentLengthReader::ContentLengthReader(std::streambuf& in, ReaderLimits limits, Logger& log)
    : bytes_(in), limits_(limits), log_(log) {}

void ContentLengthReader::reportError(const std::string& problem) {
  countError();
  log_.error("transport: " + problem + " (input byte " + std::to_string(bytes_.offset()) + ")");
}

ReadEvent ContentLengthReader::next() {
  ReadEvent event;
  while (true) {
    if (resyncBeforeNext_) {
      resyncBeforeNext_ = false;
      if (!resynchronise("")) {
        return event;
      }
    }
    HeaderBlock block = readHeaderBlock();
    if (block.status == HeaderBlock::Status::EndOfInput) {
      return event;
    }
    if (block.status == HeaderBlock::Status::Malformed) {
      if (!resynchronise(block.offendingLine)) {
        return event;
      }
      continue;
    }
    if (block.length <= limits_.maxMessageBytes) {
      event.body.clear();
      if (!bytes_.readExactly(static_cast<std::size_t>(block.length), event.body)) {
        reportError("input ended inside a message body: got " + std::to_string(event.body.size()) +
                    " of " + std::to_string(block.length) + " bytes");
        event.body.clear();
        return event;
      }
      event.kind = ReadEvent::Kind::Message;
      return event;
    }
    event.kind = ReadEvent::Kind::Oversized;
    event.declaredBytes = block.length;
    const std::string size = "message of " + std::to_string(block.length) +
                             " bytes exceeds the limit of " +
                             std::to_string(limits_.maxMessageBytes) + " bytes";
    if (block.length <= limits_.maxSkipBytes) {
      reportError(size + "; skipping its body");
      if (!bytes_.skip(block.length)) {
        reportError("input ended inside a skipped message body");
        return ReadEvent{};
      }
    } else {
      reportError(size + " and is too large to skip; looking for the next header");
      resyncBeforeNext_ = true;
    }
    return event;
  }
}

ContentLengthReader::HeaderBlock ContentLengthReader::readHeaderBlock() {
  using Status = HeaderBlock::Status;
  const auto malformed = [this](const std::string& problem, std::string line) {
    reportError(problem + "; looking for the next header");
    HeaderBlock block;
    block.status = Status::Malformed;
    block.offendingLine = std::move(line);
    return block;
  };

  std::optional<std::uint64_t> length;
  bool started = false;
  std::size_t lines = 0;
  std::string line;
  while (true) {
    ByteReader::LineStatus status = ByteReader::LineStatus::Complete;
    if (pendingLine_) {
      line = std::move(*pendingLine_);
      pendingLine_.reset();
    } else {
      status = bytes_.readLine(line, kMaxHeaderLineBytes);
    }
    if (status == ByteReader::LineStatus::EndOfInput) {
      if (started) {
        reportError("input ended inside a header block");
      }
      return HeaderBlock{};
    }
    if (status == ByteReader::LineStatus::TruncatedAtEnd) {
      reportError("input ended inside a header line '" + excerpt(line) + "'");
      return HeaderBlock{};
    }
    if (status == ByteReader::LineStatus::TooLong) {
      return malformed("header line longer than " + std::to_string(kMaxHeaderLineBytes) + " bytes",
                       line);
    }
    if (line.empty()) {
      if (!started) {
        continue; // blank lines between messages are harmless
      }
      break;
    }
    started = true;
    if (++lines > kMaxHeaderLines) {
      return malformed("more than " + std::to_string(kMaxHeaderLines) + " header lines", line);
    }
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) {
      return malformed("header line without ':': '" + excerpt(line) + "'", line);
    }
    const std::string_view name = trim(std::string_view(line).substr(0, colon));
    const std::string_view value = trim(std::string_view(line).substr(colon + 1));
    if (!isHeaderName(name)) {
      return malformed("not a header line: '" + excerpt(line) + "'", line);
    }
    if (equalsIgnoringCase(name, "Content-Length")) {
      const ParsedLength parsed = parseLength(value);
      if (!parsed.valid) {
        const bool negative = !value.empty() && value.front() == '-';
        return malformed(std::string(negative ? "negative" : "non-numeric") + " Content-Length '" +
                             excerpt(value) + "'",
                         line);
      }
      if (length && *length != parsed.value) {
        return malformed("duplicate Content-Length with different values " +
                             std::to_string(*length) + " and " + std::string(excerpt(value)),
                         line);
      }
      length = parsed.value;
    } else if (!equalsIgnoringCase(name, "Content-Type")) {
      log_.debug("transport: ignoring header '" + excerpt(line) + "'");
    }
  }
  if (!length) {
    return malformed("header block without Content-Length", "");
  }
  HeaderBlock block;
  block.status = Status::Complete;
  block.length = *length;
  return block;
}

// Finds the next "Content-Length:" and leaves it as the pending header line. Searching the
// rejected line first recovers a header glued to the tail of a previous body; the search starts
// at its second byte so a rejected Content-Length line is not found again.
bool ContentLengthReader::resynchronise(const std::string& offendingLine) {
  const std::size_t inLine = findIgnoringCase(offendingLine, kLengthHeader, 1);
  if (inLine != std::string_view::npos) {
    pendingLine_ = offendingLine.substr(inLine);
    return true;
  }
  std::string rest;
  while (true) {
    if (!bytes_.skipPast(kLengthHeader)) {
      return false;
    }
    const ByteReader::LineStatus status = bytes_.readLine(rest, kMaxHeaderLineBytes);
    if (status == ByteReader::LineStatus::Complete) {
      pendingLine_ = "Content-Length:" + rest;
      return true;
    }
    if (status != ByteReader::LineStatus::TooLong) {
      reportError("input ended inside a header line");
      return false;
    }
  }
}

DelimitedReader::DelimitedReader(std::streambuf& in, ReaderLimits limits, Logger& log)
    : bytes_(in), limits_(limits), log_(log) {}

ReadEvent DelimitedReader::next() {
  ReadEvent event;
  bool hasContent = false;
  bool oversized = false;
  const std::uint64_t start = bytes_.offset();
  std::string line;
  const auto finish = [&]() {
    if (oversized) {
      event.kind = ReadEvent::Kind::Oversized;
      event.declaredBytes = bytes_.offset() - start;
      event.body.clear();
      countError();
      log_.error("transport: delimited message of at least " + std::to_string(event.declaredBytes) +
                 " bytes exceeds the limit of " + std::to_string(limits_.maxMessageBytes) +
                 " bytes");
    } else {
      event.kind = ReadEvent::Kind::Message;
    }
    return event;
  };
  while (true) {
    const ByteReader::LineStatus status = bytes_.readLine(line, limits_.maxMessageBytes);
    if (status == ByteReader::LineStatus::EndOfInput) {
      return (hasContent || oversized) ? finish() : ReadEvent{};
    }
    const std::string_view trimmed = trim(line);
    if (status != ByteReader::LineStatus::TooLong) {
      if (trimmed == "---") {
        if (hasContent || oversized) {
          return finish();
        }
        continue;
      }
      if (trimmed.substr(0, 2) == "//") {
        continue;
      }
    }
    if (status == ByteReader::LineStatus::TooLong ||
        event.body.size() + line.size() + 1 > limits_.maxMessageBytes) {
      oversized = true;
      std::string().swap(event.body);
    }
    if (!oversized) {
      event.body += line;
      event.body += '\n';
      hasContent = hasContent || !trimmed.empty();
    }
    if (status == ByteReader::LineStatus::TruncatedAtEnd) {
      return (hasContent || oversized) ? finish() : ReadEvent{};
    }
  }
}

} // namespace rcl::lsp
