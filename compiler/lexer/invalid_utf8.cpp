// What the lexer says about bytes that are not UTF-8 (L007).
//
// Invalid UTF-8: one L007 per maximal run of bytes that start no valid sequence (overlong
// forms, surrogates, values past U+10FFFF, stray continuation bytes, truncated sequences),
// also inside strings and comments; outside them the bytes are dropped.

#include "diagnostics/codes.h"
#include "lexer/lexer_internal.h"

#include <string>

namespace rcl::lexer_detail {

namespace {

std::string hexByte(unsigned char byte) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  return std::string("0x") + kHex[byte >> 4] + kHex[byte & 0xF];
}

} // namespace

uint32_t Lexer::invalidUtf8(uint32_t begin) {
  uint32_t p = begin;
  while (p < size_ && byteAt(p) >= 0x80 && utf8SequenceLength(text_, p) == 0) {
    ++p;
  }
  std::string bytes;
  for (uint32_t i = begin; i < p && i < begin + 4; ++i) {
    bytes += (i == begin ? "" : " ") + hexByte(byteAt(i));
  }
  if (p - begin > 4) {
    bytes += " ...";
  }
  const bool one = p - begin == 1;
  Diagnostic* d = report(codes::InvalidUtf8, TextRange{begin, p},
                         std::string("invalid UTF-8: ") + (one ? "the byte " : "the bytes ") +
                             bytes + (one ? " is not" : " are not") + " valid UTF-8 text",
                         "save the file as UTF-8, or remove these bytes");
  addFix(d, one ? "Remove the byte" : "Remove the bytes", TextRange{begin, p}, "");
  return p;
}

void Lexer::invalidUtf8In(uint32_t begin, uint32_t end) {
  for (uint32_t i = begin; i < end;) {
    const uint32_t n = byteAt(i) < 0x80 ? 1 : utf8SequenceLength(text_, i);
    i = n == 0 ? invalidUtf8(i) : i + n;
  }
}

} // namespace rcl::lexer_detail
