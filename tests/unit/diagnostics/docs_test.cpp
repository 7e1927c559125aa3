// Every stable code has its docs/diagnostics.md entry (the language server links to it) and a
// summary for SARIF rules; no entry describes a code that does not exist.

#include "diagnostics/diagnostic.h"

#include <cctype>
#include <fstream>
#include <gtest/gtest.h>
#include <set>
#include <sstream>

namespace rcl {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Every code (a letter of L, S, M, R and three digits) that follows `prefix` in `text`.
std::set<std::string> codesAfter(const std::string& text, const std::string& prefix) {
  const auto isCode = [](const std::string& s) {
    return s.size() == 4 && std::string_view("LSMR").find(s[0]) != std::string_view::npos &&
           std::isdigit(static_cast<unsigned char>(s[1])) != 0 &&
           std::isdigit(static_cast<unsigned char>(s[2])) != 0 &&
           std::isdigit(static_cast<unsigned char>(s[3])) != 0;
  };
  std::set<std::string> found;
  for (size_t at = text.find(prefix); at != std::string::npos; at = text.find(prefix, at + 1)) {
    const std::string candidate = text.substr(at + prefix.size(), 4);
    if (isCode(candidate)) {
      found.insert(candidate);
    }
  }
  return found;
}

const std::string kCodesHeader = std::string(RCL_SOURCE_DIR) + "/compiler/diagnostics/codes.h";
const std::string kDocs = std::string(RCL_SOURCE_DIR) + "/docs/diagnostics.md";

std::set<std::string> declaredCodes() {
  return codesAfter(readFile(kCodesHeader), "= \"");
}

TEST(DiagnosticDocs, CoverEveryCodeInCodesH) {
  const std::set<std::string> codes = declaredCodes();
  ASSERT_GE(codes.size(), 20u) << "codes.h not read from " << kCodesHeader;
  const std::string docs = readFile(kDocs);
  ASSERT_FALSE(docs.empty()) << kDocs;
  for (const std::string& code : codes) {
    const size_t at = docs.find("\n## " + code + "\n");
    ASSERT_NE(at, std::string::npos) << code << " has no '## " << code << "' entry";
    const size_t next = docs.find("\n## ", at + 1);
    const std::string entry = docs.substr(at, next - at);
    EXPECT_NE(entry.find("```rcl"), std::string::npos) << code << " has no example";
    EXPECT_NE(entry.find("**Fix"), std::string::npos) << code << " says no fix";
  }
}

TEST(DiagnosticDocs, DescribeNoCodeThatDoesNotExist) {
  const std::set<std::string> codes = declaredCodes();
  const std::set<std::string> documented = codesAfter(readFile(kDocs), "\n## ");
  for (const std::string& code : documented) {
    EXPECT_TRUE(codes.count(code) > 0) << code << " is documented but not in codes.h";
  }
}

TEST(CodeSummary, ExistsForEveryCode) {
  const std::string fallback(codeSummary("Z999"));
  for (const std::string& code : declaredCodes()) {
    EXPECT_NE(codeSummary(code), fallback) << code;
  }
  EXPECT_FALSE(fallback.empty());
}

} // namespace
} // namespace rcl
