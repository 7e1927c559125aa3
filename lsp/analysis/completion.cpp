#include "analysis/completion.h"

#include "analysis/hover.h"
#include "analysis/syntax_lookup.h"
#include "lexer/operands.h"
#include "parser/statement_walk.h"

#include <algorithm>
#include <set>
#include <span>

namespace rcl::lsp {

namespace {

constexpr const char* kStatementKeywords[] = {"if", "while", "for", "break", "continue", "pass"};
/// What may start an expression (with the variables and perception calls).
constexpr const char* kExpressionStartKeywords[] = {"True", "False", "not"};
/// What may follow a complete operand: the keyword operators.
constexpr const char* kOperatorKeywords[] = {"and", "or", "in", "not in"};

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

/// True when the string literal `text` ends with its closing quote (an escaped quote does not
/// close it; an unterminated string runs to the end of its line).
bool isClosedString(std::string_view text) {
  for (size_t i = 1; i < text.size(); ++i) {
    if (text[i] == '\\') {
      ++i;
    } else if (text[i] == text.front()) {
      return i + 1 == text.size();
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
  const bool closed = isClosedString(unit.source().slice(token.range));
  if (offset < token.range.end || (!closed && offset == token.range.end)) {
    return index;
  }
  return std::nullopt;
}

/// True when the last real token before `begin` completes an operand (`x`, `3`, `"a"`, `)`,
/// `]`, `True`, `get_objects`): what follows is an operator, not the start of an expression.
bool afterOperand(const Compilation& unit, uint32_t begin) {
  const auto index = lastTokenBefore(unit, begin);
  return index && endsOperand(unit.parse().tokens[*index].kind);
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
  return !index || endsStatement(unit.parse().tokens[*index].kind);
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

CompletionCandidate commandCandidate(const CommandTable& table, const CommandInfo& command,
                                     DocFormat format) {
  CompletionCandidate c;
  c.label = command.name;
  c.kind = command.isQuery ? CompletionKind::Query : CompletionKind::Command;
  c.detail = command.signature();
  c.documentation = commandDocumentation(table, command, format);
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
                          const std::vector<std::string>& objectNames, DocFormat format) {
  const SourceText& source = unit.source();
  offset = std::min(offset, source.size());
  CompletionResult result;
  result.replace = {offset, offset};

  if (const auto string = stringAt(unit, offset)) {
    const Token& token = unit.parse().tokens[*string];
    if (objectCommandBefore(unit, *string)) {
      // Replace what was typed after the opening quote, up to the cursor; close the string when
      // the client has not (an unterminated string runs to the end of its line).
      const std::string_view literal = source.slice(token.range);
      const char quote = literal.front(); // a curly-quoted string is an error; never closed here
      const bool straight = quote == '"' || quote == '\'';
      const uint32_t quoteLength =
          straight ? 1
                   : std::max<uint32_t>(1, utf8SequenceLength(source.text(), token.range.begin));
      result.replace = {std::min(token.range.begin + quoteLength, offset), offset};
      const std::string close =
          straight && !isClosedString(literal) ? std::string(1, quote) : std::string();
      for (const std::string& name : objectNames) {
        CompletionCandidate c;
        c.label = name;
        c.kind = CompletionKind::Object;
        c.detail = "object in the world";
        c.plainText = name + close;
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
  if (!statement && afterOperand(unit, begin)) {
    // `x = a |`, `for x |`: only an operator may come next.
    for (const char* word : kOperatorKeywords) {
      result.candidates.push_back(keyword(word));
    }
    return result;
  }

  for (const CommandInfo& command : unit.commands().all()) {
    if (command.isQuery != statement) {
      result.candidates.push_back(commandCandidate(unit.commands(), command, format));
    }
  }
  for (const char* word : statement ? std::span<const char* const>(kStatementKeywords)
                                    : std::span<const char* const>(kExpressionStartKeywords)) {
    result.candidates.push_back(keyword(word));
  }
  // One global scope: every variable assigned before the cursor (or anywhere, in a loop that
  // comes round again) is a candidate; the one being typed is not.
  std::set<std::string_view> seen;
  const MisspeltCommands misspelt(unit);
  for (const VariableInfo& variable : unit.semantics().variables) {
    const std::vector<TextRange> definitions = misspelt.without(variable.definitions);
    if (definitions.empty() || seen.count(variable.name)) {
      continue; // never assigned, or only "assigned" by a misspelt command
    }
    const bool onlyHere =
        definitions.size() == 1 && variable.uses.empty() && definitions.front().begin == begin;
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
