#include "parser/tree_builder.h"

#include "diagnostics/codes.h"
#include "lexer/literals.h"
#include "parser/fix_edits.h"

#include <cstdint>
#include <optional>
#include <string_view>

namespace rcl {

namespace {

Op binaryOp(TokenKind kind) {
  switch (kind) {
  case TokenKind::Plus:
    return Op::Add;
  case TokenKind::Minus:
    return Op::Sub;
  case TokenKind::Star:
    return Op::Mul;
  case TokenKind::Slash:
    return Op::Div;
  case TokenKind::Percent:
    return Op::Mod;
  case TokenKind::EqualEqual:
    return Op::Eq;
  case TokenKind::NotEqual:
    return Op::Ne;
  case TokenKind::Less:
    return Op::Lt;
  case TokenKind::LessEqual:
    return Op::Le;
  case TokenKind::Greater:
    return Op::Gt;
  case TokenKind::GreaterEqual:
    return Op::Ge;
  case TokenKind::In:
    return Op::In;
  case TokenKind::And:
    return Op::And;
  case TokenKind::Or:
    return Op::Or;
  default:
    return Op::None;
  }
}

Op unaryOp(TokenKind kind) {
  switch (kind) {
  case TokenKind::Minus:
    return Op::Neg;
  case TokenKind::Plus:
    return Op::Plus;
  case TokenKind::Not:
    return Op::Not;
  default:
    return Op::None;
  }
}

/// The value of a number written as plain digits with at most one '.' and at most 15 digits
/// in all (nearly every number in a program), without std::from_chars: the digits as an
/// integer and the power of ten are both exact doubles, so their quotient is the correctly
/// rounded value, the same double numberValue() computes (Clinger's fast path). Anything else
/// (more digits, a malformed number) is numberValue()'s.
std::optional<double> plainNumberValue(std::string_view text) {
  if (text.empty() || text.size() > 16) {
    return std::nullopt;
  }
  static constexpr double kPowers[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  uint64_t digits = 0;
  int count = 0;
  int decimals = -1; // digits after the '.', or -1 without one
  for (const char c : text) {
    if (c >= '0' && c <= '9') {
      digits = digits * 10 + static_cast<uint64_t>(c - '0');
      ++count;
      decimals += decimals >= 0 ? 1 : 0;
    } else if (c == '.' && decimals < 0) {
      decimals = 0;
    } else {
      return std::nullopt;
    }
  }
  if (count == 0 || count > 15) {
    return std::nullopt;
  }
  const double value = static_cast<double>(digits);
  return decimals > 0 ? value / kPowers[decimals] : value;
}

/// The value of a string literal without a backslash: the text between its quotes, as a view
/// of the source (stringValue() would copy the same bytes into a string the tree keeps).
/// nullopt for anything stringValue() has more to do with: escapes, curly quotes.
std::optional<std::string_view> plainStringValue(std::string_view text) {
  if (text.empty() || (text[0] != '"' && text[0] != '\'')) {
    return std::nullopt;
  }
  const std::string_view body = text.substr(1);
  if (body.find('\\') != std::string_view::npos) {
    return std::nullopt;
  }
  return body.substr(0, body.find(text[0])); // an unterminated string runs to its end
}

} // namespace

TreeBuilder::TreeBuilder(const SourceText& source, const std::vector<Token>& tokens,
                         SyntaxTree& tree, std::vector<Diagnostic>& diagnostics)
    : source_(source), tokens_(tokens), tree_(tree), diagnostics_(diagnostics) {}

TextRange TreeBuilder::rangeOf(const ParseValue& value) const {
  return value.node ? value.node->range : tokens_[value.token].range;
}

bool TreeBuilder::carriesError(std::span<const ParseValue> values) const {
  for (const ParseValue& v : values) {
    if (v.node ? v.node->hasError() : tokens_[v.token].hasError()) {
      return true;
    }
  }
  return false;
}

Node* TreeBuilder::node(NodeKind kind, std::span<const ParseValue> values, uint32_t fallback) {
  TextRange range{fallback, fallback};
  if (!values.empty()) {
    range = {rangeOf(values.front()).begin, rangeOf(values.back()).end};
  }
  return tree_.newNode(kind, range);
}

Node* TreeBuilder::errorNode(uint32_t at) {
  Node* n = tree_.newNode(NodeKind::Error, {at, at});
  n->flags |= NodeHasError;
  return n;
}

void TreeBuilder::setChildren(Node* parent, std::span<Node* const> children) {
  parent->children = tree_.newChildren(children.size());
  std::copy(children.begin(), children.end(), parent->children.begin());
}

void TreeBuilder::setChildren(Node* parent, std::initializer_list<Node*> children) {
  setChildren(parent, std::span<Node* const>(children.begin(), children.size()));
}

Node* TreeBuilder::build(BuildAction action, std::span<const ParseValue> values, bool hadError,
                         uint32_t fallback) {
  // The hot path: an expression level that only passes its operand up (`x` is an expr, an
  // and_expr, a comparison, an arith, a term and a postfix at once).
  if (!hadError && values.size() == 1 && values.front().node &&
      (action == BuildAction::BoolChain || action == BuildAction::BinaryChain ||
       action == BuildAction::Compare || action == BuildAction::Postfix)) {
    return values.front().node;
  }
  // Leaves, the most frequent nodes after the operands passed up, are one token's node: they
  // need neither the span's nodes below nor the compound actions' switch.
  if (action == BuildAction::Number || action == BuildAction::String ||
      action == BuildAction::Bool || action == BuildAction::Name) {
    if (values.empty() || values.front().node) {
      return errorNode(fallback);
    }
    const Token& t = tokens_[values.front().token];
    const std::string_view text = source_.slice(t.range);
    Node* leaf = tree_.newNode(action == BuildAction::Number   ? NodeKind::Number
                               : action == BuildAction::String ? NodeKind::String
                               : action == BuildAction::Bool   ? NodeKind::Bool
                                                               : NodeKind::Name,
                               t.range);
    if (action == BuildAction::Number) {
      const std::optional<double> plain = plainNumberValue(text);
      leaf->number = plain ? *plain : numberValue(text);
    } else if (action == BuildAction::String) {
      const std::optional<std::string_view> plain = plainStringValue(text);
      leaf->text = plain ? *plain : tree_.keep(stringValue(text));
    } else if (action == BuildAction::Bool) {
      leaf->number = t.kind == TokenKind::True ? 1 : 0;
    } else {
      leaf->text = text;
    }
    if (hadError || carriesError(values)) {
      leaf->flags |= NodeHasError;
    }
    return leaf;
  }
  // Nodes of the span in order; most actions only need these. The buffer is reused: builders
  // never nest.
  std::vector<Node*>& nodes = scratch_;
  nodes.clear();
  for (const ParseValue& v : values) {
    if (v.node) {
      nodes.push_back(v.node);
    }
  }
  const uint32_t end = values.empty() ? fallback : rangeOf(values.back()).end;
  Node* out = nullptr;
  bool statementLevel = false; // compound nodes do not inherit their children's errors
  switch (action) {
  case BuildAction::None:
    return nodes.empty() ? errorNode(fallback) : nodes.front();
  case BuildAction::Program:
  case BuildAction::Block:
    out = node(action == BuildAction::Program ? NodeKind::Program : NodeKind::Block, values,
               fallback);
    setChildren(out, nodes);
    statementLevel = true;
    break;
  case BuildAction::UnexpectedIndent:
    return buildUnexpectedIndent(values, fallback);
  case BuildAction::Assign: {
    out = node(NodeKind::Assign, values, fallback);
    Node* target = errorNode(fallback);
    if (!values.empty() && !values.front().node) {
      const Token& t = tokens_[values.front().token];
      target = tree_.newNode(NodeKind::Name, t.range);
      target->text = source_.slice(t.range);
      if (t.hasError()) {
        target->flags |= NodeHasError;
      }
    }
    setChildren(out, {target, nodes.empty() ? errorNode(end) : nodes.front()});
    break;
  }
  case BuildAction::Break:
  case BuildAction::Continue:
  case BuildAction::Pass:
    out = node(action == BuildAction::Break      ? NodeKind::Break
               : action == BuildAction::Continue ? NodeKind::Continue
                                                 : NodeKind::Pass,
               values, fallback);
    break;
  case BuildAction::Command:
  case BuildAction::Query:
    out = node(action == BuildAction::Command ? NodeKind::Command : NodeKind::Query, values,
               fallback);
    if (!values.empty() && !values.front().node) {
      out->command = tokens_[values.front().token].command;
    }
    setChildren(out, nodes);
    break;
  case BuildAction::If:
    out = buildIf(values, fallback);
    statementLevel = true;
    break;
  case BuildAction::While:
    out = node(NodeKind::While, values, fallback);
    setChildren(out,
                {nodes.size() >= 1 && nodes[0]->kind != NodeKind::Block ? nodes[0] : errorNode(end),
                 !nodes.empty() && nodes.back()->kind == NodeKind::Block
                     ? nodes.back()
                     : tree_.newNode(NodeKind::Block, {end, end})});
    statementLevel = true;
    break;
  case BuildAction::For: {
    out = node(NodeKind::For, values, fallback);
    Node* variable = nullptr;
    for (const ParseValue& v : values) {
      if (!v.node && tokens_[v.token].kind == TokenKind::Identifier) {
        const Token& t = tokens_[v.token];
        variable = tree_.newNode(NodeKind::Name, t.range);
        variable->text = source_.slice(t.range);
        if (t.hasError()) {
          variable->flags |= NodeHasError;
          hadError = true;
        }
        break;
      }
    }
    Node* iterable = nullptr;
    Node* body = nullptr;
    for (Node* n : nodes) {
      if (n->kind == NodeKind::Block && n == nodes.back()) {
        body = n;
      } else if (!iterable) {
        iterable = n;
      }
    }
    setChildren(out,
                {variable ? variable : errorNode(fallback), iterable ? iterable : errorNode(end),
                 body ? body : tree_.newNode(NodeKind::Block, {end, end})});
    statementLevel = true;
    break;
  }
  case BuildAction::BoolChain:
  case BuildAction::BinaryChain:
  case BuildAction::Compare:
    out = buildChain(values, fallback);
    break;
  case BuildAction::Unary: {
    if (values.empty() || values.front().node) {
      return nodes.empty() ? errorNode(fallback) : nodes.front();
    }
    out = node(NodeKind::Unary, values, fallback);
    out->op = unaryOp(tokens_[values.front().token].kind);
    setChildren(out, {nodes.empty() ? errorNode(end) : nodes.front()});
    break;
  }
  case BuildAction::Postfix: {
    if (nodes.empty()) {
      return errorNode(fallback);
    }
    Node* base = nodes.front();
    size_t next = 1;
    for (const ParseValue& v : values) {
      if (!v.node && tokens_[v.token].kind == TokenKind::LBracket) {
        Node* index = next < nodes.size() ? nodes[next++] : errorNode(end);
        Node* n = tree_.newNode(NodeKind::Index, {base->range.begin, index->range.end});
        setChildren(n, {base, index});
        if (base->hasError() || index->hasError()) {
          n->flags |= NodeHasError;
        }
        base = n;
      }
    }
    base->range.end = std::max(base->range.end, end);
    out = base;
    break;
  }
  case BuildAction::Number:
  case BuildAction::String:
  case BuildAction::Bool:
  case BuildAction::Name:
    return errorNode(fallback); // not reached: the leaves are built above
  case BuildAction::Paren:
    out = buildParen(values, fallback);
    break;
  case BuildAction::List:
    out = node(NodeKind::List, values, fallback);
    setChildren(out, nodes);
    break;
  }
  if (hadError || (!statementLevel && carriesError(values))) {
    out->flags |= NodeHasError;
  }
  return out;
}

Node* TreeBuilder::assignments(std::span<const size_t> names, TextRange range) {
  std::vector<Node*> statements;
  for (const size_t i : names) {
    const Token& t = tokens_[i];
    Node* target = tree_.newNode(NodeKind::Name, t.range);
    target->text = source_.slice(t.range);
    Node* assign = tree_.newNode(NodeKind::Assign, range);
    setChildren(assign, {target, errorNode(range.end)});
    assign->flags |= NodeHasError;
    statements.push_back(assign);
  }
  Node* block = tree_.newNode(NodeKind::Block, range);
  setChildren(block, statements);
  return block;
}

Node* TreeBuilder::buildChain(std::span<const ParseValue> values, uint32_t fallback) {
  // operand (op operand)*, folded to the left; `not in` is two tokens.
  Node* result = nullptr;
  Op pending = Op::None;
  bool sawNot = false;
  for (const ParseValue& v : values) {
    if (v.node) {
      if (!result) {
        result = v.node;
        continue;
      }
      Node* n = tree_.newNode(NodeKind::Binary, {result->range.begin, v.node->range.end});
      n->op = pending == Op::None ? Op::Eq : pending;
      setChildren(n, {result, v.node});
      if (result->hasError() || v.node->hasError()) {
        n->flags |= NodeHasError;
      }
      result = n;
      pending = Op::None;
      continue;
    }
    const TokenKind kind = tokens_[v.token].kind;
    if (kind == TokenKind::Not) {
      sawNot = true;
    } else {
      pending = (sawNot && kind == TokenKind::In) ? Op::NotIn : binaryOp(kind);
      sawNot = false;
    }
  }
  if (!result) {
    return errorNode(fallback);
  }
  if (pending != Op::None || sawNot) {
    // An operator with nothing after it: recovery already reported it.
    const uint32_t end = rangeOf(values.back()).end;
    Node* n = tree_.newNode(NodeKind::Binary, {result->range.begin, end});
    n->op = sawNot ? Op::NotIn : pending;
    setChildren(n, {result, errorNode(end)});
    n->flags |= NodeHasError;
    result = n;
  }
  return result;
}

Node* TreeBuilder::buildIf(std::span<const ParseValue> values, uint32_t fallback) {
  Node* out = node(NodeKind::If, values, fallback);
  std::vector<Node*> children;
  // Walk: keyword, [condition], block; the else keyword has no condition.
  bool expectCondition = false;
  bool inElse = false;
  for (const ParseValue& v : values) {
    if (!v.node) {
      const TokenKind kind = tokens_[v.token].kind;
      if (kind == TokenKind::If || kind == TokenKind::Elif) {
        expectCondition = true;
        inElse = false;
      } else if (kind == TokenKind::Else) {
        expectCondition = false;
        inElse = true;
      }
      continue;
    }
    if (v.node->kind == NodeKind::Block) {
      if (expectCondition) {
        children.push_back(errorNode(v.node->range.begin)); // the condition was lost
        expectCondition = false;
      }
      if (inElse) {
        out->flags |= NodeHasElse;
      }
      children.push_back(v.node);
    } else if (expectCondition) {
      children.push_back(v.node);
      expectCondition = false;
    }
  }
  if (expectCondition) {
    children.push_back(errorNode(out->range.end));
  }
  // Keep the shape [cond, block]* [else]: a condition without its block gets an empty one.
  const size_t pairs = (children.size() - (out->hasElse() ? 1 : 0));
  if (pairs % 2 == 1) {
    children.insert(children.begin() + static_cast<long>(pairs),
                    tree_.newNode(NodeKind::Block, {out->range.end, out->range.end}));
  }
  if (children.empty()) {
    children = {errorNode(fallback), tree_.newNode(NodeKind::Block, {fallback, fallback})};
  }
  setChildren(out, children);
  return out;
}

Node* TreeBuilder::buildParen(std::span<const ParseValue> values, uint32_t fallback) {
  std::vector<Node*>& elements = scratch_;
  elements.clear();
  for (const ParseValue& v : values) {
    if (v.node) {
      elements.push_back(v.node);
    }
  }
  if (elements.size() == 1) {
    Node* inner = elements.front();
    inner->flags |= NodeParenthesized;
    return inner;
  }
  Node* out = node(elements.empty() ? NodeKind::Error : NodeKind::Tuple, values, fallback);
  setChildren(out, elements);
  if (elements.empty() || carriesError(values)) {
    out->flags |= NodeHasError;
  }
  return out;
}

Node* TreeBuilder::buildUnexpectedIndent(std::span<const ParseValue> values, uint32_t fallback) {
  // The statements are parsed and checked like any others; only the indent is wrong.
  Node* out = node(NodeKind::Block, values, fallback);
  std::vector<Node*>& nodes = scratch_;
  nodes.clear();
  for (const ParseValue& v : values) {
    if (v.node) {
      nodes.push_back(v.node);
    }
  }
  setChildren(out, nodes);
  if (!values.empty() && !values.front().node) {
    const uint32_t at = values.front().token;
    const Token& indent = tokens_[at];
    const uint32_t line0 = source_.lineOf(indent.range.end);
    // Any line that ends in ':' and is followed by an indented block is a broken header (spec
    // section 3: `def main():`, `try:`, a broken `if`): its one error is on that line, and this
    // is its body. A header whose error was reported on the line before (`while x <`) already
    // explains this block too.
    const bool brokenHeader = at >= 2 && tokens_[at - 1].kind == TokenKind::Newline &&
                              tokens_[at - 2].kind == TokenKind::Colon;
    if (!brokenHeader && lastErrorLine_ + 1 != static_cast<int64_t>(line0) &&
        lastErrorLine_ != static_cast<int64_t>(line0)) {
      Diagnostic d;
      d.phase = Phase::Syntactic;
      d.code = std::string(codes::UnexpectedIndent);
      d.range = indent.range.empty() ? TextRange{source_.lineStart(line0), indent.range.end}
                                     : indent.range;
      d.message = "unexpected indent: this line is indented more than the one before, but no "
                  "'if', 'elif', 'else', 'while' or 'for' opens a block here";
      d.hint = "remove the extra indentation so the line lines up with the statement above";
      // The fix takes the extra level off every line of the block, up to its last line.
      size_t last = values.size() - 1;
      if (!values[last].node && tokens_[values[last].token].kind == TokenKind::Dedent) {
        size_t k = values[last].token;
        while (k > at && tokens_[k].kind == TokenKind::Dedent) {
          --k;
        }
        if (at >= 1 && tokens_[k].kind == TokenKind::Newline &&
            tokens_[at - 1].kind == TokenKind::Newline && !indent.range.empty()) {
          const uint32_t before = source_.lineOf(tokens_[at - 1].range.begin);
          const uint32_t beforeStart = source_.lineStart(before);
          uint32_t p = beforeStart;
          while (p < source_.size() && (source_.text()[p] == ' ' || source_.text()[p] == '\t')) {
            ++p;
          }
          const std::string_view keep = source_.slice({beforeStart, p});
          const std::string_view whole = source_.slice(indent.range);
          if (whole.size() > keep.size() && whole.substr(0, keep.size()) == keep) {
            const uint32_t end = tokens_[k].synthetic() ? source_.size() : tokens_[k].range.end;
            d.fixes.push_back(dedentLines(source_, {indent.range.begin, end}, keep,
                                          whole.substr(keep.size()),
                                          "Remove the extra indentation"));
          }
        }
      }
      diagnostics_.push_back(std::move(d));
    }
  }
  return out;
}

} // namespace rcl
