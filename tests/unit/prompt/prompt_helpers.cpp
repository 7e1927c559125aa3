#include "prompt_helpers.h"

#include "pipeline/compilation.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rcl::testing {

const CommandTable& testProfile() {
  static const CommandTable table = [] {
    std::ifstream in(RCL_TEST_PROFILE);
    if (!in) {
      throw std::runtime_error("cannot read " RCL_TEST_PROFILE);
    }
    std::ostringstream text;
    text << in.rdbuf();
    return CommandTable::fromYaml(text.str(), "test_profile.yaml");
  }();
  return table;
}

std::string entryOf(std::string_view prompt, const CommandInfo& command) {
  const std::string heading = "\n### " + command.signature() + " (";
  const size_t begin = prompt.find(heading);
  if (begin == std::string_view::npos) {
    return "";
  }
  const size_t from = begin + heading.size();
  const size_t end = std::min(prompt.find("\n### ", from), prompt.find("\n## ", from));
  return std::string(prompt.substr(begin + 1, end == std::string_view::npos ? end : end - begin));
}

bool containsWord(std::string_view text, std::string_view word) {
  auto isWordChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (size_t at = text.find(word); at != std::string_view::npos; at = text.find(word, at + 1)) {
    const bool startOk = at == 0 || !isWordChar(text[at - 1]);
    const size_t after = at + word.size();
    const bool endOk = after >= text.size() || !isWordChar(text[after]);
    if (startOk && endOk) {
      return true;
    }
  }
  return false;
}

std::vector<std::string> diagnosticsOf(const std::string& program, const CommandTable& table) {
  CompileOptions options;
  options.commands = &table;
  Compilation c(SourceText("example.rcl", program), options);
  std::vector<std::string> out;
  for (const Diagnostic& d : c.diagnostics()) {
    out.push_back(std::to_string(c.source().lineColumn(d.range.begin).line) + ":" + d.code + " " +
                  d.message);
  }
  return out;
}

} // namespace rcl::testing
