// rcl-fuzz-mutate: structure-aware fuzzing of the compiler. The corpus holds valid RCL programs
// (tests/golden, tests/codegen_corpus, examples); LLVMFuzzerCustomMutator edits them as RCL
// rather than as bytes: it moves, copies, deletes and re-indents lines, wraps lines in if / while
// / for blocks (sometimes a hundred deep, past codegen's and CPython's limits), inserts the
// command table's own examples and control statements, swaps words for keywords, commands,
// names and odd numbers, and wraps operands in brackets and operators. A quarter of the
// mutations are libFuzzer's byte-level ones, so lexical damage is covered too. Every result goes
// through the same checks as rcl-fuzz-compile (compile_invariants.h); programs that check clean
// must compile to Python, and their modules are parsed by CPython in the corpus test
// (rcl-fuzz-corpus-check).
#include "compile_invariants.h"

#include "grammar/command_table.h"

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t maxSize);

namespace {

using Lines = std::vector<std::string>;

Lines splitLines(std::string_view text) {
  Lines lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      end = text.size();
    }
    lines.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

std::string joinLines(const Lines& lines) {
  std::string text;
  for (const std::string& line : lines) {
    text += line;
    text += '\n';
  }
  return text;
}

std::string indentOf(const std::string& line) {
  return line.substr(0, line.find_first_not_of(" \t"));
}

const std::vector<std::string>& statements() {
  static const std::vector<std::string> list = [] {
    std::vector<std::string> out = {
        "pass;", "break;", "continue;", "x = 1;", "x = x + 1;", "xs = [1, 2, 3];",
        "flag = True;", "s = \"a\";", "p = (1.0, 2.0, 90);", "x = xs[0];", "goto p;",
        "say x;", "objs = get_objects;", "if \"bottle\" in objs:", "while x < 3:",
        "for v in xs:", "else:", "elif x == 2:", "if flag and not flag:", "x = -x;"};
    for (const rcl::CommandInfo& command : rcl::CommandTable::builtin().all()) {
      if (!command.example.empty()) {
        out.push_back(command.example);
      }
    }
    return out;
  }();
  return list;
}

const std::vector<std::string>& headers() {
  static const std::vector<std::string> list = {
      "if x:", "if True:", "while x:", "while flag:", "for v in xs:", "for v in [1, 2]:",
      "if x > 1:", "while not flag:"};
  return list;
}

const std::vector<std::string>& words() {
  static const std::vector<std::string> list = [] {
    std::vector<std::string> out = {
        "if", "elif", "else", "while", "for", "in", "break", "continue", "pass", "and",
        "or", "not", "True", "False", "x", "xs", "v", "p", "objs", "flag", "0", "1", "-1",
        "0.5", "1e308", "1e309", "4.9e-324", "1e-400", "90", "360", "100000000000000000000",
        "\"bottle\"", "\"\"", "\"\\n\\\"\"", "[]", "()", "(1, 2, 3)", "[1, \"a\"]", "==",
        "!=", "<=", "+", "*", "/", "%", "-", ";", ":", ",", "(", ")", "[", "]"};
    for (const rcl::CommandInfo& command : rcl::CommandTable::builtin().all()) {
      out.push_back(command.name);
      for (const std::string& alias : command.aliases) {
        out.push_back(alias);
      }
    }
    return out;
  }();
  return list;
}

struct Word {
  size_t begin, end;
};

std::vector<Word> wordsOf(const std::string& line) {
  std::vector<Word> out;
  size_t i = 0;
  const auto isWordChar = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '"';
  };
  while (i < line.size()) {
    if (isWordChar(line[i])) {
      size_t j = i;
      while (j < line.size() && isWordChar(line[j])) {
        ++j;
      }
      out.push_back({i, j});
      i = j;
    } else {
      ++i;
    }
  }
  return out;
}

class Mutator {
public:
  explicit Mutator(unsigned seed) : random_(seed) {}

  size_t pick(size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<size_t>(0, n - 1)(random_); }
  template <typename T> const T& pickFrom(const std::vector<T>& v) { return v[pick(v.size())]; }

  void mutate(Lines& lines) {
    if (lines.empty()) {
      lines.push_back(pickFrom(statements()));
      return;
    }
    const size_t i = pick(lines.size());
    switch (pick(10)) {
    case 0: // copy a line elsewhere
      lines.insert(lines.begin() + static_cast<long>(pick(lines.size() + 1)), lines[i]);
      break;
    case 1: // delete a run of lines
      lines.erase(lines.begin() + static_cast<long>(i),
                  lines.begin() + static_cast<long>(std::min(lines.size(), i + 1 + pick(3))));
      break;
    case 2: // swap two lines
      std::swap(lines[i], lines[pick(lines.size())]);
      break;
    case 3: // re-indent a line
      if (pick(2) == 0) {
        lines[i].insert(0, pick(2) == 0 ? "    " : " ");
      } else if (!lines[i].empty() && lines[i][0] == ' ') {
        lines[i].erase(0, std::min<size_t>(4, lines[i].find_first_not_of(' ')));
      }
      break;
    case 4: { // wrap a run of lines in a block
      const size_t end = std::min(lines.size(), i + 1 + pick(4));
      const std::string indent = indentOf(lines[i]);
      for (size_t k = i; k < end; ++k) {
        lines[k].insert(0, "    ");
      }
      lines.insert(lines.begin() + static_cast<long>(i), indent + pickFrom(headers()));
      break;
    }
    case 5: { // insert a statement at the indentation of its neighbour
      lines.insert(lines.begin() + static_cast<long>(i), indentOf(lines[i]) + pickFrom(statements()));
      break;
    }
    case 6:   // replace a word
    case 7: { // wrap a word in an operator or brackets
      const std::vector<Word> found = wordsOf(lines[i]);
      if (found.empty()) {
        lines[i] += " " + pickFrom(words());
        break;
      }
      const Word w = pickFrom(found);
      const std::string old = lines[i].substr(w.begin, w.end - w.begin);
      static const char* const kWraps[][2] = {{"(", ")"},     {"not ", ""},   {"-", ""},
                                              {"[", "]"},     {"", "[0]"},    {"", " + 1"},
                                              {"(", ", 0)"}, {"", " and x"}, {"((((", "))))"}};
      const auto& wrap = kWraps[pick(std::size(kWraps))];
      const std::string replacement =
          pick(10) < 5 || found.size() == 1 ? (pick(2) ? pickFrom(words()) : old)
                                            : std::string(wrap[0]) + old + wrap[1];
      lines[i].replace(w.begin, w.end - w.begin,
                       replacement == old ? std::string(wrap[0]) + old + wrap[1] : replacement);
      break;
    }
    case 8: { // nest a line deeply: probes the block and loop depth limits
      const size_t depth = 1 + pick(pick(2) == 0 ? 25 : 110);
      const std::string header = pickFrom(headers());
      Lines nest;
      std::string indent = indentOf(lines[i]);
      for (size_t d = 0; d < depth; ++d) {
        nest.push_back(indent + header);
        indent += ' ';
      }
      nest.push_back(indent + lines[i].substr(indentOf(lines[i]).size()));
      lines.erase(lines.begin() + static_cast<long>(i));
      lines.insert(lines.begin() + static_cast<long>(i), nest.begin(), nest.end());
      break;
    }
    default: { // join or split lines
      if (i + 1 < lines.size() && pick(2) == 0) {
        lines[i] += " " + lines[i + 1].substr(indentOf(lines[i + 1]).size());
        lines.erase(lines.begin() + static_cast<long>(i) + 1);
      } else {
        const size_t at = lines[i].find_first_of(";:,");
        if (at != std::string::npos && at + 1 < lines[i].size()) {
          std::string rest = indentOf(lines[i]) + lines[i].substr(at + 1);
          lines[i].resize(at + 1);
          lines.insert(lines.begin() + static_cast<long>(i) + 1, rest);
        }
      }
      break;
    }
    }
  }

private:
  std::minstd_rand random_;
};

size_t store(const std::string& text, uint8_t* data, size_t maxSize) {
  if (text.size() > maxSize) {
    return 0;
  }
  std::memcpy(data, text.data(), text.size());
  return text.size();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rcl::fuzz::checkCompilation({reinterpret_cast<const char*>(data), size});
  return 0;
}

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t maxSize,
                                          unsigned int seed) {
  Mutator mutator(seed);
  if (mutator.pick(4) == 0) {
    return LLVMFuzzerMutate(data, size, maxSize);
  }
  Lines lines = splitLines({reinterpret_cast<const char*>(data), size});
  const size_t rounds = 1 + mutator.pick(3);
  for (size_t r = 0; r < rounds; ++r) {
    mutator.mutate(lines);
  }
  const size_t stored = store(joinLines(lines), data, maxSize);
  return stored != 0 ? stored : LLVMFuzzerMutate(data, size, maxSize);
}

extern "C" size_t LLVMFuzzerCustomCrossOver(const uint8_t* data1, size_t size1,
                                            const uint8_t* data2, size_t size2, uint8_t* out,
                                            size_t maxOutSize, unsigned int seed) {
  // A run of lines from the second program spliced into the first, as an LLM that pasted two
  // answers together would write.
  Mutator mutator(seed);
  Lines first = splitLines({reinterpret_cast<const char*>(data1), size1});
  const Lines second = splitLines({reinterpret_cast<const char*>(data2), size2});
  if (!second.empty()) {
    const size_t from = mutator.pick(second.size());
    const size_t to = std::min(second.size(), from + 1 + mutator.pick(8));
    first.insert(first.begin() + static_cast<long>(mutator.pick(first.size() + 1)),
                 second.begin() + static_cast<long>(from), second.begin() + static_cast<long>(to));
  }
  return store(joinLines(first), out, maxOutSize);
}
