// The LL(1) driver: an explicit parse stack of grammar symbols and end-of-alternative markers,
// a value stack for the tree builder, and error repair and recovery.
//
// Recovery, in order of preference:
//  1. Insertion. When the missing token is certain and nothing else could follow, act as if
//     it were there: ';' at the end of a line or before the next statement, ':' at the end
//     of a header line, an INDENT/DEDENT pair around an empty block. One diagnostic, and the
//     tree is whole.
//  2. Panic mode. Report, skip to a synchronising token (';', ':', end of line, indent,
//     dedent, end of file), then pop the parse stack to the first symbol that can go on with
//     it. The statement list is never popped: tokens it cannot start with are skipped, so a
//     bad statement never swallows the block it is in.
// After a panic, errors stay quiet until a real token has been matched, so one mistake gives
// one diagnostic. Tokens the lexer inserted (a ';' after an unterminated string, a ')' for an
// unclosed '(') are dropped silently when they do not fit: the lexer has reported them.
#include "parser/parser.h"

#include "diagnostics/codes.h"
#include "generated/parser/ll1_tables.h"
#include "lexer/lexer.h"
#include "parser/fix_edits.h"
#include "parser/statement_walk.h"
#include "parser/syntax_errors.h"
#include "parser/tree_builder.h"

#include <algorithm>
#include <memory>

namespace rcl {

namespace {

constexpr uint16_t kTerminalEnd = kTokenKindCount;
constexpr uint16_t kEndMarkerBase = kTokenKindCount + ll1::kNonterminalCount;
constexpr uint16_t kStatementList = ll1::NT_stmts;

/// Actions that build nothing when their alternative matched a single operand.
constexpr bool passesOperandUp(int production) {
  const BuildAction action = ll1::kProductions[production].action;
  return action == BuildAction::BoolChain || action == BuildAction::BinaryChain ||
         action == BuildAction::Compare || action == BuildAction::Postfix;
}

/// The leftmost derivation the table forces from a nonterminal on a given token, done once:
/// expanding `expr` on NUMBER always walks expr → and_expr → ... → primary → NUMBER, pushing the
/// same symbols and opening the same alternatives. The parser replays that in one step instead
/// of ten. The closure stops at a terminal or at an end-of-alternative marker, where values
/// are needed.
class ExpansionClosures {
public:
  struct Closure {
    uint32_t symbolsBegin = 0; // into symbols: what replaces the nonterminal, bottom first
    uint16_t symbolCount = 0;
    uint32_t marksBegin = 0; // into marks: the alternatives opened, outermost first
    uint16_t markCount = 0;
    bool valid = false;
  };

  static const ExpansionClosures& get() {
    static const ExpansionClosures closures;
    return closures;
  }
  const Closure& at(uint16_t nonterminal, TokenKind kind) const {
    return table_[(nonterminal - kTerminalEnd) * kTokenKindCount + static_cast<int>(kind)];
  }
  const uint16_t* symbols(const Closure& c) const { return symbols_.data() + c.symbolsBegin; }
  const uint16_t* marks(const Closure& c) const { return marks_.data() + c.marksBegin; }

private:
  ExpansionClosures() {
    table_.resize(static_cast<size_t>(ll1::kNonterminalCount) * kTokenKindCount);
    for (int n = 0; n < ll1::kNonterminalCount; ++n) {
      for (int k = 0; k < kTokenKindCount; ++k) {
        if (ll1::kTable[n][k] < 0) {
          continue;
        }
        std::vector<uint16_t> stack{static_cast<uint16_t>(kTerminalEnd + n)};
        std::vector<uint16_t> opened;
        // Expand while a nonterminal is on top; ε-alternatives without an action just vanish.
        while (!stack.empty() && stack.back() >= kTerminalEnd && stack.back() < kEndMarkerBase) {
          const int production = ll1::kTable[stack.back() - kTerminalEnd][k];
          if (production < 0) {
            break; // cannot happen for a consistent table; the main loop will report
          }
          stack.pop_back();
          const ll1::Production& p = ll1::kProductions[production];
          if (p.action != BuildAction::None) {
            stack.push_back(static_cast<uint16_t>(kEndMarkerBase + production));
            opened.push_back(static_cast<uint16_t>(production));
          }
          for (int i = p.rhsLength - 1; i >= 0; --i) {
            stack.push_back(ll1::kRhs[p.rhsBegin + i]);
          }
        }
        Closure& c = table_[static_cast<size_t>(n) * kTokenKindCount + k];
        c.valid = true;
        c.symbolsBegin = static_cast<uint32_t>(symbols_.size());
        c.symbolCount = static_cast<uint16_t>(stack.size());
        symbols_.insert(symbols_.end(), stack.begin(), stack.end());
        c.marksBegin = static_cast<uint32_t>(marks_.size());
        c.markCount = static_cast<uint16_t>(opened.size());
        marks_.insert(marks_.end(), opened.begin(), opened.end());
      }
    }
  }

  std::vector<Closure> table_;
  std::vector<uint16_t> symbols_;
  std::vector<uint16_t> marks_;
};

class Parser {
public:
  Parser(const SourceText& source, const CommandTable& commands, std::vector<Token>& tokens,
         SyntaxTree& tree, std::vector<Diagnostic>& diagnostics,
         std::vector<ReusableStatement>& reusable, std::vector<ReusableValue>& reusableValues,
         const PreviousParse* previous)
      : source_(source), commands_(commands), tokens_(tokens), diagnostics_(diagnostics),
        builder_(source, tokens, tree, diagnostics), tree_(tree), reusable_(reusable),
        reusableValues_(reusableValues), previous_(previous) {
    // Where the lexer complained: a syntax error right next to one is its echo (an illegal
    // character the lexer dropped leaves `x = 1 @ 2` as `x = 1 2`).
    lexerDiagnostics_ = static_cast<uint32_t>(diagnostics.size());
    for (size_t i = 0; i < diagnostics.size(); ++i) {
      const Diagnostic& d = diagnostics[i];
      lexicalErrors_.push_back(d.range.begin);
      if (d.phase == Phase::Lexical && d.severity == Severity::Error) {
        lexicalOnly_.emplace_back(d.range.begin, static_cast<uint32_t>(i));
      }
    }
    std::sort(lexicalErrors_.begin(), lexicalErrors_.end());
    std::sort(lexicalOnly_.begin(), lexicalOnly_.end());
  }

  Node* run();
  /// Syntax errors found past kMaxSyntaxDiagnostics.
  uint64_t omitted() const { return omitted_; }

private:
  struct Mark {
    uint32_t valueBase;
    uint16_t production;
    bool error;
  };

  TokenKind current() const { return pending_.empty() ? tokens_[pos_].kind : pending_.back(); }
  void collapseChain(TokenKind kind, size_t& steps, size_t stepLimit);
  void shift();
  void finish(int production);
  uint64_t expectedSet() const;
  void recover();
  void panic();
  void report(Diagnostic diagnostic, bool markError = true);
  SyntaxErrorContext context() const;
  std::optional<size_t> openCommand() const;
  bool nearLexicalError() const;
  /// At the first token of a statement: `SLAM;`, `graps "x";`, `print("hi")` are taken as the
  /// command they most likely name (spec section 3), and `if __name__ == "__main__":` is
  /// reported as the Python it is.
  void statementStart(TokenKind kind);
  /// Byte range of the statement that starts at token statementStart_: from the end of the
  /// token before it to the ';', ':' or line end after it.
  TextRange statementRange();
  /// The lexical diagnostics (indexes into diagnostics_) inside the current statement.
  void lexicalErrorsInStatement(std::vector<uint32_t>& out);
  /// Every error the lexer reported inside the current statement, syntactic ones (S008) too.
  void lexerErrorsInStatement(std::vector<uint32_t>& out);
  /// A syntax error not reported because its statement holds a lexical one: the lexical
  /// diagnostic's fix must then fix the statement too (or it is no fix).
  void mergeIntoLexicalFix(const Diagnostic& syntax, const std::vector<uint32_t>& lexical);

  // Incremental parsing (parse with a PreviousParse). The parser is at a top-level statement
  // boundary when the statement list of the program is on top of the stack and nothing else is
  // open: every statement starts from the same parser state there.
  bool atTopLevelBoundary(uint16_t symbol) const {
    return symbol == kStatementList && stack_.size() == 3 && marks_.size() == 1 && pending_.empty();
  }
  /// At a boundary: ends the statement recorded since the last one, reuses the previous
  /// parse's statement here if there is one (true: the parser is then past it), or starts
  /// recording the statement that begins here.
  bool topLevelBoundary();
  void closeStatement();
  bool reuseStatement();
  /// Whether `old` of the previous parse, moved by `shift` bytes, is the text at pos_.
  bool sameStatement(const ReusableStatement& old, int64_t shift) const;
  void adoptStatement(const ReusableStatement& old, int64_t shift);
  Node* copyTree(const Node* root, int64_t shift);

  const SourceText& source_;
  const CommandTable& commands_;
  std::vector<Token>& tokens_;
  std::vector<Diagnostic>& diagnostics_;
  TreeBuilder builder_;
  const ExpansionClosures& closures_ = ExpansionClosures::get();

  std::vector<uint16_t> stack_;
  std::vector<ParseValue> values_;
  std::vector<Mark> marks_;
  std::vector<TokenKind> pending_;      // tokens inserted by repairs; back() comes next
  std::vector<uint32_t> lexicalErrors_; // where lexical diagnostics begin, sorted
  /// Phase::Lexical diagnostics only: (where it begins, index into diagnostics_), sorted.
  std::vector<std::pair<uint32_t, uint32_t>> lexicalOnly_;
  uint32_t lexerDiagnostics_ = 0; // diagnostics_[0, this) are the lexer's
  size_t pos_ = 0;
  size_t statementStart_ = 0;
  size_t lastHeader_ = 0;
  size_t checkedStatement_ = SIZE_MAX; // statementStart_ already looked at by statementStart()
  size_t quietStatement_ = SIZE_MAX;   // a statement whose one syntax error is reported
  size_t rangeOfStatement_ = SIZE_MAX; // the statement statementRange_ belongs to
  TextRange statementRange_;
  size_t statementEnd_ = 0; // the token that ends it: ';', ':', NEWLINE, DEDENT or EOF
  mutable FunctionDefinitions functions_; // a cache the messages fill
  bool quiet_ = false;                    // after a panic, until a real token is matched
  size_t reported_ = 0;                   // syntax errors found, kept or not
  uint64_t omitted_ = 0;
  Node* root_ = nullptr;

  SyntaxTree& tree_;
  std::vector<ReusableStatement>& reusable_;
  std::vector<ReusableValue>& reusableValues_;
  const PreviousParse* previous_;
  static constexpr size_t kNone = SIZE_MAX;
  size_t recording_ = kNone;  // the token the statement being recorded starts at
  size_t recordedValues_ = 0; // values_.size() when it started
  size_t recordedDiagnostics_ = 0;
  bool disturbed_ = false;     // it reported, repaired, or depended on the state before it
  size_t hookFiredAt_ = kNone; // where statementStart() last took a name as something else
  bool guardFired_ = false;
  size_t reused_ = 0;
  std::vector<std::pair<const Node*, const Node*>> copied_;

public:
  size_t reused() const { return reused_; }
  std::vector<std::pair<const Node*, const Node*>> takeCopied() { return std::move(copied_); }
};

Node* Parser::run() {
  stack_.reserve(256);
  values_.reserve(256);
  marks_.reserve(128);
  stack_.push_back(ll1::kStartSymbol);
  // A guard against a recovery bug looping: every step consumes a token, pops a symbol or
  // expands a production, and expansions per token are bounded by the grammar.
  const size_t stepLimit = 64 * tokens_.size() + 1024;
  for (size_t steps = 0; !stack_.empty(); ++steps) {
    if (steps > stepLimit) {
      Diagnostic d;
      d.phase = Phase::Syntactic;
      d.code = std::string(codes::UnexpectedToken);
      d.range = tokens_[pos_].range;
      d.message = "the parser could not make progress here (an internal error in rcl)";
      diagnostics_.push_back(std::move(d));
      guardFired_ = true;
      break;
    }
    const uint16_t symbol = stack_.back();
    if (symbol >= kEndMarkerBase) {
      stack_.pop_back();
      // Most expression levels only pass one operand up: leave it where it is.
      const Mark& mark = marks_.back();
      if (passesOperandUp(symbol - kEndMarkerBase) && !mark.error &&
          values_.size() == mark.valueBase + 1 && values_.back().node) {
        marks_.pop_back();
        continue;
      }
      finish(symbol - kEndMarkerBase);
      continue;
    }
    TokenKind kind = current();
    if (pos_ == statementStart_ && pos_ != checkedStatement_ && pending_.empty() &&
        (kind == TokenKind::Identifier || kind == TokenKind::If)) [[unlikely]] {
      checkedStatement_ = pos_;
      statementStart(kind);
      kind = current();
    }
    if (atTopLevelBoundary(symbol) && topLevelBoundary()) {
      continue;
    }
    if (symbol < kTerminalEnd) {
      if (symbol == static_cast<uint16_t>(kind)) {
        stack_.pop_back();
        shift();
      } else {
        recover();
      }
      continue;
    }
    const ExpansionClosures::Closure& closure = closures_.at(symbol, kind);
    if (closure.valid) {
      stack_.pop_back();
      if (closure.symbolCount == 0 && closure.markCount == 0) {
        collapseChain(kind, steps, stepLimit);
        continue;
      }
      const uint16_t* symbols = closures_.symbols(closure);
      stack_.insert(stack_.end(), symbols, symbols + closure.symbolCount);
      const uint16_t* opened = closures_.marks(closure);
      const auto base = static_cast<uint32_t>(values_.size());
      for (uint16_t i = 0; i < closure.markCount; ++i) {
        marks_.push_back({base, opened[i], false});
      }
    } else {
      recover();
    }
  }
  while (!marks_.empty()) {
    finish(marks_.back().production); // only after the step guard fired
  }
  if (guardFired_) {
    reusable_.clear(); // a parse that gave up is no base for the next one
    reusableValues_.clear();
  }
  if (!root_) {
    // The start alternative always has an action, so this is only reached after the guard.
    root_ = values_.empty() || !values_.front().node ? nullptr : values_.front().node;
  }
  return root_;
}

void Parser::collapseChain(TokenKind kind, size_t& steps, size_t stepLimit) {
  // The loop of run(), for the steps that end an expression: after an operand, each level of
  // the chain (or, and, comparison, arith, term, postfix) sees a token that does not continue
  // it, derives nothing from its tail and passes its one operand up. That was two trips round
  // the main loop per level for every operand; here it is one test per level. Anything else
  // goes back to run(), as do the steps past the guard, so the behaviour is the loop's own.
  while (!stack_.empty() && steps + 1 <= stepLimit) {
    const uint16_t symbol = stack_.back();
    if (symbol >= kEndMarkerBase) {
      const Mark& mark = marks_.back();
      if (!passesOperandUp(symbol - kEndMarkerBase) || mark.error ||
          values_.size() != mark.valueBase + 1 || !values_.back().node) {
        return;
      }
      marks_.pop_back();
    } else if (symbol < kTerminalEnd) {
      return;
    } else {
      const ExpansionClosures::Closure& closure = closures_.at(symbol, kind);
      if (!closure.valid || closure.symbolCount != 0 || closure.markCount != 0) {
        return;
      }
    }
    stack_.pop_back();
    ++steps;
  }
}

void Parser::shift() {
  if (!pending_.empty()) {
    if (pending_.back() == TokenKind::Semicolon) {
      statementStart_ = pos_; // an inserted ';': the next statement starts here
    }
    pending_.pop_back(); // an inserted token: it has no text and builds nothing
    return;
  }
  const Token& t = tokens_[pos_];
  values_.push_back({nullptr, static_cast<uint32_t>(pos_)});
  if (!t.synthetic()) {
    quiet_ = false;
  }
  switch (t.kind) {
  case TokenKind::Newline:
  case TokenKind::Indent:
  case TokenKind::Dedent:
  case TokenKind::Semicolon:
  case TokenKind::Colon: // a same-line body: `if x: say 1;`
    statementStart_ = pos_ + 1;
    break;
  case TokenKind::If:
  case TokenKind::Elif:
  case TokenKind::Else:
  case TokenKind::While:
  case TokenKind::For:
    lastHeader_ = pos_;
    break;
  default:
    break;
  }
  if (t.kind != TokenKind::EndOfFile) {
    ++pos_;
  }
}

void Parser::finish(int production) {
  const Mark mark = marks_.back();
  marks_.pop_back();

  const std::span<const ParseValue> span(values_.data() + mark.valueBase,
                                         values_.size() - mark.valueBase);
  const uint32_t fallback = pos_ > 0 ? tokens_[pos_ - 1].range.end : 0;
  const BuildAction action = ll1::kProductions[production].action;
  if (action == BuildAction::UnexpectedIndent) {
    disturbed_ = true; // whether it is reported depends on the error line before it
  }
  Node* node = builder_.build(action, span, mark.error, fallback);
  if (action == BuildAction::Assign && node->hasError() && !span.empty() && !span.front().node)
      [[unlikely]] {
    // `x, y = 1, 2`, `a = b = 0`, `let d = 0.5`: every name it assigns counts as defined.
    const std::vector<size_t> names = assignedNames(source_, tokens_, span.front().token);
    if (!names.empty()) {
      node = builder_.assignments(names, node->range);
    }
  }
  values_.resize(mark.valueBase);
  values_.push_back({node, 0});
  if (marks_.empty()) {
    root_ = node; // the start alternative, Program, is the outermost
  }
}

uint64_t Parser::expectedSet() const {
  // What could come next given the whole stack, not just its top: walk down through
  // nonterminals that can derive nothing.
  uint64_t mask = 0;
  for (size_t i = stack_.size(); i-- > 0;) {
    const uint16_t symbol = stack_[i];
    if (symbol >= kEndMarkerBase) {
      continue;
    }
    if (symbol < kTerminalEnd) {
      return mask | (1ULL << symbol);
    }
    mask |= ll1::kFirst[symbol - kTerminalEnd];
    if (!ll1::kNullable[symbol - kTerminalEnd]) {
      return mask;
    }
  }
  return mask;
}

std::optional<size_t> Parser::openCommand() const {
  for (size_t i = marks_.size(); i-- > 0;) {
    const BuildAction action = ll1::kProductions[marks_[i].production].action;
    if (action == BuildAction::Command || action == BuildAction::Query) {
      const ParseValue& first = values_[marks_[i].valueBase];
      if (marks_[i].valueBase < values_.size() && !first.node) {
        return first.token;
      }
      return std::nullopt;
    }
    if (action == BuildAction::Block || action == BuildAction::Program ||
        action == BuildAction::If || action == BuildAction::While || action == BuildAction::For ||
        action == BuildAction::Assign) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

SyntaxErrorContext Parser::context() const {
  SyntaxErrorContext c{source_, tokens_, commands_, 0, 0, 0, std::nullopt, &functions_};
  c.at = pos_;
  c.statementStart = std::min(statementStart_, pos_);
  c.expected = expectedSet();
  c.command = openCommand();
  return c;
}

void Parser::statementStart(TokenKind kind) {
  const SyntaxErrorContext c = context();
  // Both cases below depend on the statement's own tokens only. When one applies, neither this
  // statement nor the one before it (whose lookahead this is) is reused by a later parse.
  const auto fired = [this] {
    hookFiredAt_ = pos_;
    disturbed_ = true;
  };
  if (kind == TokenKind::If) {
    if (std::optional<Diagnostic> d = pythonMainGuard(c)) {
      // The condition names Python's module variable: flagged, so the analysis skips it.
      fired();
      tokens_[pos_ + 1].flags |= TokenHasError;
      report(std::move(*d), /*markError=*/false);
      quietStatement_ = statementStart_;
    }
    return;
  }
  if (tokens_[pos_ + 1].kind == TokenKind::Assign) {
    return;
  }
  if (std::optional<TakenAsCommand> taken = takeAsCommand(c)) {
    // The statement is parsed, and analysed, as the command the name most likely meant: its
    // arguments are checked and it counts for the prerequisites (`SLAM; goto 1, 2, 0;` gives no
    // missing-slam error). Its one syntax error is the unknown name.
    fired();
    Token& t = tokens_[pos_];
    t.kind = commands_.at(taken->command).tokenKind();
    t.command = taken->command;
    report(std::move(taken->diagnostic), /*markError=*/false);
    quietStatement_ = statementStart_;
  }
}

void Parser::report(Diagnostic diagnostic, bool markError) {
  // One diagnostic per mistake: nothing while recovering from the last error, nothing in a
  // statement that holds a lexical error (spec section 2) or whose one error is reported, and
  // nothing right after a token the lexer already complained about.
  if (markError && !marks_.empty()) {
    marks_.back().error = true;
  }
  if (quiet_ || quietStatement_ == statementStart_) {
    return;
  }
  if (!lexicalOnly_.empty()) {
    std::vector<uint32_t> lexical;
    lexicalErrorsInStatement(lexical);
    if (!lexical.empty()) {
      quietStatement_ = statementStart_;
      mergeIntoLexicalFix(diagnostic, lexical);
      return;
    }
  }
  if (nearLexicalError()) {
    // An echo of what the lexer reported next to it (`y = (1 +;` after the '(' it closed): the
    // lexer's fixes in the statement must then fix this too, or they are no fix.
    std::vector<uint32_t> lexer;
    lexerErrorsInStatement(lexer);
    if (!lexer.empty()) {
      mergeIntoLexicalFix(diagnostic, lexer);
    }
    return;
  }
  builder_.noteErrorLine(source_.lineOf(diagnostic.range.begin));
  if (reported_ < kMaxSyntaxDiagnostics) {
    diagnostics_.push_back(std::move(diagnostic));
  } else {
    ++omitted_;
  }
  ++reported_;
}

TextRange Parser::statementRange() {
  if (rangeOfStatement_ == statementStart_) {
    return statementRange_;
  }
  const size_t start = std::min(statementStart_, tokens_.size() - 1);
  const uint32_t begin = start > 0 ? tokens_[start - 1].range.end : 0;
  const size_t i = statementTerminator(tokens_, std::max(start, pos_));
  const uint32_t end = i < tokens_.size() ? tokens_[i].range.begin : source_.size();
  rangeOfStatement_ = statementStart_;
  statementEnd_ = i;
  statementRange_ = TextRange{begin, std::max(begin, end)};
  return statementRange_;
}

void Parser::lexicalErrorsInStatement(std::vector<uint32_t>& out) {
  const TextRange range = statementRange();
  auto it = std::lower_bound(lexicalOnly_.begin(), lexicalOnly_.end(),
                             std::pair<uint32_t, uint32_t>{range.begin, 0});
  for (; it != lexicalOnly_.end() && it->first < range.end; ++it) {
    out.push_back(it->second);
  }
}

void Parser::lexerErrorsInStatement(std::vector<uint32_t>& out) {
  const TextRange range = statementRange();
  for (uint32_t i = 0; i < lexerDiagnostics_; ++i) {
    const Diagnostic& d = diagnostics_[i];
    if (d.severity == Severity::Error && d.range.begin >= range.begin &&
        d.range.begin <= range.end) {
      out.push_back(i);
    }
  }
}

void Parser::mergeIntoLexicalFix(const Diagnostic& syntax, const std::vector<uint32_t>& lexical) {
  // Applying every fix-it must leave no error behind, and the syntax error is not reported: so
  // the lexical fixes of its statement are kept only if the statement then parses, alone (the
  // syntax error was their echo, `if a && b:`) or with the syntax error's fix merged into the
  // nearest of them (`if x > 0 {` lacks its ':' once the '{' is gone). Otherwise they would
  // not fix the statement, and they are dropped.
  const TextRange statement = statementRange();
  const TokenKind terminator = tokens_[std::min(statementEnd_, tokens_.size() - 1)].kind;
  const TokenKind first = tokens_[std::min(statementStart_, tokens_.size() - 1)].kind;
  const auto parsesWith = [&](const std::vector<const FixIt*>& fixes) {
    std::vector<const FixIt*> sorted = fixes;
    std::sort(sorted.begin(), sorted.end(),
              [](const FixIt* a, const FixIt* b) { return a->range.begin < b->range.begin; });
    std::string text;
    uint32_t at = statement.begin;
    for (const FixIt* f : sorted) {
      if (f->range.begin < at || f->range.end > statement.end) {
        return false; // overlapping, or reaching out of the statement
      }
      text += source_.slice({at, f->range.begin});
      text += f->newText;
      at = f->range.end;
    }
    text += source_.slice({at, statement.end});
    const size_t lead = text.find_first_not_of(" \t\r\n\f");
    text.erase(0, lead == std::string::npos ? text.size() : lead);
    if (terminator == TokenKind::Semicolon) {
      text += ";";
    } else if (terminator == TokenKind::Colon) {
      text += ":";
    }
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) {
      text.pop_back();
    }
    if (!text.empty() && text.back() == ':') {
      text += " pass;";
    }
    if (first == TokenKind::Elif || first == TokenKind::Else) {
      text = "if True: pass;\n" + text;
    }
    return parsesAsRcl(text, commands_);
  };
  std::vector<const FixIt*> fixes;
  for (const uint32_t index : lexical) {
    if (!diagnostics_[index].fixes.empty()) {
      fixes.push_back(&diagnostics_[index].fixes.front());
    }
  }
  if (!fixes.empty() && parsesWith(fixes)) {
    return;
  }
  if (!syntax.fixes.empty() && !fixes.empty()) {
    const FixIt& f2 = syntax.fixes.front();
    Diagnostic* target = nullptr;
    uint32_t bestDistance = UINT32_MAX;
    for (const uint32_t index : lexical) {
      Diagnostic& d = diagnostics_[index];
      if (d.fixes.empty()) {
        continue;
      }
      const FixIt& f1 = d.fixes.front();
      const bool apart = f1.range.end <= f2.range.begin || f2.range.end <= f1.range.begin;
      const bool sameInsertion =
          f1.range.empty() && f2.range.empty() && f1.range.begin == f2.range.begin;
      if (!apart || sameInsertion) {
        continue;
      }
      const uint32_t distance = f1.range.end <= f2.range.begin ? f2.range.begin - f1.range.end
                                                               : f1.range.begin - f2.range.end;
      if (distance < bestDistance) {
        bestDistance = distance;
        target = &d;
      }
    }
    if (target != nullptr) {
      const FixIt& f1 = target->fixes.front();
      FixIt merged;
      if (f1.range.end <= f2.range.begin) {
        merged.range = {f1.range.begin, f2.range.end};
        merged.newText =
            f1.newText + std::string(source_.slice({f1.range.end, f2.range.begin})) + f2.newText;
      } else {
        merged.range = {f2.range.begin, f1.range.end};
        merged.newText =
            f2.newText + std::string(source_.slice({f2.range.end, f1.range.begin})) + f1.newText;
      }
      std::string second = f2.title.empty() ? std::string("fix the statement") : f2.title;
      second[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(second[0])));
      merged.title = f1.title + " and " + second;
      std::vector<const FixIt*> withMerged;
      for (const FixIt* f : fixes) {
        withMerged.push_back(f == &f1 ? &merged : f);
      }
      if (parsesWith(withMerged)) {
        target->fixes.assign(1, std::move(merged));
        return;
      }
    }
  }
  for (const uint32_t index : lexical) {
    diagnostics_[index].fixes.clear();
  }
}

bool Parser::nearLexicalError() const {
  if (tokens_[pos_].hasError() || (pos_ > 0 && tokens_[pos_ - 1].hasError())) {
    return true;
  }
  const uint32_t from = pos_ > 0 ? tokens_[pos_ - 1].range.begin : 0;
  auto it = std::lower_bound(lexicalErrors_.begin(), lexicalErrors_.end(), from);
  return it != lexicalErrors_.end() && *it <= tokens_[pos_].range.end;
}

void Parser::recover() {
  disturbed_ = true;
  if (!pending_.empty()) {
    pending_.pop_back(); // an insertion that did not fit after all; drop it
    return;
  }
  const Token& tok = tokens_[pos_];
  if (tok.synthetic() && tok.kind != TokenKind::Newline && tok.kind != TokenKind::Dedent &&
      tok.kind != TokenKind::EndOfFile) {
    ++pos_;
    return;
  }
  const uint64_t expected = expectedSet();
  const bool lineEnds = tok.kind == TokenKind::Newline || tok.kind == TokenKind::EndOfFile ||
                        tok.kind == TokenKind::Dedent;
  if ((expected & tokenBit(TokenKind::Semicolon)) &&
      (lineEnds || (startsStatement(tokens_, pos_) && pos_ > statementStart_))) {
    report(missingSemicolon(context()));
    pending_.push_back(TokenKind::Semicolon);
    return;
  }
  if ((expected & tokenBit(TokenKind::Colon)) && tok.kind == TokenKind::Newline) {
    report(missingColon(context()));
    pending_.push_back(TokenKind::Colon);
    return;
  }
  if (expected == tokenBit(TokenKind::Indent)) {
    report(emptyBlock(context(), lastHeader_));
    pending_.push_back(TokenKind::Dedent);
    pending_.push_back(TokenKind::Indent);
    return;
  }
  report(describeSyntaxError(context()));
  panic();
}

void Parser::panic() {
  quiet_ = true;
  // A ':' inside a simple statement ends nothing (`key = lambda o: o`, `d = {"a": 1}`); only a
  // header's ':' does, and any ':' that ends its line (a broken header, spec section 3).
  const TokenKind first = tokens_[std::min(statementStart_, tokens_.size() - 1)].kind;
  const bool header = first == TokenKind::If || first == TokenKind::Elif ||
                      first == TokenKind::Else || first == TokenKind::While ||
                      first == TokenKind::For;
  while (!endsStatement(tokens_[pos_].kind) || (tokens_[pos_].kind == TokenKind::Colon && !header &&
                                                tokens_[pos_ + 1].kind != TokenKind::Newline &&
                                                tokens_[pos_ + 1].kind != TokenKind::EndOfFile)) {
    ++pos_;
  }
  while (!stack_.empty()) {
    const uint16_t symbol = stack_.back();
    const TokenKind kind = tokens_[pos_].kind;
    if (symbol >= kEndMarkerBase) {
      stack_.pop_back();
      finish(symbol - kEndMarkerBase);
      continue;
    }
    if (symbol < kTerminalEnd) {
      if (symbol == static_cast<uint16_t>(kind)) {
        return;
      }
      stack_.pop_back();
      continue;
    }
    if (ll1::kTable[symbol - kTerminalEnd][static_cast<int>(kind)] >= 0) {
      return;
    }
    if (symbol == kStatementList || symbol == ll1::kStartSymbol) {
      // Never pop a statement list, nor the start symbol before its first expansion (an
      // error in the first statement, `2;`): popping that ended the parse with no tree and
      // the rest of the file unread. Skip what they cannot start with instead; both accept
      // EOF, so this stops there.
      ++pos_;
      statementStart_ = pos_;
      continue;
    }
    stack_.pop_back();
  }
}

bool Parser::topLevelBoundary() {
  closeStatement();
  if (reuseStatement()) {
    return true;
  }
  // Record the statement that starts here, if it can be reused at all: it starts with a real
  // token of its own (not a stray line end or an unexpected indent) from a parser that is not
  // recovering, and the name at its start was not taken as something else.
  const Token& first = tokens_[pos_];
  recording_ = pos_;
  recordedValues_ = values_.size();
  recordedDiagnostics_ = diagnostics_.size();
  disturbed_ = quiet_ || hookFiredAt_ == pos_ || first.synthetic() ||
               first.kind == TokenKind::Newline || first.kind == TokenKind::Indent ||
               first.kind == TokenKind::Dedent || first.kind == TokenKind::EndOfFile;
  return false;
}

void Parser::closeStatement() {
  if (recording_ == kNone) {
    return;
  }
  if (!disturbed_ && diagnostics_.size() == recordedDiagnostics_ && pos_ > recording_) {
    ReusableStatement r;
    r.tokenBegin = static_cast<uint32_t>(recording_);
    r.tokenEnd = static_cast<uint32_t>(pos_);
    r.valuesBegin = static_cast<uint32_t>(reusableValues_.size());
    for (size_t i = recordedValues_; i < values_.size(); ++i) {
      reusableValues_.push_back({values_[i].node, values_[i].token});
    }
    r.valuesEnd = static_cast<uint32_t>(reusableValues_.size());
    r.statementStart = static_cast<uint32_t>(statementStart_);
    r.lastHeader = static_cast<uint32_t>(lastHeader_);
    reusable_.push_back(r);
  }
  recording_ = kNone;
}

bool Parser::reuseStatement() {
  if (previous_ == nullptr || quiet_ || hookFiredAt_ == pos_) {
    return false;
  }
  const std::vector<ReusableStatement>& old = previous_->result.reusable;
  if (old.empty()) {
    return false;
  }
  const std::vector<Token>& oldTokens = previous_->result.tokens;
  const uint32_t here = tokens_[pos_].range.begin;
  // Before the edit a statement is where it was; after it, moved by what the edit added.
  const int64_t growth =
      static_cast<int64_t>(source_.size()) - static_cast<int64_t>(previous_->text.size());
  const int64_t shifts[] = {0, growth};
  for (size_t k = 0; k < (growth == 0 ? 1U : 2U); ++k) {
    const int64_t shift = shifts[k];
    const int64_t at = static_cast<int64_t>(here) - shift;
    if (at < 0) {
      continue;
    }
    const auto it = std::lower_bound(old.begin(), old.end(), at,
                                     [&](const ReusableStatement& r, int64_t offset) {
                                       return oldTokens[r.tokenBegin].range.begin < offset;
                                     });
    if (it != old.end() && oldTokens[it->tokenBegin].range.begin == at &&
        sameStatement(*it, shift)) {
      adoptStatement(*it, shift);
      return true;
    }
  }
  return false;
}

bool Parser::sameStatement(const ReusableStatement& old, int64_t shift) const {
  const std::vector<Token>& oldTokens = previous_->result.tokens;
  const size_t count = old.tokenEnd - old.tokenBegin;
  if (pos_ + count >= tokens_.size()) {
    return false;
  }
  // The bytes it spans, up to its lookahead, and every token with its lookahead's kind: the
  // parser's steps through it are then the same ones.
  const uint32_t from = oldTokens[old.tokenBegin].range.begin;
  const uint32_t to = oldTokens[old.tokenEnd].range.begin;
  if (to < from || static_cast<int64_t>(to) + shift > static_cast<int64_t>(source_.size()) ||
      to > previous_->text.size()) {
    return false;
  }
  if (previous_->text.substr(from, to - from) !=
      std::string_view(source_.text()).substr(static_cast<size_t>(from + shift), to - from)) {
    return false;
  }
  const auto moved = [shift](uint32_t offset) { return static_cast<int64_t>(offset) + shift; };
  for (size_t i = 0; i <= count; ++i) {
    const Token& a = oldTokens[old.tokenBegin + i];
    const Token& b = tokens_[pos_ + i];
    if (a.kind != b.kind || moved(a.range.begin) != b.range.begin) {
      return false;
    }
    if (i < count &&
        (a.flags != b.flags || a.command != b.command || moved(a.range.end) != b.range.end)) {
      return false;
    }
  }
  return true;
}

void Parser::adoptStatement(const ReusableStatement& old, int64_t shift) {
  const std::vector<ReusableValue>& oldValues = previous_->result.reusableValues;
  const int64_t tokenShift = static_cast<int64_t>(pos_) - old.tokenBegin;
  const auto movedToken = [tokenShift](uint32_t index) {
    return static_cast<uint32_t>(static_cast<int64_t>(index) + tokenShift);
  };
  ReusableStatement r;
  r.tokenBegin = static_cast<uint32_t>(pos_);
  r.tokenEnd = movedToken(old.tokenEnd);
  r.valuesBegin = static_cast<uint32_t>(reusableValues_.size());
  for (uint32_t i = old.valuesBegin; i < old.valuesEnd; ++i) {
    const ReusableValue& v = oldValues[i];
    ParseValue value{nullptr, 0};
    if (v.node != nullptr) {
      value.node = copyTree(v.node, shift);
      copied_.emplace_back(value.node, v.node);
    } else {
      value.token = movedToken(v.token);
    }
    values_.push_back(value);
    reusableValues_.push_back({value.node, value.token});
  }
  r.valuesEnd = static_cast<uint32_t>(reusableValues_.size());
  r.statementStart = movedToken(old.statementStart);
  // The parser's state after the statement, as parsing it would have left it.
  pos_ = r.tokenEnd;
  statementStart_ = r.statementStart;
  if (old.lastHeader >= old.tokenBegin) {
    lastHeader_ = movedToken(old.lastHeader);
  }
  r.lastHeader = static_cast<uint32_t>(lastHeader_);
  quiet_ = false; // its first token was real and matched
  reusable_.push_back(r);
  ++reused_;
}

Node* Parser::copyTree(const Node* root, int64_t shift) {
  // An explicit stack, as everywhere else: a statement may nest 100 000 levels deep.
  const std::string_view oldText = previous_->text;
  const std::string_view newText = source_.text();
  const auto copyOne = [&](const Node* from) {
    Node* to = tree_.newNode(from->kind, {static_cast<uint32_t>(from->range.begin + shift),
                                          static_cast<uint32_t>(from->range.end + shift)});
    to->op = from->op;
    to->flags = from->flags;
    to->command = from->command;
    // number and text share their bytes (ast.h): copy the one this kind of node holds.
    if (from->kind == NodeKind::Number || from->kind == NodeKind::Bool) {
      to->number = from->number;
    } else if ((from->kind == NodeKind::Name || from->kind == NodeKind::String) &&
               !from->text.empty()) {
      const char* data = from->text.data();
      if (data >= oldText.data() && data + from->text.size() <= oldText.data() + oldText.size()) {
        const auto offset = static_cast<size_t>(data - oldText.data() + shift);
        to->text = newText.substr(offset, from->text.size());
      } else {
        to->text = tree_.keep(std::string(from->text)); // a decoded string the old tree kept
      }
    }
    return to;
  };
  Node* result = copyOne(root);
  std::vector<std::pair<const Node*, Node*>> stack{{root, result}};
  while (!stack.empty()) {
    const auto [from, to] = stack.back();
    stack.pop_back();
    if (from->children.empty()) {
      continue;
    }
    to->children = tree_.newChildren(from->children.size());
    for (size_t i = 0; i < from->children.size(); ++i) {
      const Node* child = from->children[i];
      if (child == nullptr) {
        to->children[i] = nullptr;
        continue;
      }
      Node* copy = copyOne(child);
      to->children[i] = copy;
      stack.emplace_back(child, copy);
    }
  }
  return result;
}

} // namespace

ParseResult parse(const SourceText& source, const CommandTable& commands) {
  return parse(source, commands, nullptr);
}

ParseResult parse(const SourceText& source, const CommandTable& commands,
                  const PreviousParse* previous) {
  ParseResult result;
  LexResult lexed = lex(source, commands);
  result.tokens = std::move(lexed.tokens);
  result.diagnostics = std::move(lexed.diagnostics);
  Parser parser(source, commands, result.tokens, result.tree, result.diagnostics, result.reusable,
                result.reusableValues, previous);
  result.tree.setRoot(parser.run());
  result.omittedErrors = parser.omitted();
  result.reusedStatements = parser.reused();
  result.copied = parser.takeCopied();
  sortDiagnostics(result.diagnostics);
  return result;
}

} // namespace rcl
