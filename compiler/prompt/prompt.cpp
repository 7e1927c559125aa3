#include "prompt/prompt.h"

#include "prompt/sections.h"

namespace rcl {

namespace prompt {

std::string exampleBlock(const std::string& program) {
  return "```rcl\n" + program + "```\n";
}

} // namespace prompt

std::string generationPrompt(const PromptOptions& options) {
  const CommandTable& table = options.commands ? *options.commands : CommandTable::builtin();
  const prompt::ExampleCommands with(table);
  const prompt::StatementExamples examples = prompt::statementExamples(with);
  std::string out = prompt::roleSection();
  out += prompt::lexicalSection(table);
  out += prompt::commandSection(with);
  out += prompt::valuesSection(with, examples);
  out += prompt::statementSection(with, examples);
  out += prompt::mistakesSection(with);
  if (options.environment) {
    out += prompt::environmentSection(*options.environment, with);
  }
  if (options.task) {
    out += prompt::taskSection(*options.task);
  }
  return out;
}

std::vector<std::string> promptExamples(std::string_view prompt) {
  std::vector<std::string> out;
  std::optional<std::string> open;
  size_t pos = 0;
  while (pos < prompt.size()) {
    size_t end = prompt.find('\n', pos);
    if (end == std::string_view::npos) {
      end = prompt.size();
    }
    const std::string_view line = prompt.substr(pos, end - pos);
    if (!open && line == "```rcl") {
      open.emplace();
    } else if (open && line == "```") {
      out.push_back(std::move(*open));
      open.reset();
    } else if (open) {
      *open += std::string(line) + "\n";
    }
    pos = end + 1;
  }
  return out;
}

} // namespace rcl
