#include "prompt/command_description.h"

#include "prompt/text.h"
#include "support/enum_names.h"

#include <cctype>

namespace rcl::prompt {

namespace {

/// An argument's or a result's type as the description says it. The types the command table
/// never gives an argument or a result (unknown, bool, tuple) keep their bare names.
std::string typePhrase(ValueType type) {
  static constexpr std::string_view kPhrases[] = {"unknown", "a number", "a string",
                                                  "bool",    "a list",   "a position (x, y, z)",
                                                  "tuple",   "any value"};
  return std::string(enumName<ValueType::Any>(type, kPhrases));
}

/// `text` as a sentence: first letter upper case, a full stop at the end.
std::string asSentence(std::string text) {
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

Sentence argumentSentence(const CommandArg& arg) {
  Sentence out{{arg.name, true}, {": " + typePhrase(arg.type), false}};
  if (!arg.unit.empty()) {
    out.push_back({" in " + unitWord(arg.unit), false});
  }
  if (arg.range.bounded()) {
    out.push_back({", ", false});
    out.push_back({arg.range.describe(arg.name), true});
  }
  out.push_back({".", false});
  if (!arg.doc.empty()) {
    out.push_back({" " + asSentence(arg.doc), false});
  }
  return out;
}

/// "and"-joined code spans: `slam`, `slam` and `grasp`, `a`, `b` and `c`.
void appendNames(Sentence& out, const std::vector<std::string>& names) {
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) {
      out.push_back({i + 1 == names.size() ? " and " : ", ", false});
    }
    out.push_back({names[i], true});
  }
}

} // namespace

std::string plainText(const Sentence& sentence) {
  std::string out;
  for (const DescriptionSpan& span : sentence) {
    out += span.text;
  }
  return out;
}

CommandDescription describeCommand(const ExampleCommands& with, const CommandInfo& c) {
  CommandDescription d;
  d.signature = c.signature();
  d.arity = arity(c);
  if (c.isQuery) {
    d.result = typePhrase(c.result);
  }
  if (!c.summary.empty()) {
    d.summary = {{asSentence(c.summary), false}};
  }
  for (const CommandArg& arg : c.args) {
    d.arguments.push_back(argumentSentence(arg));
  }
  if (c.shape == CommandShape::Pose) {
    d.oneValue = {{"Instead of " + std::to_string(c.args.size()) +
                       " numbers you may give one value that holds them: a tuple like ",
                   false},
                  {"(" + joinWords(exampleArguments(with.table, c), ", ") + ")", true}};
    if (with.positionQuery != nullptr) {
      d.oneValue.push_back({" or a position from ", false});
      d.oneValue.push_back({with.positionQuery->name, true});
    }
    d.oneValue.push_back({".", false});
  }
  if (!c.prerequisites.empty()) {
    d.prerequisites = {{"Needs ", false}};
    appendNames(d.prerequisites, c.prerequisites);
    d.prerequisites.push_back({" earlier on every path to it.", false});
  }
  d.example = c.example;
  return d;
}

} // namespace rcl::prompt
