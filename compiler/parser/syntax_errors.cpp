#include "parser/syntax_errors.h"

#include "diagnostics/codes.h"
#include "parser/fix_edits.h"
#include "parser/statement_walk.h"

#include <algorithm>
#include <string>

namespace rcl {

namespace {

constexpr uint64_t kOperators =
    tokenBit(TokenKind::Plus) | tokenBit(TokenKind::Minus) | tokenBit(TokenKind::Star) |
    tokenBit(TokenKind::Slash) | tokenBit(TokenKind::Percent) | tokenBit(TokenKind::EqualEqual) |
    tokenBit(TokenKind::NotEqual) | tokenBit(TokenKind::Less) | tokenBit(TokenKind::LessEqual) |
    tokenBit(TokenKind::Greater) | tokenBit(TokenKind::GreaterEqual) | tokenBit(TokenKind::And) |
    tokenBit(TokenKind::Or) | tokenBit(TokenKind::In) | tokenBit(TokenKind::LBracket);
constexpr uint64_t kValueStarts =
    tokenBit(TokenKind::Number) | tokenBit(TokenKind::String) | tokenBit(TokenKind::Identifier) |
    tokenBit(TokenKind::True) | tokenBit(TokenKind::False) | tokenBit(TokenKind::LParen) |
    tokenBit(TokenKind::LBracket) | tokenBit(TokenKind::Query0) | tokenBit(TokenKind::Query1);

bool isKeyword(TokenKind kind) {
  return (kind >= TokenKind::If && kind <= TokenKind::Pass) || isCommandKind(kind);
}

struct Describer {
  const SyntaxErrorContext& c;

  std::string_view text(size_t i) const { return c.source.slice(c.tokens[i].range); }

  /// How a message names token i: "'forward'", "the end of the line".
  std::string token(size_t i) const {
    const Token& t = c.tokens[i];
    switch (t.kind) {
    case TokenKind::Newline:
      return "the end of the line";
    case TokenKind::EndOfFile:
      return "the end of the program";
    case TokenKind::Dedent:
      return "the end of the block";
    case TokenKind::Indent:
      return "an indented line";
    case TokenKind::String: {
      std::string s(text(i));
      return s.size() > 30 ? "the string " + s.substr(0, 27) + "...\"" : "the string " + s;
    }
    default: {
      std::string s(text(i));
      if (s.size() > 30) {
        s = s.substr(0, 27) + "...";
      }
      return "'" + s + "'";
    }
    }
  }

  /// "';'", "an operator or ';'", "a value".
  std::string expected(uint64_t mask) const {
    std::vector<std::string> parts;
    constexpr uint64_t statement = tokenBit(TokenKind::Identifier) | tokenBit(TokenKind::If) |
                                   tokenBit(TokenKind::While) | tokenBit(TokenKind::For) |
                                   tokenBit(TokenKind::Command0);
    if ((mask & statement) == statement) {
      return "a statement (a command, an assignment, 'if', 'while' or 'for')";
    }
    if (mask == tokenBit(TokenKind::Identifier)) {
      return "a variable name";
    }
    if ((mask & kValueStarts) == kValueStarts) {
      parts.emplace_back("a value");
      mask &= ~kValueStarts;
      mask &= ~(tokenBit(TokenKind::Minus) | tokenBit(TokenKind::Plus) | tokenBit(TokenKind::Not));
    }
    if ((mask & kOperators) != 0 && __builtin_popcountll(mask & kOperators) > 3) {
      parts.emplace_back("an operator");
      mask &= ~kOperators;
    }
    for (int k = 0; k < kTokenKindCount && parts.size() < 6; ++k) {
      if ((mask >> k) & 1U) {
        const auto kind = static_cast<TokenKind>(k);
        if (kind == TokenKind::Command1 || kind == TokenKind::Command3 ||
            kind == TokenKind::Query1 || kind == TokenKind::Query0) {
          continue; // named once, by Command0
        }
        parts.emplace_back(kind == TokenKind::Command0 ? "a command"
                                                       : std::string(displayName(kind)));
      }
    }
    std::string out;
    for (size_t i = 0; i < parts.size(); ++i) {
      out += (i == 0 ? "" : i + 1 == parts.size() ? " or " : ", ") + parts[i];
    }
    return out;
  }
};

/// Where a complaint about token i goes: the token itself, or for an end of line or file the
/// point just after the previous token (so it is not on the next line).
TextRange anchor(const SyntaxErrorContext& c, size_t i) {
  const Token& t = c.tokens[i];
  if ((t.kind == TokenKind::Newline || t.kind == TokenKind::EndOfFile ||
       t.kind == TokenKind::Dedent || t.range.empty()) &&
      i > 0) {
    const uint32_t end = c.tokens[i - 1].range.end;
    return {end, end};
  }
  return t.range;
}

/// Counts the comma-separated arguments written from token `from` to the end of the statement,
/// or, for a call (`insideParens`), to the ')' that closes its argument list.
size_t countArguments(const std::vector<Token>& tokens, size_t from, bool insideParens) {
  size_t commas = 0;
  bool any = false;
  walkStatement(tokens, from, [&](size_t i, int depth) {
    const TokenKind k = tokens[i].kind;
    if (depth == 0 && insideParens && k == TokenKind::RParen) {
      return false; // the call's own ')'
    }
    if (depth == 0 && k == TokenKind::Comma) {
      ++commas;
    } else {
      any = true;
    }
    return true;
  });
  return any || commas > 0 ? commas + 1 : 0;
}

/// The text of each top-level, comma-separated argument from token `from` to the end of the
/// statement (`say "a", n` -> "\"a\"", "n").
std::vector<std::string> argumentTexts(const SourceText& source, const std::vector<Token>& tokens,
                                       size_t from) {
  std::vector<std::string> parts;
  size_t first = from;
  const auto close = [&](size_t last) {
    if (last >= first) {
      parts.emplace_back(tokenText(source, tokens, first, last));
    }
  };
  const size_t end = walkStatement(tokens, from, [&](size_t i, int depth) {
    if (depth == 0 && tokens[i].kind == TokenKind::Comma) {
      close(i - 1);
      first = i + 1;
    }
    return true;
  });
  if (end > 0) {
    close(end - 1);
  }
  return parts;
}

std::string plural(size_t n, std::string_view word) {
  return std::to_string(n) + " " + std::string(word) + (n == 1 ? "" : "s");
}

std::optional<Diagnostic> argumentCount(const SyntaxErrorContext& c) {
  // A command's alternative may already be complete when the parser meets the extra ',':
  // then the statement's first token names the command.
  std::optional<size_t> command = c.command;
  const TokenKind first = c.tokens[c.statementStart].kind;
  if (!command && (first == TokenKind::Command0 || first == TokenKind::Command1 ||
                   first == TokenKind::Command3)) {
    command = c.statementStart;
  }
  if (!command) {
    return std::nullopt;
  }
  const Token& t = c.tokens[*command];
  const CommandInfo& info = c.commands.at(t.command);
  const bool call = info.shape == CommandShape::Call;
  // A call's arguments sit inside its parentheses: count from the '(' after the name.
  size_t got = 0;
  if (call) {
    if (*command + 1 >= c.tokens.size() || c.tokens[*command + 1].kind != TokenKind::LParen) {
      Diagnostic d = syntaxError(
          codes::ArgumentCount, t.range, info.name + " needs its argument in parentheses",
          "write it as '" + (info.example.empty() ? info.signature() : info.example) + "'");
      // get_position "cup": one value after the name goes into the parentheses.
      const Token& arg = c.tokens[*command + 1];
      if (arg.kind == TokenKind::String || arg.kind == TokenKind::Identifier ||
          arg.kind == TokenKind::Number) {
        const std::string value(c.source.slice(arg.range));
        if (auto fix = editStatement(c.source, c.tokens, c.commands, c.statementStart,
                                     {t.range.end, arg.range.end}, "(" + value + ")",
                                     "Put the argument in parentheses")) {
          d.fixes.push_back(std::move(*fix));
        }
      }
      return d;
    }
    got = countArguments(c.tokens, *command + 2, /*insideParens=*/true);
  } else if (info.isQuery && info.shape == CommandShape::Bare &&
             c.tokens[c.at].kind != TokenKind::RParen) {
    // get_objects("x"): the only thing allowed inside the parentheses is nothing.
    if (*command + 1 < c.tokens.size() && c.tokens[*command + 1].kind == TokenKind::LParen) {
      got = 1;
    } else {
      return std::nullopt;
    }
  } else {
    got = countArguments(c.tokens, *command + 1, /*insideParens=*/false);
  }
  const size_t want = info.args.size();
  if (got == want || (info.shape == CommandShape::Pose && got == 1)) {
    return std::nullopt;
  }
  std::string names;
  for (size_t i = 0; i < info.args.size(); ++i) {
    names += (i ? ", " : "") + info.args[i].name;
  }
  std::string message = info.name + " takes ";
  if (want == 0) {
    message += "no arguments";
  } else {
    message += plural(want, "argument") + " (" + names + ")";
    if (info.shape == CommandShape::Pose) {
      message += " or one position";
    }
  }
  message += ", got " + std::to_string(got);
  const size_t end = call ? c.at : statementSpan(c.tokens, *command).last;
  TextRange range{t.range.begin, std::max(t.range.end, c.tokens[end].range.end)};
  std::string hint = "write it as '" + info.signature() + ";'";
  if (info.isQuery) {
    hint = "write it as '" + info.signature() + "'";
  }
  if (!info.example.empty() && info.example != info.signature() + ";") {
    hint += ", e.g. '" + info.example + "'";
  }
  std::string split; // `say a; say b` for `say a, b`, when each part is its own statement
  if (info.shape == CommandShape::One && got > 1) {
    const ValueType type = info.args.empty() ? ValueType::Any : info.args[0].type;
    if (type == ValueType::Any && !call) {
      // say "count:", n: a tuple would have to hold numbers only; each part is its own say.
      std::string each;
      for (const std::string& part : argumentTexts(c.source, c.tokens, *command + 1)) {
        each += (each.empty() ? "" : " ") + info.name + " " + part + ";";
      }
      hint = "give each part its own '" + info.name + "': '" + each + "'";
      split = each.substr(0, each.size() - 1); // the statement's own ';' ends the last part
    } else if (type == ValueType::Tuple || type == ValueType::Position) {
      hint += "; to pass a tuple write it in parentheses";
    }
  }
  Diagnostic d = syntaxError(codes::ArgumentCount, range, message, hint);
  if (!split.empty()) {
    if (auto fix = editStatement(c.source, c.tokens, c.commands, c.statementStart, range, split,
                                 "Give each part its own '" + info.name + "'")) {
      d.fixes.push_back(std::move(*fix));
    }
  }
  if (want == 0 && got > 0) {
    // slam 5; get_objects(1): a command that takes nothing, given something. Drop it.
    const size_t last = call ? c.at : statementSpan(c.tokens, *command).last;
    const bool parens = c.tokens[*command + 1].kind == TokenKind::LParen;
    size_t close = *command + 1;
    for (int depth = 0; parens && close < c.tokens.size(); ++close) {
      const TokenKind k = c.tokens[close].kind;
      depth += k == TokenKind::LParen ? 1 : k == TokenKind::RParen ? -1 : 0;
      if (depth == 0) {
        break;
      }
    }
    const uint32_t end = parens && close < c.tokens.size() && !c.tokens[close].synthetic()
                             ? c.tokens[close].range.end
                             : c.tokens[last].range.end;
    if (auto fix = editStatement(c.source, c.tokens, c.commands, c.statementStart,
                                 {t.range.end, end}, "", "Remove the arguments")) {
      d.fixes.push_back(std::move(*fix));
    }
  }
  return d;
}

std::string commandList(const CommandTable& commands, bool queries) {
  std::string out;
  for (const auto& name : commands.names(queries)) {
    out += (out.empty() ? "" : ", ") + name;
  }
  return out;
}

} // namespace

bool startsStatement(const std::vector<Token>& tokens, size_t index) {
  const TokenKind k = tokens[index].kind;
  if (k == TokenKind::Command0 || k == TokenKind::Command1 || k == TokenKind::Command3) {
    return true;
  }
  return k == TokenKind::Identifier && index + 1 < tokens.size() &&
         tokens[index + 1].kind == TokenKind::Assign;
}

Diagnostic missingSemicolon(const SyntaxErrorContext& c) {
  const uint32_t end = c.at > 0 ? c.tokens[c.at - 1].range.end : 0;
  Diagnostic d =
      syntaxError(codes::MissingSemicolon, {end, end}, "missing ';' at the end of the statement",
                  "every command and assignment ends with ';', e.g. 'x = 10;'");
  d.fixes.push_back({"Insert ';'", {end, end}, ";"});
  return d;
}

Diagnostic missingColon(const SyntaxErrorContext& c) {
  const uint32_t end = c.at > 0 ? c.tokens[c.at - 1].range.end : 0;
  const std::string keyword(c.source.slice(c.tokens[c.statementStart].range));
  const bool isElse = c.tokens[c.statementStart].kind == TokenKind::Else;
  Diagnostic d = syntaxError(codes::MissingColon, {end, end},
                             isElse ? "missing ':' after 'else'"
                                    : "missing ':' after the condition of '" + keyword + "'",
                             isElse ? "write 'else:' and indent the block below it"
                                    : "end the '" + keyword + "' line with ':', e.g. '" + keyword +
                                          " x > 0:', and indent the block below it");
  d.fixes.push_back({"Insert ':'", {end, end}, ":"});
  return d;
}

Diagnostic emptyBlock(const SyntaxErrorContext& c, size_t header) {
  const Token& h = c.tokens[header];
  const std::string keyword(c.source.slice(h.range));
  size_t last = header;
  for (size_t i = header; i < c.at && c.tokens[i].kind != TokenKind::Newline; ++i) {
    last = i;
  }
  Diagnostic d =
      syntaxError(codes::EmptyBlock, {h.range.begin, c.tokens[last].range.end},
                  "'" + keyword + "' has no body: the line after it is not indented",
                  "indent the statements that belong to this '" + keyword +
                      "' by 4 spaces, or write 'pass;' on an indented line for an empty body");
  // The fix: indent the next line when it is one simple statement at the header's level (most
  // likely the body, unindented); otherwise give the block a 'pass;'.
  const uint32_t headerLine = c.source.lineStart(c.source.lineOf(h.range.begin));
  const std::string indent(c.source.slice({headerLine, h.range.begin}));
  if (indent.find_first_not_of(' ') != std::string::npos) {
    return d;
  }
  const Token& next = c.tokens[c.at];
  const bool simple = next.kind == TokenKind::Identifier || next.kind == TokenKind::Command0 ||
                      next.kind == TokenKind::Command1 || next.kind == TokenKind::Command3 ||
                      next.kind == TokenKind::Break || next.kind == TokenKind::Continue ||
                      next.kind == TokenKind::Pass;
  size_t end = c.at;
  while (end < c.tokens.size() && c.tokens[end].kind != TokenKind::Newline &&
         c.tokens[end].kind != TokenKind::EndOfFile) {
    ++end;
  }
  const bool oneLine = end + 1 < c.tokens.size() && c.tokens[end].kind == TokenKind::Newline &&
                       c.tokens[end + 1].kind != TokenKind::Indent;
  const uint32_t nextLine = c.source.lineStart(c.source.lineOf(next.range.begin));
  if (simple && oneLine && c.source.slice({nextLine, next.range.begin}) == indent && c.at > 0 &&
      c.tokens[c.at - 1].kind == TokenKind::Newline) {
    d.fixes.push_back({"Indent the next line", {nextLine, next.range.begin}, indent + "    "});
  } else if (c.tokens[last].kind == TokenKind::Colon) {
    const uint32_t at = c.tokens[last].range.end;
    d.fixes.push_back({"Give the block a 'pass;'", {at, at}, "\n" + indent + "    pass;"});
  }
  return d;
}

/// `forward = 1;`, `in = 3;`: the fix renames the variable (every such assignment of the
/// same keyword gets the same new name).
Diagnostic assignToKeyword(const SyntaxErrorContext& c, size_t start) {
  const Token& keyword = c.tokens[start];
  const std::string name(c.source.slice(keyword.range));
  std::string renamed = name + "_value";
  for (int n = 2; n < 100; ++n) {
    const bool used = std::any_of(c.tokens.begin(), c.tokens.end(), [&](const Token& t) {
      return t.kind == TokenKind::Identifier && c.source.slice(t.range) == renamed;
    });
    if (!used) {
      break;
    }
    renamed = name + "_value" + std::to_string(n);
  }
  Diagnostic d =
      syntaxError(codes::AssignToKeyword, {keyword.range.begin, c.tokens[start + 1].range.end},
                  "cannot assign to '" + name + "': it is " +
                      (isCommandKind(keyword.kind) ? "the name of a command" : "a keyword"),
                  "use another variable name, e.g. '" + renamed + "'");
  if (auto fix = editStatement(c.source, c.tokens, c.commands, start, keyword.range, renamed,
                               "Rename to '" + renamed + "'")) {
    d.fixes.push_back(std::move(*fix));
  }
  return d;
}

Diagnostic describeSyntaxError(const SyntaxErrorContext& c) {
  const Describer say{c};
  const Token& tok = c.tokens[c.at];
  const size_t start = c.statementStart;
  const Token& first = c.tokens[start];

  // forward = 1;  if = 3;  True = 1; (then the parser stops at the keyword itself)
  if ((c.at == start && isKeyword(tok.kind) && c.at + 1 < c.tokens.size() &&
       c.tokens[c.at + 1].kind == TokenKind::Assign) ||
      (tok.kind == TokenKind::Assign && c.at == start + 1 && isKeyword(first.kind))) {
    return assignToKeyword(c, start);
  }

  // Python and other languages' habits: def, import, x += 1, keyword arguments, range(3), ...
  if (std::optional<Diagnostic> d = describeForeignConstruct(c)) {
    return std::move(*d);
  }

  // A statement that starts with a name the parser takes for an assignment target.
  if (first.kind == TokenKind::Identifier && c.at == start + 1 &&
      expects(c.expected, TokenKind::Assign)) {
    const std::string name(say.text(start));
    if (tok.kind == TokenKind::EqualEqual) {
      Diagnostic d = syntaxError(codes::UnexpectedToken, tok.range,
                                 "'==' compares values; to assign a value use '='",
                                 "write '" + name + " = ...;'");
      d.fixes.push_back({"Change to '='", tok.range, "="});
      return d;
    }
    const CommandInfo* guess = c.commands.suggest(name);
    const bool call = tok.kind == TokenKind::LParen;
    if (guess) {
      // Show the statement as it would read with the fix, so the reader sees the whole change.
      const size_t last = statementSpan(c.tokens, start).last;
      std::string fixed(c.source.slice({first.range.end, c.tokens[last].range.end}));
      fixed = guess->name + fixed;
      if (call && !guess->isQuery) {
        // navigate_to(3, 2, 0) → goto 3, 2, 0; : commands take their arguments bare.
        const size_t open = start + 1;
        size_t close = open;
        for (int depth = 0; close < c.tokens.size(); ++close) {
          const TokenKind k = c.tokens[close].kind;
          depth += k == TokenKind::LParen ? 1 : k == TokenKind::RParen ? -1 : 0;
          if (depth == 0 || k == TokenKind::Newline || k == TokenKind::EndOfFile) {
            break;
          }
        }
        if (close < c.tokens.size() && c.tokens[close].kind == TokenKind::RParen) {
          fixed =
              guess->name + " " +
              std::string(c.source.slice({c.tokens[open].range.end, c.tokens[close].range.begin}));
        }
      }
      if (fixed.size() > 80 || (call && guess->isQuery)) {
        fixed = guess->example.empty() ? guess->signature() : guess->example;
      } else {
        fixed += ";";
      }
      Diagnostic d = syntaxError(
          call && guess->isQuery ? codes::UnknownFunction : codes::UnknownCommand, first.range,
          (call && guess->isQuery ? "unknown function '" : "unknown command '") + name +
              "'; did you mean '" + guess->name + "'?",
          "write '" + fixed + "'");
      d.fixes.push_back({"Change to '" + guess->name + "'", first.range, guess->name});
      return d;
    }
    if (call) {
      return syntaxError(codes::UnknownFunction, first.range, "RCL has no function '" + name + "'",
                         "use one of the commands (" + commandList(c.commands, false) +
                             ") or perception calls (" + commandList(c.commands, true) + ")");
    }
    return syntaxError(codes::UnknownCommand, first.range, "unknown command '" + name + "'",
                       "the commands are " + commandList(c.commands, false));
  }

  // len(x), abs(y): calls of functions RCL lacks, inside an expression.
  if (tok.kind == TokenKind::LParen && c.at > 0 &&
      c.tokens[c.at - 1].kind == TokenKind::Identifier) {
    const Token& callee = c.tokens[c.at - 1];
    const std::string name(say.text(c.at - 1));
    if (const CommandInfo* guess = c.commands.suggest(name, /*queriesOnly=*/true)) {
      Diagnostic d = syntaxError(
          codes::UnknownFunction, callee.range,
          "unknown function '" + name + "'; did you mean '" + guess->name + "'?",
          "write it as '" + (guess->example.empty() ? guess->signature() : guess->example) + "'");
      d.fixes.push_back({"Change to '" + guess->name + "'", callee.range, guess->name});
      return d;
    }
    return syntaxError(codes::UnknownFunction, callee.range, "RCL has no function '" + name + "'",
                       "RCL has no user functions; the values the robot can give are " +
                           commandList(c.commands, true));
  }

  if (auto d = argumentCount(c)) {
    return *d;
  }

  if ((tok.kind == TokenKind::Else || tok.kind == TokenKind::Elif) && c.at == start) {
    const std::string keyword(say.text(c.at));
    return syntaxError(codes::ElseWithoutIf, tok.range, "'" + keyword + "' without a matching 'if'",
                       "'" + keyword +
                           "' must follow the block of an 'if' and line up with that 'if'");
  }

  if (isCommandKind(tok.kind) && c.at == start && !expects(c.expected, tok.kind)) {
    // A perception call used as a statement: get_objects;
    const std::string name(say.text(c.at));
    return syntaxError(codes::UnexpectedToken, tok.range,
                       "'" + name + "' gives a value but does nothing with it",
                       "store it in a variable, e.g. 'result = " + name + ";'");
  }

  const bool valueExpected = (c.expected & kValueStarts) == kValueStarts &&
                             (c.expected & tokenBit(TokenKind::Semicolon)) == 0;
  if (valueExpected) {
    std::string after = c.at > 0 ? " after " + say.token(c.at - 1) : "";
    return syntaxError(codes::ExpectedExpression, anchor(c, c.at),
                       "expected a value" + after + ", found " + say.token(c.at),
                       "write a number, a string, a variable or an expression here");
  }

  std::string message = "unexpected " + say.token(c.at);
  if (c.at > 0 && c.at != start) {
    message += " after " + say.token(c.at - 1);
  }
  const std::string expected = say.expected(c.expected);
  if (!expected.empty()) {
    message += "; expected " + expected;
  }
  std::string hint;
  if (tok.kind == TokenKind::Comma) {
    hint = "only goto and set_end take several arguments; a tuple needs parentheses: (1, 2, 3)";
  } else if (tok.kind == TokenKind::Assign) {
    hint = "to compare values use '=='";
  } else if (tok.kind == TokenKind::Colon) {
    hint = "':' only ends the line of an 'if', 'elif', 'else', 'while' or 'for'";
  }
  Diagnostic d = syntaxError(codes::UnexpectedToken, anchor(c, c.at), message, hint);
  if (tok.kind == TokenKind::Assign && expects(c.expected, TokenKind::EqualEqual)) {
    d.fixes.push_back({"Change to '=='", tok.range, "=="});
  }
  return d;
}

} // namespace rcl
