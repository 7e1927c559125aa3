#include "hostile_texts.h"

#include "pipeline/compilation.h"

#include <cstdio>

namespace rcl::hostile {

std::string codesOf(const Compilation& c) {
  std::string codes;
  for (const Diagnostic& d : c.diagnostics()) {
    codes += (codes.empty() ? "" : " ") + d.code;
  }
  return codes;
}

std::string additionsLine(size_t additions) {
  std::string line = "x = 1";
  line.reserve(line.size() + 4 * additions + 16);
  for (size_t i = 0; i < additions; ++i) {
    line += " + 1";
  }
  return line + ";\nsay x;\n";
}

std::string nestedParentheses(size_t depth) {
  return "x = " + std::string(depth, '(') + "1" + std::string(depth, ')') + ";\nsay x;\n";
}

std::string nestedListsNotsAndMinuses(size_t depth) {
  std::string nots;
  for (size_t i = 0; i <= depth; ++i) {
    nots += "not ";
  }
  return "x = " + std::string(depth, '[') + "1" + std::string(depth, ']') +
         ";\ny = " + std::string(depth, '-') + "1;\nz = " + nots +
         "True;\nsay x;\nsay y;\nsay z;\n";
}

std::string elifArms(size_t arms) {
  std::string text = "x = " + std::to_string(arms - 3456) + ";\nif x == 0:\n    say 0;\n";
  for (size_t i = 1; i < arms; ++i) {
    text += "elif x == " + std::to_string(i) + ":\n    say " + std::to_string(i) + ";\n";
  }
  return text + "else:\n    say x;\n";
}

std::string nestedBlocks(size_t depth, const std::string& keyword) {
  std::string text = "x = True;\n";
  text.reserve(depth * (depth + keyword.size() + 4) / 2 + depth + 32);
  for (size_t level = 0; level < depth; ++level) {
    text += std::string(level, ' ') + keyword + " x:\n";
  }
  return text + std::string(depth, ' ') + "say 1;\n";
}

std::string repeatedLines(const std::string& line, size_t count) {
  std::string text;
  text.reserve(line.size() * count);
  for (size_t i = 0; i < count; ++i) {
    text += line;
  }
  return text;
}

std::string namesAndMisspellings(size_t names) {
  std::string text;
  char line[32];
  for (size_t i = 0; i < names; ++i) {
    std::snprintf(line, sizeof line, "a_%06zu = 1;\n", i);
    text += line;
  }
  for (size_t i = 0; i < names; ++i) {
    std::snprintf(line, sizeof line, "say b_%06zu;\n", i);
    text += line;
  }
  return text;
}

std::string doublingString(size_t times) {
  return "s = \"ab\";\n" + repeatedLines("s = s + s;\n", times) + "if s == \"ab\":\n    say s;\n";
}

std::string concatenations(size_t count) {
  return "s = \"" + std::string(2000, 'a') + "\";\n" + repeatedLines("t = s + s;\n", count) +
         "say t;\n";
}

} // namespace rcl::hostile
