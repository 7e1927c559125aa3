#pragma once
// Small helpers shared by the parser tests: parse a text, and summarise its diagnostics as
// "line:code" strings so expectations read like the program they describe.

#include <string>
#include <vector>

#include "parser/parser.h"

namespace rcl::testing {

struct Parsed {
  SourceText source;
  ParseResult result;

  explicit Parsed(std::string text) : source("test.rcl", std::move(text)), result(parse(source)) {}

  /// "3:S002" per diagnostic, in order.
  std::vector<std::string> codes() const {
    std::vector<std::string> out;
    for (const Diagnostic& d : result.diagnostics) {
      out.push_back(std::to_string(source.lineColumn(d.range.begin).line) + ":" + d.code);
    }
    return out;
  }
  const Diagnostic& only() const {
    static const Diagnostic none;
    return result.diagnostics.size() == 1 ? result.diagnostics.front() : none;
  }
  std::string dump() const { return dumpTree(result.tree.root(), source); }
  std::string fragment(const Diagnostic& d) const { return std::string(source.slice(d.range)); }
  LineColumn at(const Diagnostic& d) const { return source.lineColumn(d.range.begin); }
};

using Codes = std::vector<std::string>;

} // namespace rcl::testing
