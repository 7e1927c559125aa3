#include "prompt/text.h"

namespace rcl::prompt {

std::string stringLiteral(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
    case '\\':
      out += "\\\\";
      break;
    case '"':
      out += "\\\"";
      break;
    case '\n':
      out += "\\n";
      break;
    case '\t':
      out += "\\t";
      break;
    case '\r':
      out += "\\r";
      break;
    default:
      if (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f) {
        out += c;
      }
    }
  }
  return out + "\"";
}

std::string joinWords(const std::vector<std::string>& words, std::string_view lastSeparator) {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i) {
    if (i > 0) {
      out += i + 1 == words.size() ? std::string(lastSeparator) : std::string(", ");
    }
    out += words[i];
  }
  return out;
}

std::string indentLines(std::string_view text, std::string_view indent) {
  std::string out;
  bool atLineStart = true;
  for (const char c : text) {
    if (atLineStart && c != '\n') {
      out += indent;
    }
    out += c;
    atLineStart = c == '\n';
  }
  return out;
}

} // namespace rcl::prompt
