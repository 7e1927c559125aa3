#pragma once
// A program checked through the whole pipeline, and what the sema tests read of it: the
// "line:code" of each diagnostic, one of them, and the text with its first fix applied.

#include "pipeline/compilation.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace rcl::test {

/// A program text checked as "t.rcl".
struct Checked {
  Compilation c;
  explicit Checked(std::string text) : c(SourceText("t.rcl", std::move(text))) {}
  /// "line:code" of every diagnostic.
  std::vector<std::string> codes() const {
    std::vector<std::string> out;
    for (const Diagnostic& d : c.diagnostics()) {
      out.push_back(std::to_string(c.source().lineColumn(d.range.begin).line) + ":" + d.code);
    }
    return out;
  }
  const Diagnostic& first() const { return c.diagnostics().front(); }
  /// The diagnostic "line:code" (a failure when there is none).
  const Diagnostic& at(const std::string& lineCode) const {
    const std::vector<std::string> all = codes();
    const auto it = std::find(all.begin(), all.end(), lineCode);
    if (it == all.end()) {
      ADD_FAILURE() << "no " << lineCode;
      return c.diagnostics().front();
    }
    return c.diagnostics()[static_cast<size_t>(it - all.begin())];
  }
  /// The text with the first fix of `d` applied.
  std::string fixed(const Diagnostic& d) const {
    EXPECT_FALSE(d.fixes.empty()) << d.message;
    if (d.fixes.empty()) {
      return c.source().text();
    }
    const FixIt& f = d.fixes.front();
    std::string text = c.source().text();
    text.replace(f.range.begin, f.range.end - f.range.begin, f.newText);
    return text;
  }
};
using Codes = std::vector<std::string>;

} // namespace rcl::test
