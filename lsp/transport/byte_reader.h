#pragma once

#include <cstddef>
#include <cstdint>
#include <streambuf>
#include <string>
#include <string_view>

namespace rcl::lsp {

// Bounded reads from a std::streambuf. Every operation consumes input and allocates at most what
// its caller allows, so no byte sequence can make the transport allocate without limit or spin.
class ByteReader {
public:
  explicit ByteReader(std::streambuf& in) : in_(in) {}

  enum class LineStatus {
    Complete,       // a line ended by '\n'
    TooLong,        // longer than the limit: the rest of it was consumed and dropped
    EndOfInput,     // input ended before the first byte
    TruncatedAtEnd, // input ended inside the line
  };

  // Reads through the next '\n'. `line` receives at most `maxBytes` bytes of it, without the
  // "\n" or "\r\n" terminator.
  LineStatus readLine(std::string& line, std::size_t maxBytes);

  // Appends exactly `count` bytes to `out`, growing it as bytes arrive rather than up front;
  // false if the input ends first.
  bool readExactly(std::size_t count, std::string& out);

  // Discards `count` bytes; false if the input ends first.
  bool skip(std::uint64_t count);

  // Consumes input through the first ASCII-case-insensitive occurrence of `needle`;
  // false if the input ends first.
  bool skipPast(std::string_view needle);

  // Bytes consumed so far; log messages use it to say where a problem was.
  std::uint64_t offset() const { return offset_; }

private:
  std::streambuf& in_;
  std::uint64_t offset_ = 0;
};

} // namespace rcl::lsp
