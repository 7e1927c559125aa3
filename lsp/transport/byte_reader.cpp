#include "transport/byte_reader.h"

#include "support/ascii.h"

#include <algorithm>
#include <array>
#include <vector>

namespace rcl::lsp {
namespace {

using Traits = std::streambuf::traits_type;

constexpr std::size_t kChunkBytes = std::size_t{64} * 1024;

} // namespace

ByteReader::LineStatus ByteReader::readLine(std::string& line, std::size_t maxBytes) {
  line.clear();
  bool sawAnyByte = false;
  bool ended = false;
  bool tooLong = false;
  while (true) {
    const Traits::int_type next = in_.sbumpc();
    if (Traits::eq_int_type(next, Traits::eof())) {
      ended = true;
      break;
    }
    ++offset_;
    sawAnyByte = true;
    const char c = Traits::to_char_type(next);
    if (c == '\n') {
      break;
    }
    // One byte of slack so a line of exactly maxBytes can still end in "\r\n".
    if (line.size() <= maxBytes) {
      line.push_back(c);
    } else {
      tooLong = true;
    }
  }
  if (!tooLong && !line.empty() && line.back() == '\r') {
    line.pop_back();
  }
  if (line.size() > maxBytes) {
    tooLong = true;
    line.resize(maxBytes);
  }
  if (ended) {
    return sawAnyByte ? LineStatus::TruncatedAtEnd : LineStatus::EndOfInput;
  }
  return tooLong ? LineStatus::TooLong : LineStatus::Complete;
}

bool ByteReader::readExactly(std::size_t count, std::string& out) {
  out.reserve(out.size() + std::min(count, kChunkBytes * 16));
  while (count > 0) {
    const std::size_t start = out.size();
    const std::size_t wanted = std::min(count, kChunkBytes);
    out.resize(start + wanted);
    const std::streamsize got = in_.sgetn(out.data() + start, static_cast<std::streamsize>(wanted));
    out.resize(start + static_cast<std::size_t>(std::max<std::streamsize>(got, 0)));
    if (got <= 0) {
      return false;
    }
    offset_ += static_cast<std::uint64_t>(got);
    count -= static_cast<std::size_t>(got);
  }
  return true;
}

bool ByteReader::skip(std::uint64_t count) {
  std::array<char, std::size_t{16} * 1024> chunk; // scratch: deliberately not zeroed
  while (count > 0) {
    const auto wanted = static_cast<std::streamsize>(std::min<std::uint64_t>(count, chunk.size()));
    const std::streamsize got = in_.sgetn(chunk.data(), wanted);
    if (got <= 0) {
      return false;
    }
    offset_ += static_cast<std::uint64_t>(got);
    count -= static_cast<std::uint64_t>(got);
  }
  return true;
}

bool ByteReader::skipPast(std::string_view needle) {
  if (needle.empty()) {
    return true;
  }
  // Knuth–Morris–Pratt, so a partial match that fails never re-reads input.
  std::string pattern(needle);
  std::transform(pattern.begin(), pattern.end(), pattern.begin(), lowerAscii);
  std::vector<std::size_t> fallback(pattern.size(), 0);
  for (std::size_t i = 1, k = 0; i < pattern.size(); ++i) {
    while (k > 0 && pattern[i] != pattern[k]) {
      k = fallback[k - 1];
    }
    if (pattern[i] == pattern[k]) {
      ++k;
    }
    fallback[i] = k;
  }
  std::size_t matched = 0;
  while (true) {
    const Traits::int_type next = in_.sbumpc();
    if (Traits::eq_int_type(next, Traits::eof())) {
      return false;
    }
    ++offset_;
    const char c = lowerAscii(Traits::to_char_type(next));
    while (matched > 0 && c != pattern[matched]) {
      matched = fallback[matched - 1];
    }
    if (c == pattern[matched]) {
      ++matched;
    }
    if (matched == pattern.size()) {
      return true;
    }
  }
}

} // namespace rcl::lsp
