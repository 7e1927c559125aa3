#include "analysis/completion.h"

#include "analysis/hover.h"
#include "analysis/syntax_lookup.h"

#include <algorithm>
#include <set>

namespace rcl::lsp {

namespace {

constexpr const char* kStatementKeywords[] = {"if", "while", "for", "break", "continue", "pass"};
constexpr const char* kExpressionKeywords[] = {"True", "False", "not", "and", "or", "in"};

/// True when `offset` sits after a '#' that is outside a string on its line.
bool inComment(const SourceText& source, uint32_t offset) {
  const uint32_t line0 = source.lineOf(offset);
  const std::string_view before =
      source.slice({source.lineStart(line0), std::max(offset, source.lineStart(line0))});
  char quote = 0;
  for (size_t i = 0; i < before.size(); ++i) {
    const char c = before[i];
    if (quote) {
      if (c == '\\') {
        ++i;
      } else if (c == quote) {
        quote = 0;
      }
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      return true;
    }
  }
  return false;
}

/// The string token the cursor is inside (between its quotes, or after the opening quote of
/// an unterminated one), with its index.
std::optional<size_t> stringAt(const Compilation& unit, uint32_t offset) {
  const auto index = lastTokenBefore(unit, offset);
  if (!index) {
    return std::nullopt;
  }
  const Token& token = unit.parse().tokens[*index];
  if (token.kind != TokenKind::String || offset <= token.range.begin) {
    return std::nullopt;
  }
  const std::string_view text = unit.source().slice(token.range);
  const bool closed = text.size() >= 2 && text.back() == text.front();
  if (offset < token.range.end || (!closed && offset == token.range.end)) {
    return index;
  }
  return std::nullopt;
}

/// The command whose object-name argument the string at `stringIndex` is.
const CommandInfo* objectCommandBefore(const Compilation& unit, size_t stringIndex) {
  const std::vector<Token>& tokens = unit.parse().tokens;
  size_t i = stringIndex;
  // grasp "x"  /  get_position("x")  /  grasp("x")
  while (i > 0 && tokens[i - 1].kind == TokenKind::LParen) {
    --i;
  }
  if (i == 0) {
    return nullptr;
  }
  const CommandInfo* command = commandOf(unit, tokens[i - 1]);
  if (!command || command->args.empty() || command->args.front().type != ValueType::String) {
    return nullptr;
  }
  return command;
}

bool atStatementStart(const Compilation& unit, uint32_t wordBegin) {
  const auto index = lastTokenBefore(unit, wordBegin);
  if (!index) {
    return true;
  }
  switch (unit.parse().tokens[*index].kind) {
  case TokenKind::Newline:
  case TokenKind::Indent:
  case TokenKind::Dedent:
  case TokenKind::Semicolon:
  case TokenKind::Colon:
    return true;
  default:
    return false;
  }
}

std::string escapeSnippet(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '$' || c == '}' || c == '\\') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

CompletionCandidate commandCandidate(const CommandInfo& command) {
  CompletionCandidate c;
  c.label = command.name;
  c.kind = command.isQuery ? CompletionKind::Query : CompletionKind::Command;
  c.detail = command.signature();
  c.documentation = commandDocumentation(command);
  std::string snippet = command.name;
  std::string plain = command.name;
  const auto placeholder = [](size_t i, const CommandArg& arg) {
    const std::string name = "${" + std::to_string(i + 1) + ":" + escapeSnippet(arg.name) + "}";
    return arg.type == ValueType::String ? "\"" + name + "\"" : name;
  };
  switch (command.shape) {
  case CommandShape::Bare:
    break;
  case CommandShape::Call:
    snippet += "(";
    for (size_t i = 0; i < command.args.size(); ++i) {
      snippet += (i ? ", " : "") + placeholder(i, command.args[i]);
    }
    snippet += ")";
    plain += "(";
    break;
  case CommandShape::One:
  case CommandShape::Pose:
    snippet += " ";
    for (size_t i = 0; i < command.args.size(); ++i) {
      snippet += (i ? ", " : "") + placeholder(i, command.args[i]);
    }
    plain += " ";
    break;
  }
  if (!command.isQuery) {
    snippet += ";";
    if (command.shape == CommandShape::Bare) {
      plain += ";";
    }
  }
  c.snippet = snippet + (command.isQuery ? "" : "$0");
  c.plainText = plain;
  return c;
}

CompletionCandidate keyword(const char* word) {
  CompletionCandidate c;
  c.label = word;
  c.kind = CompletionKind::Keyword;
  c.plainText = word;
  return c;
}

} // namespace

CompletionResult complete(const Compilation& unit, uint32_t offset,
                          const std::vector<std::string>& objectNames) {
  const SourceText& source = unit.source();
  offset = std::min(offset, source.size());
  CompletionResult result;
  result.replace = {offset, offset};

  if (const auto string = stringAt(unit, offset)) {
    const Token& token = unit.parse().tokens[*string];
    if (objectCommandBefore(unit, *string)) {
      // Replace what was typed after the opening quote, up to the cursor.
      result.replace = {token.range.begin + 1, offset};
      for (const std::string& name : objectNames) {
        CompletionCandidate c;
        c.label = name;
        c.kind = CompletionKind::Object;
        c.detail = "object in the world";
        c.plainText = name;
        result.candidates.push_back(std::move(c));
      }
    }
    return result;
  }
  if (inComment(source, offset)) {
    return result;
  }

  uint32_t begin = offset;
  const std::string& text = source.text();
  while (begin > 0 && isIdentifierChar(text[begin - 1])) {
    --begin;
  }
  result.replace = {begin, offset};
  const bool statement = atStatementStart(unit, begin);

  for (const CommandInfo& command : unit.commands().all()) {
    if (command.isQuery != statement) {
      result.candidates.push_back(commandCandidate(command));
    }
  }
  if (statement) {
    for (const char* word : kStatementKeywords) {
      result.candidates.push_back(keyword(word));
    }
  } else {
    for (const char* word : kExpressionKeywords) {
      result.candidates.push_back(keyword(word));
    }
  }
  // One global scope: every variable assigned before the cursor (or anywhere, in a loop that
  // comes round again) is a candidate; the one being typed is not.
  std::set<std::string_view> seen;
  for (const VariableInfo& variable : unit.semantics().variables) {
    if (variable.definitions.empty() || seen.count(variable.name)) {
      continue;
    }
    const bool onlyHere = variable.definitions.size() == 1 && variable.uses.empty() &&
                          variable.definitions.front().begin == begin;
    if (onlyHere) {
      continue;
    }
    seen.insert(variable.name);
    CompletionCandidate c;
    c.label = std::string(variable.name);
    c.kind = CompletionKind::Variable;
    c.detail = variable.type.describe();
    c.plainText = c.label;
    result.candidates.push_back(std::move(c));
  }
  return result;
}

} // namespace rcl::lsp
