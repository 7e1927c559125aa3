#pragma once
// The one description of a command or perception call, in sentences, built from its entry in
// grammar/commands.yaml (the CommandTable). The generation prompt's command section and the
// language server's hover and completion documentation all render this, so what an LLM is told
// about a command and what a person reads in the editor cannot drift apart.
//
// A sentence is a list of spans; a span marked `code` is a name, a range or a piece of RCL. The
// prompt writes the spans as they are; the hover writes code spans in backticks (Markdown) or
// as they are (plain text).

#include "grammar/command_table.h"
#include "prompt/examples.h"

#include <string>
#include <vector>

namespace rcl::prompt {

struct DescriptionSpan {
  std::string text;
  bool code = false;
};
using Sentence = std::vector<DescriptionSpan>;

/// The sentence as plain text: the spans one after another.
std::string plainText(const Sentence& sentence);

struct CommandDescription {
  std::string signature; // "goto x, y, yaw", "get_position(object)"
  std::string arity;     // "3 arguments", "1 argument, in parentheses", "no arguments"
  std::string result;    // a perception call's value: "a position (x, y, z)"; "" for a command
  Sentence summary;      // "Navigate to a pose along a planned, collision-free path."
  /// One per argument: "yaw: a number in degrees, -360 <= yaw <= 360. Final heading, ..."
  std::vector<Sentence> arguments;
  /// A pose command's other form: "Instead of 3 numbers you may give one value that holds
  /// them: a tuple like (1.0, 4.0, 90) or a position from get_position." Empty otherwise.
  Sentence oneValue;
  Sentence prerequisites; // "Needs slam earlier on every path to it."; empty when none
  std::string example;    // the table's example, as written there
};

/// `command`'s description; `with` supplies the table and the commands examples are made of.
CommandDescription describeCommand(const ExampleCommands& with, const CommandInfo& command);

} // namespace rcl::prompt
