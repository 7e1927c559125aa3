#include "analysis/hover.h"

#include "analysis/syntax_lookup.h"
#include "sema/types.h"

namespace rcl::lsp {

namespace {

std::string argumentLine(const CommandArg& arg) {
  std::string line = "- `" + arg.name + "`: " + std::string(toString(arg.type));
  if (!arg.unit.empty()) {
    line += " (" + arg.unit + ")";
  }
  if (const std::string range = arg.range.describe(arg.name); !range.empty()) {
    line += ", `" + range + "`";
  }
  if (!arg.doc.empty()) {
    line += " — " + arg.doc;
  }
  return line + "\n";
}

std::string variableDocumentation(const Compilation& unit, const VariableHit& hit) {
  Type type = hit.variable ? hit.variable->type : Type::unknown();
  // The type at this occurrence is sharper than the join over every definition.
  if (const Node* name = nameNodeAt(unit, hit.range)) {
    if (const Type* here = unit.semantics().nameTypes.find(name); here && !here->isUnknown()) {
      type = *here;
    }
  }
  std::string text =
      "```rcl\n" + std::string(hit.name) + ": " + std::string(toString(type.kind)) + "\n```\n";
  text += "Variable, " + type.describe() + ".";
  const std::vector<TextRange> definitions = definitionsOf(unit, hit.name);
  if (definitions.empty()) {
    text += " Never assigned.";
  } else {
    const uint32_t first = unit.source().lineColumn(definitions.front().begin).line;
    text += definitions.size() == 1 ? " Assigned on line " + std::to_string(first) + "."
                                    : " Assigned " + std::to_string(definitions.size()) +
                                          " times, first on line " + std::to_string(first) + ".";
  }
  return text;
}

} // namespace

std::string commandDocumentation(const CommandInfo& command) {
  std::string text = "```rcl\n" + command.signature() + "\n```\n" + command.summary + "\n";
  if (!command.args.empty()) {
    text += "\n";
    for (const CommandArg& arg : command.args) {
      text += argumentLine(arg);
    }
  }
  if (command.isQuery && command.result != ValueType::Unknown) {
    text += "\nReturns " + Type::of(command.result).describe() + ".\n";
  }
  if (!command.prerequisites.empty()) {
    text += "\nRequires ";
    for (size_t i = 0; i < command.prerequisites.size(); ++i) {
      text += (i ? ", `" : "`") + command.prerequisites[i] + "`";
    }
    text += " earlier on every path.\n";
  }
  if (!command.example.empty()) {
    text += "\nExample: `" + command.example + "`\n";
  }
  return text;
}

std::optional<HoverInfo> hover(const Compilation& unit, uint32_t offset) {
  if (const Token* token = tokenAt(unit, offset)) {
    if (const CommandInfo* command = commandOf(unit, *token)) {
      return HoverInfo{commandDocumentation(*command), token->range};
    }
  }
  if (auto hit = variableAt(unit, offset)) {
    return HoverInfo{variableDocumentation(unit, *hit), hit->range};
  }
  return std::nullopt;
}

} // namespace rcl::lsp
