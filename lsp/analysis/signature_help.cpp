#include "analysis/signature_help.h"

#include "analysis/syntax_lookup.h"

namespace rcl::lsp {

namespace {

SignatureInfo describe(const CommandInfo& command) {
  SignatureInfo info;
  info.documentation = command.summary;
  // Built here rather than from signature() so each argument's place in the label is known.
  // Labels are ASCII (command and argument names are identifiers), so bytes are code units.
  const bool call = command.shape == CommandShape::Call;
  info.label = command.name + (call ? "(" : command.args.empty() ? "" : " ");
  for (size_t i = 0; i < command.args.size(); ++i) {
    if (i) {
      info.label += ", ";
    }
    const auto begin = static_cast<uint32_t>(info.label.size());
    info.label += command.args[i].name;
    std::string doc = std::string(toString(command.args[i].type));
    if (!command.args[i].unit.empty()) {
      doc += " (" + command.args[i].unit + ")";
    }
    if (const std::string range = command.args[i].range.describe(command.args[i].name);
        !range.empty()) {
      doc += ", " + range;
    }
    if (!command.args[i].doc.empty()) {
      doc += ": " + command.args[i].doc;
    }
    info.parameters.push_back({{begin, static_cast<uint32_t>(info.label.size())}, doc});
  }
  if (call) {
    info.label += ")";
  }
  return info;
}

} // namespace

std::optional<SignatureInfo> signatureHelp(const Compilation& unit, uint32_t offset) {
  const std::vector<Token>& tokens = unit.parse().tokens;
  auto index = lastTokenBefore(unit, offset);
  // Walk back through this statement's arguments to its command, counting commas outside
  // brackets (and inside the one bracket a tuple argument opens).
  uint32_t commas = 0;
  int depth = 0;
  uint32_t innerCommas = 0;
  for (size_t i = index ? *index + 1 : 0; i-- > 0;) {
    const Token& token = tokens[i];
    if (token.synthetic()) {
      continue;
    }
    if (const CommandInfo* command = commandOf(unit, token)) {
      if (command->args.empty() || token.range.end > offset) {
        return std::nullopt;
      }
      SignatureInfo info = describe(*command);
      uint32_t active = commas;
      // `goto (1, 2, |` and `get_position(|`: the commas inside the one open bracket count.
      if (depth == -1 && commas == 0) {
        active = innerCommas;
      }
      if (active >= info.parameters.size()) {
        active = static_cast<uint32_t>(info.parameters.size()) - 1;
      }
      info.activeParameter = active;
      return info;
    }
    switch (token.kind) {
    case TokenKind::Newline:
    case TokenKind::Semicolon:
    case TokenKind::Colon:
    case TokenKind::Indent:
    case TokenKind::Dedent:
      return std::nullopt;
    case TokenKind::RParen:
    case TokenKind::RBracket:
      ++depth;
      break;
    case TokenKind::LParen:
    case TokenKind::LBracket:
      --depth;
      if (depth < -1) {
        return std::nullopt;
      }
      if (depth == -1) {
        innerCommas = commas;
        commas = 0;
      }
      break;
    case TokenKind::Comma:
      if (depth <= 0) {
        ++commas;
      }
      break;
    default:
      break;
    }
  }
  return std::nullopt;
}

} // namespace rcl::lsp
