#pragma once
// Random edits of the kinds a person (or an editor) makes while typing, for the property tests
// that hold an incremental phase to the same phase from scratch (the parse:
// tests/unit/parser/incremental_parse_test.cpp; the analysis:
// tests/unit/sema/incremental_analysis_test.cpp).

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace rcl::testing {

/// One random edit of the kinds a person (or an editor) makes while typing.
class Editor {
public:
  /// `snippets`, when given, are inserted besides the built-in ones.
  explicit Editor(uint32_t seed, std::vector<std::string> snippets = {})
      : random_(seed), extra_(std::move(snippets)) {}

  std::string edit(const std::string& text, std::string& description) {
    static const std::vector<std::string> kCharacters = {" ", "\t", "\n", "(",  ")",  "[", "]", ":",
                                                         ";", "\"", "'",  "#",  "x",  "1", "=", ",",
                                                         "+", ".",  "-",  "\\", "\r", "{", "é"};
    static const std::vector<std::string> kSnippets = {"if x:\n",
                                                       "    ",
                                                       "say 1;\n",
                                                       "elif y > 2:\n",
                                                       "else:\n",
                                                       "graps \"cup\";\n",
                                                       "\"\"\"",
                                                       "for i in [1, 2]:\n",
                                                       "while True:\n",
                                                       "    pass;\n",
                                                       "x = (1 +\n",
                                                       "]\n",
                                                       "if __name__ == \"__main__\":\n",
                                                       "y = \"unterminated\n",
                                                       "goto 1, 2, 0;",
                                                       "SLAM;\n",
                                                       "x, y = 1, 2;\n",
                                                       "break;\n",
                                                       "  ",
                                                       "def main():\n",
                                                       "\n\n",
                                                       "# a comment\n",
                                                       "objs = get_objects;\n"};
    const size_t at = position(text);
    std::string next = text;
    if (!extra_.empty() && pick(4) == 0) {
      const std::string& s = extra_[pick(extra_.size())];
      next.insert(at, s);
      description = "insert " + quote(s) + " at " + std::to_string(at);
      return next;
    }
    switch (pick(8)) {
    case 0:
    case 1: {
      const std::string& c = kCharacters[pick(kCharacters.size())];
      next.insert(at, c);
      description = "insert " + quote(c) + " at " + std::to_string(at);
      break;
    }
    case 2: {
      const std::string& s = kSnippets[pick(kSnippets.size())];
      next.insert(at, s);
      description = "insert " + quote(s) + " at " + std::to_string(at);
      break;
    }
    case 3:
    case 4: {
      const size_t count = std::min(text.size() - at, 1 + pick(pick(4) == 0 ? 40 : 3));
      next.erase(at, count);
      description = "delete " + std::to_string(count) + " at " + std::to_string(at);
      break;
    }
    case 5: { // delete or duplicate a whole line
      const size_t begin = lineStart(text, at);
      const size_t end = std::min(text.size(), text.find('\n', at) + 1);
      const std::string line = text.substr(begin, end - begin);
      if (pick(2) == 0) {
        next.erase(begin, end - begin);
        description = "delete the line at " + std::to_string(begin);
      } else {
        next.insert(begin, line);
        description = "duplicate the line at " + std::to_string(begin);
      }
      break;
    }
    case 6: { // indent or unindent a line
      const size_t begin = lineStart(text, at);
      if (pick(2) == 0) {
        next.insert(begin, "    ");
        description = "indent the line at " + std::to_string(begin);
      } else {
        size_t n = 0;
        while (n < 4 && begin + n < next.size() && next[begin + n] == ' ') {
          ++n;
        }
        next.erase(begin, n);
        description = "unindent the line at " + std::to_string(begin);
      }
      break;
    }
    default: { // replace a character
      if (at < next.size()) {
        const std::string& c = kCharacters[pick(kCharacters.size())];
        next.replace(at, 1, c);
        description = "replace at " + std::to_string(at) + " with " + quote(c);
      }
      break;
    }
    }
    return next;
  }

private:
  size_t pick(size_t n) {
    return n == 0 ? 0 : std::uniform_int_distribution<size_t>(0, n - 1)(random_);
  }
  size_t position(const std::string& text) {
    if (text.empty()) {
      return 0;
    }
    size_t at = pick(text.size() + 1);
    switch (pick(3)) {
    case 0:
      return lineStart(text, std::min(at, text.size() - 1));
    case 1: {
      const size_t end = text.find('\n', at);
      return end == std::string::npos ? text.size() : end;
    }
    default:
      return at;
    }
  }
  static size_t lineStart(const std::string& text, size_t at) {
    const size_t nl = at == 0 ? std::string::npos : text.rfind('\n', at - 1);
    return nl == std::string::npos ? 0 : nl + 1;
  }
  static std::string quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
      out += c == '\n' ? std::string("\\n") : c == '\t' ? std::string("\\t") : std::string(1, c);
    }
    return out + "\"";
  }

  std::mt19937 random_;
  std::vector<std::string> extra_;
};

} // namespace rcl::testing
