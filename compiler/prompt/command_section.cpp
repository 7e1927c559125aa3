// One entry per command and perception call of the table, in table order: signature, arity,
// arguments with types, units and ranges, prerequisites, summary, example.
#include "prompt/sections.h"
#include "prompt/text.h"

#include <cctype>

namespace rcl::prompt {

namespace {

std::string typePhrase(ValueType type) {
  switch (type) {
  case ValueType::Number:
    return "a number";
  case ValueType::String:
    return "a string";
  case ValueType::List:
    return "a list";
  case ValueType::Position:
    return "a position (x, y, z)";
  case ValueType::Any:
    return "any value";
  default:
    return std::string(toString(type));
  }
}

/// `text` as a sentence: first letter upper case, a full stop at the end.
std::string sentence(std::string text) {
  if (text.empty()) {
    return text;
  }
  text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  if (text.back() != '.' && text.back() != '!' && text.back() != '?') {
    text += '.';
  }
  return text;
}

std::string arity(const CommandInfo& c) {
  if (c.args.empty()) {
    return "no arguments";
  }
  std::string out =
      std::to_string(c.args.size()) + (c.args.size() == 1 ? " argument" : " arguments");
  return c.shape == CommandShape::Call ? out + ", in parentheses" : out;
}

std::string entry(const ExampleCommands& with, const CommandInfo& c) {
  std::string out = "### " + c.signature() + " (" + arity(c) + ")";
  if (c.isQuery) {
    out += ": gives " + typePhrase(c.result);
  }
  out += "\n";
  if (!c.summary.empty()) {
    out += sentence(c.summary) + "\n";
  }
  for (const CommandArg& arg : c.args) {
    out += "- " + arg.name + ": " + typePhrase(arg.type);
    if (!arg.unit.empty()) {
      out += " in " + unitWord(arg.unit);
    }
    if (arg.range.bounded()) {
      out += ", " + arg.range.describe(arg.name);
    }
    out += ".";
    if (!arg.doc.empty()) {
      out += " " + sentence(arg.doc);
    }
    out += "\n";
  }
  if (c.shape == CommandShape::Pose) {
    out += "Instead of " + std::to_string(c.args.size()) + " numbers you may give one value " +
           "that holds them: a tuple like (" + joinWords(exampleArguments(with.table, c), ", ") +
           ")";
    if (with.positionQuery != nullptr) {
      out += " or a position from " + with.positionQuery->name;
    }
    out += ".\n";
  }
  if (!c.prerequisites.empty()) {
    out += "Needs " + joinWords(c.prerequisites) + " earlier in the program.\n";
  }
  return out + exampleBlock(commandExample(with, c)) + "\n";
}

} // namespace

std::string commandSection(const ExampleCommands& with) {
  std::string out;
  if (!with.table.names(false).empty()) {
    out += "## Commands\n";
    out += "A command is a statement: its name, then its arguments separated by commas, then ;. "
           "Give exactly the number of arguments shown.\n\n";
    for (const CommandInfo& c : with.table.all()) {
      if (!c.isQuery) {
        out += entry(with, c);
      }
    }
  }
  if (!with.table.names(true).empty()) {
    out += "## Perception\n";
    out += "A perception call gives a value. Use it on the right of = or inside an expression, "
           "never as a statement of its own.\n\n";
    for (const CommandInfo& c : with.table.all()) {
      if (c.isQuery) {
        out += entry(with, c);
      }
    }
  }
  return out;
}

} // namespace rcl::prompt
