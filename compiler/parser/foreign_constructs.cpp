// What the parser says about code written the way of another language, mostly Python: the
// constructs LLMs carry over into RCL (issue 14). Each message names the RCL way; where the edit
// is mechanical a fix-it makes it, and every rewritten statement is parsed again before it is
// offered (parser/fix_edits.h).
//
// Recognised here, each where the LL(1) parser gets stuck on it:
// - block headers RCL lacks (S016): `def f():`, `class C:`, `try:`, `except ...:`, `finally:`,
//   `with ... :`, any other `name ...:` line with an indented block; `if __name__ ==
//   "__main__":`. The block is parsed as a block either way (parser.cpp).
// - statements (S021): `import`/`from`, `return`, `assert`, `del`, `global`, `raise`, `yield`,
//   `end` lines, `let x = 1` and typed declarations, `lambda`, `is`/`is not`, conditional
//   expressions, list comprehensions, Python's `//`.
// - assignments: `x += 1`, `x++` (S018); `x, y = 1, 2` and `a = b = 0` (S019).
// - keyword arguments: `goto(x=1, y=2, yaw=0)` (S020).
// - calls of functions RCL lacks (S006) with what to write instead: `range(3)`, `len(objs)`,
//   `exit()`, `str(n)`, `input()`, and the call `main()` of a function the program defined.
// - units after a number (`2 meters`), trailing commas, chained comparisons `0 < x < 5` (S001).

#include "diagnostics/codes.h"
#include "lexer/literals.h"
#include "lexer/units.h"
#include "parser/fix_edits.h"
#include "parser/syntax_errors.h"
#include "support/number_format.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

namespace rcl {

namespace {

constexpr size_t kNone = static_cast<size_t>(-1);

bool isComparison(TokenKind k) {
  return k == TokenKind::EqualEqual || k == TokenKind::NotEqual || k == TokenKind::Less ||
         k == TokenKind::LessEqual || k == TokenKind::Greater || k == TokenKind::GreaterEqual;
}

bool isStatementEnd(TokenKind k) {
  return k == TokenKind::Semicolon || k == TokenKind::Newline || k == TokenKind::EndOfFile ||
         k == TokenKind::Dedent || k == TokenKind::Indent;
}

std::string lower(std::string_view word) {
  std::string out(word);
  for (char& c : out) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

/// Everything the constructs below need to read the tokens around the error.
struct Reader {
  const SyntaxErrorContext& c;

  const Token& tok(size_t i) const { return c.tokens[std::min(i, c.tokens.size() - 1)]; }
  TokenKind kind(size_t i) const { return tok(i).kind; }
  std::string_view text(size_t i) const { return c.source.slice(tok(i).range); }
  std::string_view text(size_t first, size_t last) const {
    return tokenText(c.source, c.tokens, first, last);
  }
  bool is(size_t i, std::string_view word) const {
    return kind(i) == TokenKind::Identifier && text(i) == word;
  }
  TextRange range(size_t first, size_t last) const {
    return {tok(first).range.begin, tok(last).range.end};
  }

  /// The ')' or ']' that closes the bracket at `open`, or kNone.
  size_t closing(size_t open) const {
    int depth = 0;
    for (size_t i = open; i < c.tokens.size(); ++i) {
      const TokenKind k = kind(i);
      if (k == TokenKind::LParen || k == TokenKind::LBracket) {
        ++depth;
      } else if (k == TokenKind::RParen || k == TokenKind::RBracket) {
        if (--depth == 0) {
          return tok(i).synthetic() ? kNone : i;
        }
      } else if (isStatementEnd(k) || k == TokenKind::Colon) {
        return kNone;
      }
    }
    return kNone;
  }

  /// Top-level comma-separated items of tokens [from, to): (first, last) of each.
  std::vector<std::pair<size_t, size_t>> items(size_t from, size_t to) const {
    std::vector<std::pair<size_t, size_t>> out;
    int depth = 0;
    size_t begin = from;
    for (size_t i = from; i < to; ++i) {
      const TokenKind k = kind(i);
      if (k == TokenKind::LParen || k == TokenKind::LBracket) {
        ++depth;
      } else if (k == TokenKind::RParen || k == TokenKind::RBracket) {
        --depth;
      } else if (k == TokenKind::Comma && depth == 0) {
        out.emplace_back(begin, i - 1);
        begin = i + 1;
      }
    }
    if (begin < to) {
      out.emplace_back(begin, to - 1);
    }
    return out;
  }

  std::optional<FixIt> edit(size_t start, TextRange edited, std::string_view replacement,
                            std::string title) const {
    return editStatement(c.source, c.tokens, c.commands, start, edited, replacement,
                         std::move(title));
  }
  std::optional<FixIt> rewrite(size_t start, std::string_view text, std::string title) const {
    return rewriteStatement(c.source, c.tokens, c.commands, start, text, std::move(title));
  }
};

std::string quoted(std::string_view text) {
  std::string s(text);
  if (s.size() > 60) {
    s = s.substr(0, 57) + "...";
  }
  return "'" + s + "'";
}

// --- block headers --------------------------------------------------------------------------

std::optional<Diagnostic> foreignHeader(const Reader& r) {
  const SyntaxErrorContext& c = r.c;
  const size_t start = c.statementStart;
  if (r.kind(start) != TokenKind::Identifier) {
    return std::nullopt;
  }
  const StatementSpan span = statementSpan(c.tokens, start);
  if (r.kind(span.terminator) != TokenKind::Colon || !isStatementEnd(r.kind(span.terminator + 1)) ||
      c.at > span.terminator) {
    return std::nullopt;
  }
  const size_t colon = span.terminator;
  const TextRange range = r.range(start, colon);
  const std::string header(r.text(start, colon));
  const std::string word = lower(r.text(start));
  const std::optional<BlockSpan> block = blockAfterHeader(c.source, c.tokens, start);
  std::string message;
  std::string hint;
  std::optional<FixIt> fix;
  if (word == "def" || word == "async" || word == "function" || word == "func" || word == "fn") {
    const std::string name =
        r.kind(start + 1) == TokenKind::Identifier ? std::string(r.text(start + 1)) : std::string();
    bool parameters = false;
    for (size_t i = start + 1; i < colon; ++i) {
      if (r.kind(i) == TokenKind::LParen) {
        const size_t close = r.closing(i);
        parameters = close == kNone || close > i + 1;
        break;
      }
    }
    message = "RCL has no functions: " + quoted(header) + " cannot define one";
    if (!parameters && word == "def" && block) {
      hint = "remove the 'def' line and un-indent its block: an RCL program runs its statements "
             "from the top, in order";
      fix = unwrapBlock(c.source, *block, "Remove the 'def' line and un-indent its block");
    } else {
      hint = "remove the '" + std::string(r.text(start)) +
             "' line and write its statements where they are needed, with the values in "
             "variables";
    }
    (void)name;
  } else if (word == "class") {
    message = "RCL has no classes: " + quoted(header) + " cannot define one";
    hint = "write the program's statements at the top level, without the 'class' line";
  } else if (word == "try" || word == "finally") {
    message = "RCL has no exceptions: '" + std::string(r.text(start)) + ":' does nothing";
    hint = "remove the '" + std::string(r.text(start)) +
           ":' line and un-indent its block; the verifier checks every command before the robot "
           "runs it";
    if (block && colon == start + 1) {
      fix = unwrapBlock(c.source, *block, "Remove the line and un-indent its block");
    }
  } else if (word == "except") {
    message = "RCL has no exceptions: an 'except' block never runs";
    hint = "remove the 'except' line and its block";
    if (block) {
      fix = removeBlock(*block, "Remove the 'except' block");
    }
  } else if (word == "with") {
    message = "RCL has no 'with' blocks: " + quoted(header) + " does nothing";
    hint = "remove the 'with' line and un-indent its block";
    if (block) {
      fix = unwrapBlock(c.source, *block, "Remove the 'with' line and un-indent its block");
    }
  } else if (word == "match" || word == "case" || word == "switch") {
    message = "RCL has no '" + std::string(r.text(start)) + "' blocks";
    hint = "choose between cases with 'if', 'elif' and 'else'";
  } else if (word == "loop" || word == "repeat" || word == "forever" || word == "do") {
    message = quoted(header) + " does not start a loop in RCL";
    hint = "loop with 'while' (e.g. 'while True:' with a 'break' in its block) or over a list "
           "with 'for x in list:'";
  } else {
    message = quoted(header) + " does not open a block in RCL";
    hint = "only 'if', 'elif', 'else', 'while' and 'for' lines end in ':' and open a block";
  }
  if (block) {
    hint += "; the indented lines below are checked as ordinary statements";
  }
  return syntaxError(codes::ForeignBlock, range, std::move(message), std::move(hint),
                     std::move(fix));
}

// --- statements starting with a word of another language -------------------------------------

/// True when the statement at `span` is the last of its block (or of the program).
bool lastInBlock(const Reader& r, const StatementSpan& span) {
  size_t i = span.terminator + (span.semicolon ? 1 : 0);
  if (r.kind(i) != TokenKind::Newline) {
    return false;
  }
  ++i;
  return r.kind(i) == TokenKind::Dedent || r.kind(i) == TokenKind::EndOfFile;
}

/// True when nothing but the ends of lines and blocks follows the statement.
bool lastInProgram(const Reader& r, const StatementSpan& span) {
  for (size_t i = span.terminator + (span.semicolon ? 1 : 0); i < r.c.tokens.size(); ++i) {
    const TokenKind k = r.kind(i);
    if (k != TokenKind::Newline && k != TokenKind::Dedent && k != TokenKind::EndOfFile) {
      return false;
    }
  }
  return true;
}

std::optional<Diagnostic> pythonStatement(const Reader& r) {
  const SyntaxErrorContext& c = r.c;
  const size_t start = c.statementStart;
  if (r.kind(start) != TokenKind::Identifier || c.at != start + 1) {
    return std::nullopt;
  }
  const std::string shown(r.text(start));
  const std::string word = lower(shown);
  const StatementSpan span = statementSpan(c.tokens, start);
  const TextRange range = r.range(start, span.last);
  const auto removal = [&](std::string title) {
    return removeStatement(c.source, c.tokens, start, std::move(title));
  };
  std::optional<Diagnostic> d;
  std::optional<FixIt> fix;
  if (word == "import" || word == "from") {
    d = syntaxError(codes::ForeignStatement, range, "RCL has no modules to import",
                    "delete the line: the commands and perception calls are always there");
    fix = removal("Delete the line");
  } else if (word == "return") {
    d = syntaxError(codes::ForeignStatement, range,
                    "RCL has no functions, so 'return' has nothing to return from",
                    "delete it; to leave a loop early use 'break'");
    if (lastInBlock(r, span)) {
      fix = removal("Delete the line");
    }
  } else if (word == "assert") {
    std::string hint = "test the condition with 'if' and say what is wrong";
    if (span.last > start) {
      // `assert cond, message`: the message after the top-level comma is what to say.
      size_t conditionLast = span.last;
      std::string said = "\"check failed\"";
      int depth = 0;
      for (size_t i = start + 1; i <= span.last; ++i) {
        const TokenKind k = r.kind(i);
        depth += k == TokenKind::LParen || k == TokenKind::LBracket ? 1 : 0;
        depth -= k == TokenKind::RParen || k == TokenKind::RBracket ? 1 : 0;
        if (depth == 0 && k == TokenKind::Comma && i > start + 1 && i < span.last) {
          conditionLast = i - 1;
          said = std::string(r.text(i + 1, span.last));
          break;
        }
      }
      const std::string example =
          "if not (" + std::string(r.text(start + 1, conditionLast)) + "): say " + said + ";";
      if (parsesAsRcl(example, c.commands)) {
        hint += ", e.g. '" + example + "'";
      }
    }
    d = syntaxError(codes::ForeignStatement, range, "RCL has no 'assert'", std::move(hint));
  } else if (word == "del" || word == "global" || word == "nonlocal") {
    d = syntaxError(codes::ForeignStatement, range,
                    word == "del"
                        ? std::string("RCL has no 'del': a variable keeps its value")
                        : "RCL has no '" + shown + "': every variable is visible everywhere",
                    "delete the line");
    fix = removal("Delete the line");
  } else if (word == "raise" || word == "throw") {
    d = syntaxError(codes::ForeignStatement, range, "RCL has no exceptions to raise",
                    "say what went wrong with 'say', and leave a loop with 'break'");
  } else if (word == "yield") {
    d = syntaxError(codes::ForeignStatement, range, "RCL has no generators: 'yield' does nothing",
                    "use the value where it is needed");
  } else if ((word == "exit" || word == "quit") && r.kind(start + 1) != TokenKind::LParen) {
    d = syntaxError(codes::UnknownFunction, range,
                    "RCL has no '" + shown + "': a program ends after its last statement",
                    "delete it; to leave a loop early use 'break'");
    if (span.last == start && lastInProgram(r, span)) {
      fix = removal("Delete the line");
    }
  } else if ((word == "end" || word == "endif" || word == "endwhile" || word == "endfor" ||
              word == "done" || word == "fi" || word == "wend" || word == "next") &&
             span.last <= start + 1) {
    d = syntaxError(codes::ForeignStatement, range,
                    "RCL has no '" + std::string(r.text(start, span.last)) +
                        "': a block ends where its indentation ends",
                    "delete the line");
    fix = removal("Delete the line");
  } else if ((word == "let" || word == "var" || word == "const" || word == "local" ||
              word == "int" || word == "float" || word == "str" || word == "bool" ||
              word == "double" || word == "auto" || word == "string" || word == "dim") &&
             r.kind(start + 1) == TokenKind::Identifier && r.kind(start + 2) == TokenKind::Assign) {
    const std::string assignment(r.text(start + 1, span.last));
    const bool type =
        word != "let" && word != "var" && word != "const" && word != "local" && word != "dim";
    fix = r.rewrite(start, assignment, "Remove '" + shown + "'");
    d = syntaxError(codes::ForeignStatement, range,
                    type ? "RCL variables have no declared type: '" + shown + "' is not needed"
                         : "RCL declares no variables: '" + shown + "' is not needed",
                    "assign the variable directly: '" + assignment + ";'");
  } else {
    return std::nullopt;
  }
  if (fix) {
    d->fixes.push_back(std::move(*fix));
  }
  return d;
}

// --- assignments ----------------------------------------------------------------------------

std::optional<Diagnostic> compoundAssignment(const Reader& r) {
  const SyntaxErrorContext& c = r.c;
  const size_t start = c.statementStart;
  const size_t at = c.at;
  if (r.kind(start) != TokenKind::Identifier || at != start + 1) {
    return std::nullopt;
  }
  const TokenKind op = r.kind(at);
  if (op != TokenKind::Plus && op != TokenKind::Minus && op != TokenKind::Star &&
      op != TokenKind::Slash && op != TokenKind::Percent) {
    return std::nullopt;
  }
  const bool adjacent = r.tok(at).range.end == r.tok(at + 1).range.begin;
  const StatementSpan span = statementSpan(c.tokens, start);
  const std::string name(r.text(start));
  const std::string opText(r.text(at));
  std::string assignment;
  std::string written;
  if (adjacent && r.kind(at + 1) == TokenKind::Assign) {
    written = opText + "=";
    if (span.last < at + 2) {
      return std::nullopt; // `x +=` with nothing after: the missing value is the error
    }
    std::string rhs(r.text(at + 2, span.last));
    const bool single = span.last == at + 2 ||
                        (r.closing(at + 2) == span.last && (r.kind(at + 2) == TokenKind::LParen ||
                                                            r.kind(at + 2) == TokenKind::LBracket));
    if (!single) {
      rhs = "(" + rhs + ")";
    }
    assignment = name + " = " + name + " " + opText + " " + rhs;
  } else if (adjacent && (op == TokenKind::Plus || op == TokenKind::Minus) &&
             r.kind(at + 1) == op && span.last == at + 1) {
    written = opText + opText;
    assignment = name + " = " + name + " " + opText + " 1";
  } else {
    return std::nullopt;
  }
  Diagnostic d = syntaxError(codes::CompoundAssignment, r.range(at, adjacent ? at + 1 : at),
                             "RCL has no '" + written + "': assign the new value with '='",
                             "write '" + assignment + ";'");
  if (auto fix = r.rewrite(start, assignment, "Write '" + assignment + ";'")) {
    d.fixes.push_back(std::move(*fix));
  }
  return d;
}

/// A name for the value `x, y, z = get_position("cup")` unpacks: the names joined, unless the
/// program already uses it.
std::string temporaryName(const Reader& r, const std::vector<std::string_view>& names) {
  std::string joined;
  for (std::string_view n : names) {
    joined += (joined.empty() ? "" : "_") + std::string(n);
  }
  for (const std::string& candidate : {joined, joined + "_value"}) {
    bool used = false;
    for (size_t i = 0; i < r.c.tokens.size() && !used; ++i) {
      used = r.kind(i) == TokenKind::Identifier && r.text(i) == candidate;
    }
    if (!used) {
      return candidate;
    }
  }
  return {};
}

std::optional<Diagnostic> multipleAssignment(const Reader& r) {
  const SyntaxErrorContext& c = r.c;
  const size_t start = c.statementStart;
  const size_t at = c.at;
  if (r.kind(start) != TokenKind::Identifier) {
    return std::nullopt;
  }
  const StatementSpan span = statementSpan(c.tokens, start);
  std::vector<std::string_view> names;
  std::string replacement;
  std::string message;
  if (at == start + 1 && r.kind(at) == TokenKind::Comma) {
    // x, y = 1, 2
    size_t i = start;
    while (r.kind(i) == TokenKind::Identifier &&
           (r.kind(i + 1) == TokenKind::Comma || r.kind(i + 1) == TokenKind::Assign)) {
      names.push_back(r.text(i));
      if (r.kind(i + 1) == TokenKind::Assign) {
        break;
      }
      i += 2;
    }
    if (names.size() < 2 || r.kind(i + 1) != TokenKind::Assign || span.last < i + 2) {
      return std::nullopt;
    }
    const size_t assign = i + 1;
    const auto values = r.items(assign + 1, span.last + 1);
    bool readsTargets = false;
    for (size_t k = assign + 1; k <= span.last; ++k) {
      for (std::string_view n : names) {
        readsTargets = readsTargets || (r.kind(k) == TokenKind::Identifier && r.text(k) == n);
      }
    }
    if (values.size() == names.size() && !readsTargets) {
      for (size_t k = 0; k < names.size(); ++k) {
        replacement += (k ? "; " : "") + std::string(names[k]) + " = " +
                       std::string(r.text(values[k].first, values[k].second));
      }
    } else if (values.size() == 1) {
      const std::string temp = temporaryName(r, names);
      if (!temp.empty()) {
        replacement = temp + " = " + std::string(r.text(values[0].first, values[0].second));
        for (size_t k = 0; k < names.size(); ++k) {
          replacement +=
              "; " + std::string(names[k]) + " = " + temp + "[" + std::to_string(k) + "]";
        }
      }
    }
    message = "RCL assigns one variable at a time: " + quoted(r.text(start, span.last)) +
              " assigns " + std::to_string(names.size());
  } else if (r.kind(at) == TokenKind::Assign && r.kind(start + 1) == TokenKind::Assign) {
    // a = b = 0
    size_t i = start;
    while (r.kind(i) == TokenKind::Identifier && r.kind(i + 1) == TokenKind::Assign) {
      names.push_back(r.text(i));
      i += 2;
    }
    if (names.size() < 2 || i != at + 1 || span.last < i) {
      return std::nullopt;
    }
    const std::string value(r.text(i, span.last));
    const bool literal =
        span.last == i && (r.kind(i) == TokenKind::Number || r.kind(i) == TokenKind::String ||
                           r.kind(i) == TokenKind::True || r.kind(i) == TokenKind::False);
    replacement = std::string(names[0]) + " = " + value;
    for (size_t k = 1; k < names.size(); ++k) {
      replacement +=
          "; " + std::string(names[k]) + " = " + (literal ? value : std::string(names[0]));
    }
    message = "RCL assigns one variable at a time: " + quoted(r.text(start, span.last)) +
              " chains " + std::to_string(names.size()) + " assignments";
  } else {
    return std::nullopt;
  }
  std::optional<FixIt> fix;
  if (!replacement.empty()) {
    fix = r.rewrite(start, replacement, "Assign one variable at a time");
  }
  return syntaxError(codes::MultipleAssignment, r.range(start, span.last), std::move(message),
                     fix ? "write one assignment per variable: '" + replacement + ";'"
                         : std::string("write one assignment per variable, e.g. 'x = 1; y = 2;'"),
                     std::move(fix));
}

// --- keyword arguments ----------------------------------------------------------------------

std::optional<Diagnostic> keywordArgument(const Reader& r) {
  const SyntaxErrorContext& c = r.c;
  const size_t at = c.at;
  if (r.kind(at) != TokenKind::Assign || at < 2 || r.kind(at - 1) != TokenKind::Identifier) {
    return std::nullopt;
  }
  const TokenKind before = r.kind(at - 2);
  if (before != TokenKind::LParen && before != TokenKind::Comma && !isCommandKind(before)) {
    return std::nullopt;
  }
  size_t command = kNone;
  if (c.command) {
    command = *c.command;
  } else if (isCommandKind(r.kind(c.statementStart))) {
    command = c.statementStart;
  }
  if (command == kNone || command > at) {
    return std::nullopt;
  }
  const CommandInfo& info = c.commands.at(r.tok(command).command);
  const StatementSpan span = statementSpan(c.tokens, c.statementStart);
  // The argument list: inside the call's parentheses, or the rest of the statement.
  size_t from = command + 1;
  size_t to = span.last + 1;
  size_t close = kNone;
  if (r.kind(from) == TokenKind::LParen) {
    close = r.closing(from);
    if (close != kNone && (info.isQuery || close == span.last)) {
      to = close;
      ++from;
    }
  }
  std::vector<std::string> values;
  std::vector<std::string> given;
  bool allNamed = true;
  for (const auto& [first, last] : r.items(from, to)) {
    if (r.kind(first) == TokenKind::Identifier && r.kind(first + 1) == TokenKind::Assign &&
        last >= first + 2) {
      given.emplace_back(lower(r.text(first)));
      values.emplace_back(r.text(first + 2, last));
    } else {
      allNamed = false;
      given.emplace_back();
      values.emplace_back(r.text(first, last));
    }
  }
  // Named after the command's own argument names: put them in its order.
  if (allNamed && given.size() == info.args.size()) {
    std::vector<std::string> ordered(info.args.size());
    bool matched = true;
    for (size_t k = 0; k < given.size() && matched; ++k) {
      matched = false;
      for (size_t a = 0; a < info.args.size(); ++a) {
        if (lower(info.args[a].name) == given[k] && ordered[a].empty()) {
          ordered[a] = values[k];
          matched = true;
          break;
        }
      }
    }
    if (matched) {
      values = ordered;
    }
  }
  std::string list;
  for (const std::string& v : values) {
    list += (list.empty() ? "" : ", ") + v;
  }
  const std::string name(r.text(at - 1));
  std::optional<FixIt> fix;
  std::string example;
  if (info.isQuery) {
    if (close != kNone) {
      example = info.name + "(" + list + ")";
      fix =
          r.edit(c.statementStart, r.range(command, close), example, "Pass the arguments in order");
    }
  } else if (!values.empty()) {
    example = info.name + " " + list + ";";
    fix = r.rewrite(c.statementStart, info.name + " " + list, "Pass the arguments in order");
  }
  return syntaxError(codes::KeywordArgument, r.range(at - 1, at),
                     "RCL has no keyword arguments: '" + name + "=' names an argument of " +
                         info.name,
                     fix ? "give the values in order, without names: '" + example + "'"
                         : "give the values in order, without names: '" + info.signature() +
                               (info.isQuery ? "'" : ";'"),
                     std::move(fix));
}

// --- expressions ----------------------------------------------------------------------------

std::optional<Diagnostic> isOperator(const Reader& r) {
  const SyntaxErrorContext& c = r.c;
  const size_t at = c.at;
  if (!r.is(at, "is") || !expects(c.expected, TokenKind::EqualEqual)) {
    return std::nullopt;
  }
  const bool negated = r.kind(at + 1) == TokenKind::Not;
  const size_t operand = at + (negated ? 2 : 1);
  const std::string written = negated ? "is not" : "is";
  const TextRange range = r.range(at, negated ? at + 1 : at);
  if (r.is(operand, "None")) {
    return syntaxError(codes::ForeignStatement, r.range(at, operand),
                       "RCL has no '" + written + "' and no None",
                       "an RCL variable always holds a value once assigned; compare with a value "
                       "instead, e.g. 'if objs == []:' for an empty list");
  }
  const std::string replacement = negated ? "!=" : "==";
  Diagnostic d =
      syntaxError(codes::ForeignStatement, range,
                  "RCL has no '" + written + "': compare values with '" + replacement + "'",
                  "write '" + replacement + "' instead of '" + written + "'");
  if (auto fix = r.edit(c.statementStart, range, replacement, "Change to '" + replacement + "'")) {
    d.fixes.push_back(std::move(*fix));
  }
  return d;
}

std::optional<Diagnostic> conditionalExpression(const Reader& r) {
  const SyntaxErrorContext& c = r.c;
  const size_t at = c.at;
  const size_t start = c.statementStart;
  if (r.kind(at) != TokenKind::If || at == start) {
    return std::nullopt;
  }
  const StatementSpan span = statementSpan(c.tokens, start);
  size_t elseAt = kNone;
  int depth = 0;
  for (size_t i = at + 1; i <= span.last; ++i) {
    const TokenKind k = r.kind(i);
    depth += (k == TokenKind::LParen || k == TokenKind::LBracket)   ? 1
             : (k == TokenKind::RParen || k == TokenKind::RBracket) ? -1
                                                                    : 0;
    if (k == TokenKind::Else && depth == 0) {
      elseAt = i;
      break;
    }
  }
  // The value starts after `name =` or after the command.
  size_t valueStart = kNone;
  if (r.kind(start) == TokenKind::Identifier && r.kind(start + 1) == TokenKind::Assign) {
    valueStart = start + 2;
  } else if (r.kind(start) == TokenKind::Command1) {
    valueStart = start + 1;
  }
  Diagnostic d = syntaxError(codes::ForeignStatement, r.range(at, elseAt == kNone ? at : span.last),
                             "RCL has no conditional expressions ('a if condition else b')",
                             "write an 'if' statement with an 'else', each branch with its own "
                             "statement");
  const bool ownLine =
      (start == 0 || r.kind(start - 1) == TokenKind::Newline ||
       r.kind(start - 1) == TokenKind::Indent || r.kind(start - 1) == TokenKind::Dedent) &&
      r.kind(span.terminator + (span.semicolon ? 1 : 0)) == TokenKind::Newline;
  if (elseAt == kNone || valueStart == kNone || valueStart >= at || elseAt + 1 > span.last ||
      !ownLine) {
    return d;
  }
  const std::string prefix(
      c.source.slice({r.tok(start).range.begin, r.tok(valueStart).range.begin}));
  const std::string a(r.text(valueStart, at - 1));
  const std::string condition(r.text(at + 1, elseAt - 1));
  const std::string b(r.text(elseAt + 1, span.last));
  const uint32_t lineStart = c.source.lineStart(c.source.lineOf(r.tok(start).range.begin));
  const std::string indent(c.source.slice({lineStart, r.tok(start).range.begin}));
  const auto build = [&](const std::string& in) {
    return "if " + condition + ":\n" + in + "    " + prefix + a + ";\n" + in + "else:\n" + in +
           "    " + prefix + b + ";";
  };
  if (indent.find_first_not_of(' ') != std::string::npos || !parsesAsRcl(build(""), c.commands)) {
    return d;
  }
  FixIt fix{"Write an if statement",
            {r.tok(start).range.begin,
             span.semicolon ? r.tok(span.terminator).range.end : r.tok(span.last).range.end},
            build(indent)};
  d.hint = "write 'if " + condition + ":' with '" + prefix + a +
           ";' in its block, then 'else:' "
           "with '" +
           prefix + b + ";'";
  d.fixes.push_back(std::move(fix));
  return d;
}

std::optional<Diagnostic> comprehension(const Reader& r) {
  const SyntaxErrorContext& c = r.c;
  if (r.kind(c.at) != TokenKind::For || c.at == c.statementStart) {
    return std::nullopt;
  }
  // The '[' the comprehension is in.
  size_t open = kNone;
  int depth = 0;
  for (size_t i = c.at; i-- > c.statementStart;) {
    const TokenKind k = r.kind(i);
    if (k == TokenKind::RBracket || k == TokenKind::RParen) {
      ++depth;
    } else if (k == TokenKind::LBracket || k == TokenKind::LParen) {
      if (depth == 0) {
        open = i;
        break;
      }
      --depth;
    }
  }
  if (open == kNone) {
    return std::nullopt;
  }
  const size_t close = r.closing(open);
  return syntaxError(
      codes::ForeignStatement, r.range(open, close == kNone ? c.at : close),
      "RCL has no list comprehensions",
      "loop over the list with 'for item in list:' and act on each item in the loop's "
      "block; a list is written whole, e.g. '[\"cup\", \"plate\"]'");
}

std::optional<Diagnostic> lambda(const Reader& r) {
  const size_t at = r.c.at;
  if (at == 0 || !r.is(at - 1, "lambda")) {
    return std::nullopt;
  }
  return syntaxError(codes::ForeignStatement, r.tok(at - 1).range,
                     "RCL has no functions: 'lambda' cannot define one",
                     "write the expression itself where its value is needed");
}

std::optional<Diagnostic> unitWord(const Reader& r) {
  const SyntaxErrorContext& c = r.c;
  const size_t at = c.at;
  if (at == 0 || r.kind(at) != TokenKind::Identifier || r.kind(at - 1) != TokenKind::Number) {
    return std::nullopt;
  }
  const NumberUnit* unit = numberUnit(r.text(at));
  if (unit == nullptr) {
    return std::nullopt;
  }
  const std::string written(r.text(at - 1, at));
  const std::string plain = formatNumber(numberValue(r.text(at - 1)) * unit->factor,
                                         NumberFormat::decimals(unit->radians ? 2 : 6));
  Diagnostic d = syntaxError(codes::UnexpectedToken, r.range(at - 1, at),
                             "RCL numbers have no units: '" + std::string(r.text(at)) + "' after " +
                                 std::string(r.text(at - 1)),
                             "RCL numbers have no units: " + std::string(unit->what) + ", write '" +
                                 plain + "'");
  if (auto fix = r.edit(c.statementStart, r.range(at - 1, at), plain, "Write " + plain)) {
    d.fixes.push_back(std::move(*fix));
  }
  return d;
}

std::optional<Diagnostic> trailingComma(const Reader& r) {
  const SyntaxErrorContext& c = r.c;
  const size_t at = c.at;
  size_t comma = kNone;
  const TokenKind k = r.kind(at);
  if ((k == TokenKind::RBracket || k == TokenKind::RParen) && at > 0 &&
      r.kind(at - 1) == TokenKind::Comma) {
    comma = at - 1;
  } else if (k == TokenKind::Comma &&
             (isStatementEnd(r.kind(at + 1)) || r.kind(at + 1) == TokenKind::RBracket ||
              r.kind(at + 1) == TokenKind::RParen || r.kind(at + 1) == TokenKind::Colon)) {
    comma = at;
  }
  if (comma == kNone) {
    return std::nullopt;
  }
  const TokenKind next = r.kind(comma + 1);
  const std::string where = next == TokenKind::RBracket ? "before ']'"
                            : next == TokenKind::RParen ? "before ')'"
                                                        : "at the end";
  Diagnostic d =
      syntaxError(codes::UnexpectedToken, r.tok(comma).range,
                  "trailing ',' " + where + ": RCL lists and arguments end with their last item",
                  "remove the last ','");
  if (auto fix = r.edit(c.statementStart, r.tok(comma).range, "", "Remove the ','")) {
    d.fixes.push_back(std::move(*fix));
  }
  return d;
}

std::optional<Diagnostic> chainedComparison(const Reader& r) {
  const SyntaxErrorContext& c = r.c;
  const size_t at = c.at;
  if (!isComparison(r.kind(at)) || expects(c.expected, r.kind(at))) {
    return std::nullopt;
  }
  size_t previous = kNone;
  int depth = 0;
  for (size_t i = at; i-- > c.statementStart;) {
    const TokenKind k = r.kind(i);
    if (k == TokenKind::RParen || k == TokenKind::RBracket) {
      ++depth;
    } else if (k == TokenKind::LParen || k == TokenKind::LBracket) {
      if (--depth < 0) {
        break;
      }
    } else if (depth == 0 && isComparison(k)) {
      previous = i;
      break;
    } else if (depth == 0 && (k == TokenKind::And || k == TokenKind::Or || k == TokenKind::Not ||
                              k == TokenKind::Assign || k == TokenKind::If ||
                              k == TokenKind::While || k == TokenKind::Elif || isCommandKind(k))) {
      break;
    }
  }
  if (previous == kNone || previous + 1 >= at) {
    return std::nullopt;
  }
  const std::string middle(r.text(previous + 1, at - 1));
  // The operands around the chain, so that the hint quotes a whole comparison that is RCL:
  // 'if 0 < x < 5:' -> '0 < x and x < 5'.
  size_t leftBegin = previous;
  depth = 0;
  for (size_t i = previous; i-- > c.statementStart;) {
    const TokenKind k = r.kind(i);
    if (k == TokenKind::RParen || k == TokenKind::RBracket) {
      ++depth;
    } else if ((k == TokenKind::LParen || k == TokenKind::LBracket) && --depth < 0) {
      break;
    } else if (depth == 0 && (isComparison(k) || k == TokenKind::And || k == TokenKind::Or ||
                              k == TokenKind::Not || k == TokenKind::Assign || k == TokenKind::If ||
                              k == TokenKind::While || k == TokenKind::Elif || isCommandKind(k))) {
      break;
    }
    leftBegin = i;
  }
  size_t rightEnd = at;
  depth = 0;
  for (size_t i = at + 1; i < r.c.tokens.size(); ++i) {
    const TokenKind k = r.kind(i);
    if (k == TokenKind::LParen || k == TokenKind::LBracket) {
      ++depth;
    } else if ((k == TokenKind::RParen || k == TokenKind::RBracket) && depth-- == 0) {
      break;
    } else if (depth == 0 &&
               (isComparison(k) || k == TokenKind::And || k == TokenKind::Or ||
                k == TokenKind::Colon || k == TokenKind::Semicolon || k == TokenKind::Comma ||
                k == TokenKind::Newline || k == TokenKind::EndOfFile || r.tok(i).synthetic())) {
      break;
    }
    rightEnd = i;
  }
  const std::string left =
      leftBegin < previous ? std::string(r.text(leftBegin, previous - 1)) : std::string("a");
  const std::string right =
      rightEnd > at ? std::string(r.text(at + 1, rightEnd)) : std::string("b");
  Diagnostic d = syntaxError(
      codes::UnexpectedToken, r.tok(at).range,
      "RCL compares two values at a time: a second '" + std::string(r.text(at)) + "' needs 'and'",
      "write '" + left + " " + std::string(r.text(previous)) + " " + middle + " and " + middle +
          " " + std::string(r.text(at)) + " " + right + "'");
  if (auto fix = r.edit(c.statementStart, {r.tok(at).range.begin, r.tok(at).range.begin},
                        "and " + middle + " ", "Insert 'and " + middle + "'")) {
    d.fixes.push_back(std::move(*fix));
  }
  return d;
}

// --- calls of functions RCL lacks -----------------------------------------------------------

void findFunctions(const Reader& r) {
  FunctionDefinitions& defs = *r.c.functions;
  if (defs.scanned) {
    return;
  }
  defs.scanned = true;
  for (size_t i = 0; i + 1 < r.c.tokens.size(); ++i) {
    if (r.is(i, "def") && r.kind(i + 1) == TokenKind::Identifier &&
        (i == 0 || isStatementEnd(r.kind(i - 1)))) {
      FunctionDefinitions::Definition def;
      def.name = r.text(i + 1);
      def.header = i;
      def.parameters = !(r.kind(i + 2) == TokenKind::LParen && r.kind(i + 3) == TokenKind::RParen);
      if (auto block = blockAfterHeader(r.c.source, r.c.tokens, i)) {
        def.blockEnd = block->dedent;
      }
      defs.list.push_back(def);
    }
  }
}

std::optional<Diagnostic> functionCall(const Reader& r) {
  const SyntaxErrorContext& c = r.c;
  const size_t at = c.at;
  if (r.kind(at) != TokenKind::LParen || at == 0 || r.kind(at - 1) != TokenKind::Identifier) {
    return std::nullopt;
  }
  const size_t callee = at - 1;
  const std::string name(r.text(callee));
  const size_t close = r.closing(at);
  const TextRange calleeRange = r.tok(callee).range;
  const size_t start = c.statementStart;
  const StatementSpan span = statementSpan(c.tokens, start);
  const bool wholeStatement = callee == start && close != kNone && close == span.last;
  const auto args =
      close == kNone ? std::vector<std::pair<size_t, size_t>>{} : r.items(at + 1, close);

  if (name == "range") {
    // range(3), range(1, 4), range(0, 10, 2) with constant integers: the list itself.
    std::vector<long> values;
    bool constant = close != kNone && !args.empty() && args.size() <= 3;
    for (const auto& [first, last] : args) {
      if (!constant) {
        break;
      }
      const bool negative = r.kind(first) == TokenKind::Minus;
      const size_t number = first + (negative ? 1 : 0);
      constant = number == last && r.kind(number) == TokenKind::Number && !r.tok(number).hasError();
      if (constant) {
        const double v = numberValue(r.text(number)) * (negative ? -1 : 1);
        constant = v == std::floor(v) && std::fabs(v) <= 1000;
        values.push_back(static_cast<long>(v));
      }
    }
    std::string list;
    if (constant) {
      const long from = values.size() >= 2 ? values[0] : 0;
      const long to = values.size() >= 2 ? values[1] : values[0];
      const long step = values.size() == 3 ? values[2] : 1;
      size_t count = 0;
      if (step != 0) {
        for (long v = from; (step > 0 ? v < to : v > to) && count <= 20; v += step, ++count) {
          list += (list.empty() ? "" : ", ") + std::to_string(v);
        }
      }
      constant = step != 0 && count <= 20;
      list = "[" + list + "]";
    }
    bool ofLength = false;
    for (size_t i = at; close != kNone && i < close; ++i) {
      ofLength = ofLength || r.is(i, "len");
    }
    std::string hint;
    if (constant) {
      hint = "write the numbers as a list, " + quoted(list);
    } else if (ofLength) {
      hint = "loop over the list itself, e.g. 'for item in objs:'";
    } else {
      hint = "to count, set 'i = 0;' before a 'while i < n:' loop and end its block with "
             "'i = i + 1;'";
    }
    Diagnostic d = syntaxError(codes::UnknownFunction, calleeRange, "RCL has no function 'range'",
                               "a 'for' loop goes over a list: " + hint);
    if (constant) {
      if (auto fix = r.edit(start, r.range(callee, close), list, "Write " + list)) {
        d.fixes.push_back(std::move(*fix));
      }
    }
    return d;
  }
  if (name == "len") {
    Diagnostic d =
        syntaxError(codes::UnknownFunction, calleeRange, "RCL has no function 'len'",
                    "to test whether a list is empty compare it with []: 'if objs == []:'; to "
                    "count items add 1 in a 'for' loop: 'n = n + 1;'");
    // len(x) == 0, len(x) > 0: the comparison with [] says the same.
    if (close != kNone && args.size() == 1 && args[0].first == args[0].second &&
        r.kind(args[0].first) == TokenKind::Identifier && r.kind(close + 2) == TokenKind::Number) {
      const TokenKind op = r.kind(close + 1);
      const double n = numberValue(r.text(close + 2));
      std::string comparison;
      if ((op == TokenKind::EqualEqual && n == 0) || (op == TokenKind::Less && n == 1) ||
          (op == TokenKind::LessEqual && n == 0)) {
        comparison = " == []";
      } else if (((op == TokenKind::Greater || op == TokenKind::NotEqual) && n == 0) ||
                 (op == TokenKind::GreaterEqual && n == 1)) {
        comparison = " != []";
      }
      if (!comparison.empty()) {
        const std::string replacement = std::string(r.text(args[0].first)) + comparison;
        if (auto fix = r.edit(start, r.range(callee, close + 2), replacement,
                              "Write '" + replacement + "'")) {
          d.hint = "compare the list with [] instead: '" + replacement + "'";
          d.fixes.push_back(std::move(*fix));
        }
      }
    }
    return d;
  }
  if (name == "exit" || name == "quit") {
    Diagnostic d =
        syntaxError(codes::UnknownFunction, calleeRange, "RCL has no function '" + name + "'",
                    "a program ends after its last statement: delete the call; to leave a "
                    "loop early use 'break'");
    if (wholeStatement && lastInProgram(r, span)) {
      if (auto fix = removeStatement(c.source, c.tokens, start, "Delete the line")) {
        d.fixes.push_back(std::move(*fix));
      }
    }
    return d;
  }
  if (name == "str" || name == "repr") {
    return syntaxError(codes::UnknownFunction, calleeRange, "RCL has no function '" + name + "'",
                       "RCL cannot turn a value into text: say the parts one after another, e.g. "
                       "'say \"count:\"; say n;'");
  }
  if (name == "int" || name == "float" || name == "round" || name == "abs" || name == "min" ||
      name == "max" || name == "sum") {
    Diagnostic d =
        syntaxError(codes::UnknownFunction, calleeRange, "RCL has no function '" + name + "'",
                    name == "int" || name == "float" || name == "round"
                        ? "RCL numbers need no conversion: use the number itself"
                        : "compute it with 'if', e.g. 'if a < b: m = a;'");
    if (name == "float" && args.size() == 1) {
      const std::string inner(r.text(args[0].first, args[0].second));
      if (auto fix = r.edit(start, r.range(callee, close), "(" + inner + ")", "Remove 'float'")) {
        d.fixes.push_back(std::move(*fix));
      }
    }
    return d;
  }
  if (name == "input" || name == "raw_input") {
    Diagnostic d =
        syntaxError(codes::UnknownFunction, calleeRange, "RCL has no function '" + name + "'",
                    "ask the user with query_user: say the question, then read the answer, "
                    "e.g. 'say \"Which one?\"; answer = query_user;'");
    // answer = input("Which one?")
    if (close != kNone && close == span.last && start + 2 == callee &&
        r.kind(start) == TokenKind::Identifier && r.kind(start + 1) == TokenKind::Assign &&
        args.size() <= 1) {
      std::string replacement;
      if (args.size() == 1) {
        replacement = "say " + std::string(r.text(args[0].first, args[0].second)) + "; ";
      }
      replacement += std::string(r.text(start)) + " = query_user";
      if (auto fix = r.rewrite(start, replacement, "Use query_user")) {
        d.hint = "ask the user with query_user: say the question, then read the answer, '" +
                 replacement + ";'";
        d.fixes.push_back(std::move(*fix));
      }
    }
    return d;
  }
  // The call of a function the program defined with 'def'.
  findFunctions(r);
  for (const auto& def : c.functions->list) {
    if (def.name != name || def.header > callee) {
      continue;
    }
    Diagnostic d =
        syntaxError(codes::UnknownFunction, calleeRange,
                    "RCL has no function '" + name + "': the 'def' above does not define one",
                    "delete this call: without its 'def' line, the function's statements "
                    "run where they are written");
    // Only where nothing runs between the definition and the call, so the order stays.
    bool adjacent = def.blockEnd != 0 && !def.parameters && args.empty() && wholeStatement;
    for (size_t i = def.blockEnd; adjacent && i < start; ++i) {
      const TokenKind k = r.kind(i);
      const bool guard = r.is(i, "__name__") || k == TokenKind::If || k == TokenKind::EqualEqual ||
                         k == TokenKind::String || k == TokenKind::Colon;
      adjacent =
          k == TokenKind::Newline || k == TokenKind::Dedent || k == TokenKind::Indent || guard;
    }
    if (adjacent) {
      if (auto fix = removeStatement(c.source, c.tokens, start, "Delete the call")) {
        d.fixes.push_back(std::move(*fix));
      }
    }
    return d;
  }
  return std::nullopt;
}

} // namespace

std::optional<Diagnostic> describeForeignConstruct(const SyntaxErrorContext& context) {
  const Reader r{context};
  using Describe = std::optional<Diagnostic> (*)(const Reader&);
  static constexpr Describe kInOrder[] = {
      foreignHeader,   pythonStatement, compoundAssignment,    multipleAssignment,
      keywordArgument, isOperator,      conditionalExpression, comprehension,
      lambda,          unitWord,        trailingComma,         chainedComparison,
      functionCall};
  for (const Describe describe : kInOrder) {
    if (std::optional<Diagnostic> d = describe(r)) {
      return d;
    }
  }
  return std::nullopt;
}

std::vector<size_t> assignedNames(const SourceText& source, const std::vector<Token>& tokens,
                                  size_t start) {
  const auto kind = [&](size_t i) {
    return i < tokens.size() ? tokens[i].kind : TokenKind::EndOfFile;
  };
  std::vector<size_t> names;
  if (kind(start) != TokenKind::Identifier) {
    return names;
  }
  if (kind(start + 1) == TokenKind::Comma) {
    size_t i = start;
    while (kind(i) == TokenKind::Identifier && kind(i + 1) == TokenKind::Comma) {
      names.push_back(i);
      i += 2;
    }
    if (kind(i) == TokenKind::Identifier && kind(i + 1) == TokenKind::Assign) {
      names.push_back(i);
      return names;
    }
    return {};
  }
  if (kind(start + 1) == TokenKind::Assign) {
    size_t i = start;
    while (kind(i) == TokenKind::Identifier && kind(i + 1) == TokenKind::Assign) {
      names.push_back(i);
      i += 2;
    }
    return names.size() >= 2 ? names : std::vector<size_t>{};
  }
  if (kind(start + 1) == TokenKind::Identifier && kind(start + 2) == TokenKind::Assign) {
    static constexpr std::string_view kDeclarations[] = {"let",    "var",   "const",  "local",
                                                         "int",    "float", "str",    "bool",
                                                         "double", "auto",  "string", "dim"};
    const std::string word = lower(source.slice(tokens[start].range));
    for (std::string_view d : kDeclarations) {
      if (d == word) {
        return {start + 1};
      }
    }
  }
  return {};
}

std::optional<Diagnostic> pythonMainGuard(const SyntaxErrorContext& context) {
  const Reader r{context};
  const size_t at = context.at;
  if (!r.is(at + 1, "__name__") || r.kind(at + 2) != TokenKind::EqualEqual ||
      r.kind(at + 3) != TokenKind::String || stringValue(r.text(at + 3)) != "__main__" ||
      r.kind(at + 4) != TokenKind::Colon) {
    return std::nullopt;
  }
  Diagnostic d = syntaxError(codes::ForeignBlock, r.range(at, at + 4),
                             "RCL programs are not Python modules: " + quoted(r.text(at, at + 4)) +
                                 " is not needed",
                             "remove the line and un-indent its block; the statements of an RCL "
                             "program run from the top, in order");
  const std::optional<BlockSpan> block = blockAfterHeader(context.source, context.tokens, at);
  if (!block) {
    return d;
  }
  // A block that only calls functions the program defines: the calls go with the guard.
  findFunctions(r);
  bool onlyCalls = true;
  for (size_t i = block->indent + 1; i < block->dedent && onlyCalls;) {
    const bool call = r.kind(i) == TokenKind::Identifier && r.kind(i + 1) == TokenKind::LParen &&
                      r.kind(i + 2) == TokenKind::RParen;
    bool defined = false;
    for (const auto& def : context.functions->list) {
      defined = defined || (call && def.name == r.text(i) && !def.parameters);
    }
    onlyCalls = defined;
    i += 3;
    if (r.kind(i) == TokenKind::Semicolon) {
      ++i;
    }
    onlyCalls = onlyCalls && r.kind(i) == TokenKind::Newline;
    ++i;
  }
  if (onlyCalls) {
    d.hint = "remove it with its block: once the 'def' lines are gone, the statements they held "
             "run where they are written";
    d.fixes.push_back(removeBlock(*block, "Remove the block"));
  } else {
    d.fixes.push_back(
        unwrapBlock(context.source, *block, "Remove the line and un-indent its block"));
  }
  return d;
}

std::optional<TakenAsCommand> takeAsCommand(const SyntaxErrorContext& context) {
  const Reader r{context};
  const size_t at = context.at;
  const std::string name(r.text(at));
  static constexpr std::string_view kNotCommands[] = {
      "import", "from",  "return", "assert", "del", "global", "nonlocal", "raise", "yield",  "exit",
      "quit",   "end",   "def",    "class",  "try", "except", "finally",  "with",  "lambda", "let",
      "var",    "const", "int",    "float",  "str", "bool",   "none",     "true",  "false",  "is"};
  const std::string lowered = lower(name);
  for (std::string_view word : kNotCommands) {
    if (word == lowered) {
      return std::nullopt;
    }
  }
  const CommandInfo* guess = context.commands.suggest(name);
  if (guess == nullptr || guess->isQuery) {
    return std::nullopt;
  }
  const auto index = context.commands.indexOf(guess->name);
  if (!index) {
    return std::nullopt;
  }
  // How the statement reads as that command: `navigate_to(3, 2, 0)` is `goto 3, 2, 0;`, and
  // `print("a", b)` is `say "a"; say b;` (say takes one value).
  const StatementSpan span = statementSpan(context.tokens, at);
  std::string rest(r.text(at + 1, span.last));
  bool rewritable = true; // a rewrite with the wrong number of values would itself be an error
  if (r.kind(at + 1) == TokenKind::LParen && r.closing(at + 1) == span.last) {
    const auto args = r.items(at + 2, span.last);
    if (args.empty()) {
      rest.clear();
    } else if (guess->name == "say" && args.size() > 1) {
      rest.clear();
      for (const auto& [first, last] : args) {
        rest += (rest.empty() ? " " : "; say ") + std::string(r.text(first, last));
      }
    } else if (args.size() == guess->args.size() ||
               (guess->shape == CommandShape::Pose && args.size() == 3)) {
      rest = " " + std::string(r.text(at + 2, span.last - 1));
    } else {
      rewritable = false;
    }
  } else if (!rest.empty()) {
    rest = std::string(context.source.slice({r.tok(at).range.end, r.tok(span.last).range.end}));
  }
  const std::string statement = guess->name + rest;
  std::optional<FixIt> fix =
      rewritable ? rewriteStatement(context.source, context.tokens, context.commands, at, statement,
                                    "Change to '" + guess->name + "'")
                 : std::nullopt;
  if (fix && span.semicolon &&
      statement == guess->name + std::string(context.source.slice(
                                     {r.tok(at).range.end, r.tok(span.last).range.end}))) {
    fix->range = r.tok(at).range; // only the name changes
    fix->newText = guess->name;
  }
  return TakenAsCommand{
      syntaxError(codes::UnknownCommand, r.tok(at).range,
                  "unknown command '" + name + "'; did you mean '" + guess->name + "'?",
                  fix ? "write '" + statement + ";'"
                      : "write it as '" +
                            (guess->example.empty() ? guess->signature() + ";" : guess->example) +
                            "'",
                  std::move(fix)),
      *index};
}

} // namespace rcl
