#pragma once
// The generation prompt (VeBot section III, Fig. 4(a)): the role, the grammar of RCL, the
// environment and the task, as one text for an LLM to answer with an RCL program.
//
// Everything robot-specific is generated from the command table (names, arities, argument
// types, units, ranges, prerequisites, summaries, examples, aliases), and the keywords and
// symbols from the token kinds the lexer uses, so a robot profile changes the prompt without a
// code change. The text is written for small models: short sentences, concrete examples.
//
// Examples: every RCL example in the prompt is a complete program in a fenced block whose
// opening line is exactly ```rcl and whose closing line is exactly ``` (promptExamples finds
// them). Each one compiles without diagnostics against the table the prompt was made from.
// Code in backquotes inside a sentence is a fragment, not an example; the deliberately wrong
// code of the "Common mistakes" section is only ever written that way.

#include "grammar/command_table.h"
#include "prompt/environment.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rcl {

struct PromptOptions {
  const CommandTable* commands = nullptr; // nullptr: the built-in table
  std::optional<std::string> task;        // the user's instruction, last in the prompt
  std::optional<EnvironmentDescription> environment;
};

/// The prompt. Deterministic: the same options give the same bytes.
std::string generationPrompt(const PromptOptions& options = {});

/// The text of every fenced ```rcl block in `prompt`, in order, each ending in a newline.
std::vector<std::string> promptExamples(std::string_view prompt);

} // namespace rcl
