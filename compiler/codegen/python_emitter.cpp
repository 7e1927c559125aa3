#include "codegen/python_emitter.h"

#include "codegen/python_literals.h"

#include <algorithm>
#include <cctype>
#include <array>
#include <cmath>
#include <initializer_list>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace rcl {

namespace {

// Thrown inside the emitter to give up at the first node it cannot emit; never escapes.
struct Refusal {
  CodegenError error;
};

[[noreturn]] void refuse(const Node* node, std::string message) {
  throw Refusal{{node ? node->range : TextRange{}, std::move(message)}};
}

constexpr std::string_view kVariablePrefix = "v_";
constexpr std::string_view kTemporaryPrefix = "_t";
constexpr int kIndentWidth = 4;

bool isIdentifier(std::string_view name) {
  if (name.empty()) {
    return false;
  }
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool letter = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
    if (!letter && !(i > 0 && c >= '0' && c <= '9')) {
      return false;
    }
  }
  return true;
}

// A command name becomes a method name: `robot.<name>`. A robot profile names commands, so keep
// out what Python would read as syntax (`robot.import()`) or as a special attribute
// (`robot.__class__`).
bool isSafeMethodName(std::string_view name) {
  static constexpr std::array<std::string_view, 35> kPythonKeywords = {
      "False", "None",     "True",  "and",    "as",   "assert", "async",  "await",    "break",
      "class", "continue", "def",   "del",    "elif", "else",   "except", "finally",  "for",
      "from",  "global",   "if",    "import", "in",   "is",     "lambda", "nonlocal", "not",
      "or",    "pass",     "raise", "return", "try",  "while",  "with",   "yield"};
  return isIdentifier(name) && name.front() != '_' &&
         std::find(kPythonKeywords.begin(), kPythonKeywords.end(), name) == kPythonKeywords.end();
}

bool isExpression(const Node* node) {
  return node != nullptr && !node->isStatement() && node->kind != NodeKind::Error;
}

// Leaves: evaluating them has no effect and cannot fail, so their place in the evaluation order
// does not matter and a split expression keeps them inline.
bool isLeaf(const Node* node) {
  switch (node->kind) {
  case NodeKind::Number:
  case NodeKind::String:
  case NodeKind::Bool:
  case NodeKind::Name:
    return true;
  default:
    return false;
  }
}

bool isShortCircuit(const Node* node) {
  return node->kind == NodeKind::Binary && (node->op == Op::And || node->op == Op::Or);
}

std::string_view binaryOperator(Op op) {
  switch (op) {
  case Op::Add:
    return "+";
  case Op::Sub:
    return "-";
  case Op::Mul:
    return "*";
  case Op::Div:
    return "/";
  case Op::Mod:
    return "%";
  case Op::Eq:
    return "==";
  case Op::Ne:
    return "!=";
  case Op::Lt:
    return "<";
  case Op::Le:
    return "<=";
  case Op::Gt:
    return ">";
  case Op::Ge:
    return ">=";
  case Op::In:
    return "in";
  case Op::NotIn:
    return "not in";
  case Op::And:
    return "and";
  case Op::Or:
    return "or";
  default:
    return {};
  }
}

std::string_view unaryOperator(Op op) {
  switch (op) {
  case Op::Neg:
    return "-";
  case Op::Plus:
    return "+";
  case Op::Not:
    return "not ";
  default:
    return {};
  }
}

// How much deeper in Python's nesting a child's text sits than its parent's: one bracket or
// call for an operand, two (`[int(`) for an index.
int childCost(const Node* parent, size_t child) {
  return parent->kind == NodeKind::Index && child == 1 ? 2 : 1;
}

std::string concat(std::initializer_list<std::string_view> pieces) {
  std::string out;
  for (std::string_view piece : pieces) {
    out += piece;
  }
  return out;
}

std::string join(const std::vector<std::string>& parts) {
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) {
      out += ", ";
    }
    out += parts[i];
  }
  return out;
}

/// How an expression is emitted, decided bottom-up before any text is written.
struct ExprPlan {
  int depth = 0;        // Python nesting depth of the expression's text
  bool split = false;   // its operands go to temporaries (or `and`/`or` becomes statements)
  bool prelude = false; // emitting it writes statements before the one that uses it
};

class Emitter {
public:
  explicit Emitter(const CommandTable& commands) : commands_(commands) {}

  /// The module of a segment whose steps may be bindings of known values.
  std::string moduleOfSteps(std::span<const SegmentStep> steps) {
    body_.clear();
    for (const SegmentStep& step : steps) {
      if (step.statement != nullptr) {
        emitStatement(step.statement, 1, 0, 0);
      } else {
        line(1, std::string(kVariablePrefix) + step.variable + " = " + step.pythonValue);
      }
    }
    if (body_.empty()) {
      line(1, "pass");
    }
    return "def run(robot):\n" + body_;
  }

  std::string module(std::span<const Node* const> statements) {
    body_.clear();
    for (const Node* statement : statements) {
      emitStatement(statement, 1, 0, 0);
    }
    if (body_.empty()) {
      line(1, "pass");
    }
    return "def run(robot):\n" + body_;
  }

  /// Checks the whole tree (without recursion: a hostile tree is 100 000 levels deep) so
  /// emission never meets an error node or a malformed one halfway through.
  void validate(const Node* root, bool segment) const {
    struct Item {
      const Node* node;
      const Node* parent;
      bool statement;
    };
    std::vector<Item> stack{{root, nullptr, true}};
    while (!stack.empty()) {
      const Item item = stack.back();
      stack.pop_back();
      const Node* node = item.node;
      if (node == nullptr) {
        refuse(item.parent, "the syntax tree is incomplete here");
      }
      if (node->kind == NodeKind::Error || node->hasError()) {
        refuse(node, "the program has errors here; fix them before generating Python");
      }
      const size_t count = node->children.size();
      std::vector<bool> childIsStatement(count, false);
      if (item.statement) {
        checkStatementShape(node, item.parent, segment, childIsStatement);
      } else {
        checkExpressionShape(node);
      }
      for (size_t i = count; i-- > 0;) {
        stack.push_back({node->children[i], node, childIsStatement[i]});
      }
    }
  }

  void emitStatement(const Node* statement, int indent, int blockDepth, int loopDepth) {
    switch (statement->kind) {
    case NodeKind::Program:
    case NodeKind::Block:
      for (const Node* child : statement->children) {
        emitStatement(child, indent, blockDepth, loopDepth);
      }
      return;
    case NodeKind::Assign: {
      const std::string value =
          standalone(statement->child(1), emitExpression(statement->child(1), "", indent));
      line(indent, variable(statement->child(0)) + " = " + value);
      return;
    }
    case NodeKind::Command:
      emitCommand(statement, indent);
      return;
    case NodeKind::Break:
    case NodeKind::Continue:
      if (loopDepth == 0) {
        refuse(statement, std::string(statement->kind == NodeKind::Break ? "break" : "continue") +
                              " outside a loop");
      }
      line(indent, statement->kind == NodeKind::Break ? "break" : "continue");
      return;
    case NodeKind::Pass:
      line(indent, "pass");
      return;
    case NodeKind::If:
      emitIf(statement, indent, blockDepth, loopDepth);
      return;
    case NodeKind::While:
      emitWhile(statement, indent, blockDepth, loopDepth);
      return;
    case NodeKind::For: {
      const std::string iterable =
          standalone(statement->child(1), emitExpression(statement->child(1), "", indent));
      line(indent, "for " + variable(statement->child(0)) + " in " + iterable + ":");
      emitBody(statement, statement->child(2), indent, blockDepth, loopDepth + 1);
      return;
    }
    default:
      refuse(statement, "not a statement");
    }
  }

private:
  // --- validation ----------------------------------------------------------------------------

  void checkStatementShape(const Node* node, const Node* parent, bool segment,
                           std::vector<bool>& childIsStatement) const {
    const size_t count = node->children.size();
    if (segment && node->kind != NodeKind::Assign && node->kind != NodeKind::Command &&
        node->kind != NodeKind::Pass) {
      refuse(node, "a verified segment holds only assignments, commands and pass, not " +
                       std::string(toString(node->kind)));
    }
    switch (node->kind) {
    case NodeKind::Program:
      if (parent != nullptr) {
        refuse(node, "a program inside a program");
      }
      std::fill(childIsStatement.begin(), childIsStatement.end(), true);
      return;
    case NodeKind::Block:
      // A block where a statement belongs is the parser's "unexpected indent".
      if (parent == nullptr || (parent->kind != NodeKind::If && parent->kind != NodeKind::While &&
                                parent->kind != NodeKind::For)) {
        refuse(node, "an indented block where a statement belongs");
      }
      std::fill(childIsStatement.begin(), childIsStatement.end(), true);
      return;
    case NodeKind::Assign:
      expectName(node, node->child(0));
      expectExpression(node, node->child(1));
      if (count != 2) {
        refuse(node, "malformed assignment");
      }
      return;
    case NodeKind::Command: {
      const CommandInfo& info = commandInfo(node, false);
      const size_t arity = info.args.size();
      if (count != arity && !(info.shape == CommandShape::Pose && count == 1)) {
        refuse(node, info.name + " takes " + std::to_string(arity) + " arguments, got " +
                         std::to_string(count));
      }
      for (const Node* child : node->children) {
        expectExpression(node, child);
      }
      return;
    }
    case NodeKind::Break:
    case NodeKind::Continue:
    case NodeKind::Pass:
      if (count != 0) {
        refuse(node, "malformed statement");
      }
      return;
    case NodeKind::If:
      if (count < 2 || (count % 2 == 1) != node->hasElse()) {
        refuse(node, "malformed if statement");
      }
      for (size_t i = 0; i < count; ++i) {
        const bool block = i % 2 == 1 || i + 1 == count;
        if (block) {
          expectBlock(node, node->child(i));
          childIsStatement[i] = true;
        } else {
          expectExpression(node, node->child(i));
        }
      }
      return;
    case NodeKind::While:
      if (count != 2) {
        refuse(node, "malformed while loop");
      }
      expectExpression(node, node->child(0));
      expectBlock(node, node->child(1));
      childIsStatement[1] = true;
      return;
    case NodeKind::For:
      if (count != 3) {
        refuse(node, "malformed for loop");
      }
      expectName(node, node->child(0));
      expectExpression(node, node->child(1));
      expectBlock(node, node->child(2));
      childIsStatement[2] = true;
      return;
    default:
      refuse(node, "an expression where a statement belongs");
    }
  }

  void checkExpressionShape(const Node* node) const {
    const size_t count = node->children.size();
    bool ok = true;
    switch (node->kind) {
    case NodeKind::Number:
      if (pythonFloatLiteral(node->number).empty()) {
        refuse(node, "a number Python cannot spell");
      }
      ok = count == 0;
      break;
    case NodeKind::String:
    case NodeKind::Bool:
      ok = count == 0;
      break;
    case NodeKind::Name:
      ok = count == 0 && isIdentifier(node->text);
      break;
    case NodeKind::Tuple:
    case NodeKind::List:
      break;
    case NodeKind::Unary:
      ok = count == 1 && !unaryOperator(node->op).empty();
      break;
    case NodeKind::Binary:
      ok = count == 2 && !binaryOperator(node->op).empty();
      break;
    case NodeKind::Index:
      ok = count == 2;
      break;
    case NodeKind::Query: {
      const CommandInfo& info = commandInfo(node, true);
      ok = count == info.args.size();
      break;
    }
    default:
      ok = false;
    }
    if (!ok) {
      refuse(node, "malformed " + std::string(toString(node->kind)) + " expression");
    }
    for (const Node* child : node->children) {
      expectExpression(node, child);
    }
  }

  const CommandInfo& commandInfo(const Node* node, bool query) const {
    if (node->command >= commands_.all().size()) {
      refuse(node, "unknown command");
    }
    const CommandInfo& info = commands_.at(node->command);
    if (info.isQuery != query) {
      refuse(node, info.name + (query ? " is not a perception call" : " is not a command"));
    }
    if (!isSafeMethodName(info.name)) {
      refuse(node, "the command name '" + info.name + "' cannot be a Python method name");
    }
    return info;
  }

  static void expectExpression(const Node* parent, const Node* child) {
    if (child == nullptr) {
      refuse(parent, "the syntax tree is incomplete here");
    }
    if (!isExpression(child) && !child->hasError()) {
      refuse(child, "a statement where an expression belongs");
    }
  }
  static void expectName(const Node* parent, const Node* child) {
    if (child == nullptr || child->kind != NodeKind::Name) {
      refuse(child ? child : parent, "a variable name is expected here");
    }
  }
  static void expectBlock(const Node* parent, const Node* child) {
    if (child == nullptr || child->kind != NodeKind::Block) {
      refuse(child ? child : parent, "a block is expected here");
    }
  }

  // --- statements ----------------------------------------------------------------------------

  void line(int indent, std::string_view text) {
    body_.append(static_cast<size_t>(indent) * kIndentWidth, ' ');
    body_ += text;
    body_ += '\n';
  }

  /// A statement that runs only when the temporary `guard` is truthy ("" is no guard).
  /// Consecutive lines under the same guard share one `if`: no line of a group assigns its
  /// guard except the last (emitExpression's and/or).
  void guardedLine(int indent, const std::string& guard, std::string_view text) {
    if (guard.empty()) {
      line(indent, text);
      return;
    }
    if (guard != lastGuard_ || indent != lastGuardIndent_ || body_.size() != lastGuardEnd_) {
      line(indent, "if " + guard + ":");
    }
    line(indent + 1, text);
    lastGuard_ = guard;
    lastGuardIndent_ = indent;
    lastGuardEnd_ = body_.size();
  }

  std::string newTemporary() { return std::string(kTemporaryPrefix) + std::to_string(++temps_); }

  static std::string variable(const Node* name) {
    return std::string(kVariablePrefix) + std::string(name->text);
  }

  void emitBody(const Node* owner, const Node* block, int indent, int blockDepth, int loopDepth) {
    if (blockDepth + 1 > kMaxBlockDepth) {
      refuse(owner, "blocks nested deeper than " + std::to_string(kMaxBlockDepth) +
                        " levels cannot be compiled to Python");
    }
    if (loopDepth > kMaxLoopDepth) {
      refuse(owner, "loops nested deeper than " + std::to_string(kMaxLoopDepth) +
                        " levels cannot be compiled to Python");
    }
    if (block->children.empty()) {
      // Only the parser's recovery makes one ("a block with no indented body"), and it may not
      // flag the statement: refuse rather than emit `pass` for a block the program lacks.
      refuse(owner, "a block with no statements");
    }
    for (const Node* child : block->children) {
      emitStatement(child, indent + 1, blockDepth + 1, loopDepth);
    }
  }

  /// Emits `operands` left to right and gives their texts. An operand that is not a leaf is
  /// kept in a temporary when a later one writes statements first, so the order stays.
  std::vector<std::string> emitOperands(std::span<Node* const> operands, int indent) {
    std::vector<bool> laterPrelude(operands.size(), false);
    bool seen = false;
    for (size_t i = operands.size(); i-- > 0;) {
      laterPrelude[i] = seen;
      seen = seen || plan(operands[i]).prelude;
    }
    std::vector<std::string> texts;
    for (size_t i = 0; i < operands.size(); ++i) {
      std::string text = standalone(operands[i], emitExpression(operands[i], "", indent));
      if (laterPrelude[i] && !isLeaf(operands[i])) {
        const std::string temp = newTemporary();
        line(indent, concat({temp, " = ", text}));
        text = temp;
      }
      texts.push_back(std::move(text));
    }
    return texts;
  }

  void emitCommand(const Node* statement, int indent) {
    const CommandInfo& info = commands_.at(statement->command);
    std::span<Node* const> args = statement->children;
    std::vector<std::string> texts;
    if (info.shape == CommandShape::Pose && args.size() == 1) {
      const Node* pose = args.front();
      if (pose->kind == NodeKind::Tuple && pose->children.size() == info.args.size()) {
        texts = emitOperands(pose->children, indent); // goto (1, 2, 90);
      } else {
        // One value holding the pose: evaluated once, then taken apart.
        std::string value = standalone(pose, emitExpression(pose, "", indent));
        if (pose->kind != NodeKind::Name) {
          const std::string temp = newTemporary();
          line(indent, temp + " = " + value);
          value = temp;
        }
        for (size_t i = 0; i < info.args.size(); ++i) {
          texts.push_back(value + "[" + std::to_string(i) + "]");
        }
      }
    } else {
      texts = emitOperands(args, indent);
    }
    line(indent, "robot." + info.name + "(" + join(texts) + ")");
  }

  void emitIf(const Node* statement, int indent, int blockDepth, int loopDepth) {
    const size_t count = statement->children.size();
    const bool hasElse = statement->hasElse();
    const size_t arms = (count - (hasElse ? 1 : 0)) / 2;
    bool laterConditionSplit = false;
    for (size_t arm = 1; arm < arms; ++arm) {
      laterConditionSplit = laterConditionSplit || plan(statement->child(2 * arm)).prelude;
    }
    if (!laterConditionSplit && arms <= kMaxElifArms) {
      for (size_t arm = 0; arm < arms; ++arm) {
        const Node* test = statement->child(2 * arm);
        const std::string condition = standalone(test, emitExpression(test, "", indent));
        line(indent, (arm == 0 ? "if " : "elif ") + condition + ":");
        emitBody(statement, statement->child(2 * arm + 1), indent, blockDepth, loopDepth);
      }
      if (hasElse) {
        line(indent, "else:");
        emitBody(statement, statement->children.back(), indent, blockDepth, loopDepth);
      }
      return;
    }
    // An elif condition that needs statements of its own cannot sit in an `elif` header, and
    // nesting `else: if` per arm would exhaust Python's indentation; a chain longer than
    // kMaxElifArms would exhaust CPython's compiler recursion. A flat chain instead, where
    // `untaken` is a temporary that is truthy while no arm has been taken.
    std::string untaken;
    for (size_t arm = 0; arm < arms; ++arm) {
      const Node* test = statement->child(2 * arm);
      std::string condition = emitExpression(test, untaken, indent);
      if (untaken.empty()) {
        condition = standalone(test, std::move(condition));
      }
      const std::string taken =
          untaken.empty() ? condition : concat({"(", untaken, " and ", condition, ")"});
      const bool last = arm + 1 == arms && !hasElse;
      if (last) {
        line(indent, "if " + taken + ":");
        emitBody(statement, statement->child(2 * arm + 1), indent, blockDepth, loopDepth);
        continue;
      }
      const std::string flag = newTemporary();
      line(indent, concat({flag, " = ", taken}));
      line(indent, "if " + flag + ":");
      emitBody(statement, statement->child(2 * arm + 1), indent, blockDepth, loopDepth);
      const std::string next = newTemporary();
      line(indent, untaken.empty() ? concat({next, " = (not ", flag, ")"})
                                   : concat({next, " = (", untaken, " and (not ", flag, "))"}));
      untaken = next;
    }
    if (hasElse) {
      line(indent, "if " + untaken + ":");
      emitBody(statement, statement->children.back(), indent, blockDepth, loopDepth);
    }
  }

  void emitWhile(const Node* statement, int indent, int blockDepth, int loopDepth) {
    const Node* condition = statement->child(0);
    if (!plan(condition).prelude) {
      line(indent, "while " + standalone(condition, emitExpression(condition, "", indent)) + ":");
      emitBody(statement, statement->child(1), indent, blockDepth, loopDepth + 1);
      return;
    }
    // The condition's statements must run before every test, `continue` included.
    line(indent, "while True:");
    const std::string test = emitExpression(condition, "", indent + 1);
    line(indent + 1, "if (not " + test + "):");
    line(indent + 2, "break");
    emitBody(statement, statement->child(1), indent, blockDepth, loopDepth + 1);
  }

  // --- expressions ---------------------------------------------------------------------------

  /// One expression being emitted by emitExpression.
  struct Frame {
    Frame(const Node* n, std::string g) : node(n), guard(std::move(g)) {}
    const Node* node;
    std::string guard; // the temporary its statements run under ("" none)
    size_t next = 0;   // the operand to emit next
    std::vector<std::string> parts;
    std::string result;     // and/or: the temporary holding the value
    std::string rightGuard; // and/or: the guard of the right operand's statements
  };

  /// Plans `root` and its subtree bottom-up (iteratively); gives the root's plan.
  const ExprPlan& plan(const Node* root) {
    if (auto it = plans_.find(root); it != plans_.end()) {
      return it->second;
    }
    std::vector<std::pair<const Node*, bool>> stack{{root, false}};
    while (!stack.empty()) {
      auto [node, childrenDone] = stack.back();
      stack.pop_back();
      if (!childrenDone) {
        stack.push_back({node, true});
        for (const Node* child : node->children) {
          if (!plans_.count(child)) {
            stack.push_back({child, false});
          }
        }
        continue;
      }
      ExprPlan p;
      const size_t count = node->children.size();
      int inlineDepth = node->kind == NodeKind::Query ? 1 : 0; // the call's parentheses
      // An operand's statements would run before the operands to its left are evaluated:
      // harmless when those are leaves, otherwise they go to temporaries first (a split). The
      // right operand of `and` / `or` may not run at all, so its statements need a guard.
      bool reordered = false;
      bool impureBefore = false;
      bool anyPrelude = false;
      for (size_t i = 0; i < count; ++i) {
        const ExprPlan& c = plans_.at(node->children[i]);
        inlineDepth = std::max(inlineDepth, c.depth + childCost(node, i));
        reordered = reordered || (c.prelude && (impureBefore || (i == 1 && isShortCircuit(node))));
        impureBefore = impureBefore || !isLeaf(node->children[i]);
        anyPrelude = anyPrelude || c.prelude;
      }
      p.split = inlineDepth > kMaxInlineDepth || reordered;
      if (!p.split) {
        p.depth = inlineDepth;
        p.prelude = anyPrelude;
      } else {
        p.prelude = true;
        p.depth = node->kind == NodeKind::Query ? 1 : 0;
        if (!isShortCircuit(node)) {
          for (size_t i = 0; i < count; ++i) {
            p.depth = std::max(p.depth, childCost(node, i)); // operands become names
          }
        }
      }
      plans_.emplace(node, p);
    }
    return plans_.at(root);
  }

  /// The text of an expression with no statements of its own (its depth is bounded, so this
  /// recursion is too).
  std::string inlineText(const Node* node) {
    std::vector<std::string> parts;
    parts.reserve(node->children.size());
    for (const Node* child : node->children) {
      parts.push_back(inlineText(child));
    }
    return combine(node, parts);
  }

  std::string combine(const Node* node, std::vector<std::string>& parts) const {
    switch (node->kind) {
    case NodeKind::Number:
      return pythonFloatLiteral(node->number);
    case NodeKind::String:
      return pythonStringLiteral(node->text);
    case NodeKind::Bool:
      return node->number != 0 ? "True" : "False";
    case NodeKind::Name:
      return variable(node);
    case NodeKind::Tuple:
      return "(" + join(parts) + (parts.size() == 1 ? ",)" : ")");
    case NodeKind::List:
      return "[" + join(parts) + "]";
    case NodeKind::Unary:
      return "(" + std::string(unaryOperator(node->op)) + parts[0] + ")";
    case NodeKind::Binary:
      return "(" + parts[0] + " " + std::string(binaryOperator(node->op)) + " " + parts[1] + ")";
    case NodeKind::Index: {
      // A whole constant index needs no conversion: `a[0]`, not `a[int(0.0)]`.
      const Node* index = node->children[1];
      if (index->kind == NodeKind::Number && index->number == std::floor(index->number) &&
          std::fabs(index->number) < 1e15) {
        return parts[0] + "[" + std::to_string(static_cast<long long>(index->number)) + "]";
      }
      return parts[0] + "[int(" + standalone(index, parts[1]) + ")]";
    }
    case NodeKind::Query:
      return "robot." + commands_.at(node->command).name + "(" + join(parts) + ")";
    default:
      refuse(node, "not an expression");
    }
  }

  /// `text` for a place where it stands alone (a statement's expression, an argument, the
  /// right of `=`): the outermost parentheses of an operator expression are dropped there.
  std::string standalone(const Node* node, std::string text) const {
    const bool wrapped = (node->kind == NodeKind::Binary || node->kind == NodeKind::Unary) &&
                         !(isShortCircuit(node) && plans_.at(node).split);
    if (wrapped && text.size() >= 2 && text.front() == '(' && text.back() == ')') {
      return text.substr(1, text.size() - 2);
    }
    return text;
  }

  /// Emits `root` for a statement at `indent`: writes the statements a split expression needs
  /// (each under `guard` when that is set) and gives the text of its value. Iterative, with an
  /// explicit stack, since a split expression can be arbitrarily deep.
  std::string emitExpression(const Node* root, const std::string& guard, int indent) {
    if (!plan(root).prelude) {
      return inlineText(root);
    }
    std::vector<Frame> stack;
    stack.emplace_back(root, guard);
    std::string value;
    while (true) {
      Frame& frame = stack.back();
      const ExprPlan& p = plans_.at(frame.node);
      std::string text;
      if (!p.prelude) {
        text = inlineText(frame.node);
      } else if (frame.next < frame.node->children.size()) {
        const bool right = isShortCircuit(frame.node) && p.split && frame.next == 1;
        Frame child(frame.node->children[frame.next], right ? frame.rightGuard : frame.guard);
        ++frame.next;
        stack.push_back(std::move(child)); // `frame` is invalid from here
        continue;
      } else if (isShortCircuit(frame.node) && p.split) {
        text = frame.result;
      } else {
        text = combine(frame.node, frame.parts);
      }
      stack.pop_back();
      if (stack.empty()) {
        value = std::move(text);
        break;
      }
      deliver(stack.back(), std::move(text), indent);
    }
    return value;
  }

  /// Hands an operand's text to the expression that uses it.
  void deliver(Frame& parent, std::string text, int indent) {
    const ExprPlan& p = plans_.at(parent.node);
    const size_t index = parent.next - 1;
    const Node* operand = parent.node->children[index];
    if (!p.split) {
      parent.parts.push_back(std::move(text)); // statements before it reorder nothing
      return;
    }
    if (isShortCircuit(parent.node)) {
      if (index == 0) {
        // `a and b`: the value is a; if a is truthy, it is b (`or`: if a is falsy).
        parent.result = newTemporary();
        guardedLine(indent, parent.guard,
                    parent.result + " = " + standalone(operand, std::move(text)));
        const std::string test =
            parent.node->op == Op::And ? parent.result : "(not " + parent.result + ")";
        if (parent.guard.empty() && parent.node->op == Op::And) {
          parent.rightGuard = parent.result; // reassigned only by the last guarded line
        } else {
          parent.rightGuard = newTemporary();
          line(indent,
               parent.rightGuard + " = " +
                   (parent.guard.empty() ? test : "(" + parent.guard + " and " + test + ")"));
        }
      } else {
        guardedLine(indent, parent.rightGuard,
                    parent.result + " = " + standalone(operand, std::move(text)));
      }
      return;
    }
    if (isLeaf(operand)) {
      parent.parts.push_back(std::move(text));
      return;
    }
    const std::string temp = newTemporary();
    guardedLine(indent, parent.guard, temp + " = " + standalone(operand, std::move(text)));
    parent.parts.push_back(temp);
  }

  const CommandTable& commands_;
  std::string body_;
  int temps_ = 0;
  std::string lastGuard_; // the guard of the last guarded line, to group the next ones
  int lastGuardIndent_ = 0;
  size_t lastGuardEnd_ = 0;
  std::unordered_map<const Node*, ExprPlan> plans_;
};

CodegenResult run(std::span<const Node* const> statements, const CommandTable& commands,
                  bool segment) {
  CodegenResult result;
  try {
    Emitter emitter(commands);
    for (const Node* statement : statements) {
      emitter.validate(statement, segment);
    }
    result.python = emitter.module(statements);
  } catch (const Refusal& refusal) {
    result.python.clear();
    result.error = refusal.error;
  }
  return result;
}

} // namespace

CodegenResult emitPython(const Node* program, const SourceText& source,
                         const CommandTable& commands) {
  if (program == nullptr || program->kind != NodeKind::Program) {
    CodegenResult result;
    result.error = CodegenError{program ? program->range : TextRange{}, "not a program"};
    return result;
  }
  (void)source; // ranges in errors are byte offsets into it; the caller renders them
  const Node* const root[] = {program};
  return run(root, commands, false);
}

namespace {

/// A literal python_literals.h can make, or a list/tuple display of them: printable ASCII,
/// strings closed, no names or calls outside strings. Bindings come from the verifier, but a
/// module must never hold code, so this is checked rather than trusted.
bool isLiteralText(std::string_view text) {
  bool inString = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c < 0x20 || c > 0x7e) {
      return false;
    }
    if (inString) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        inString = false;
      }
      continue;
    }
    if (c == '"') {
      inString = true;
    } else if (std::isalpha(static_cast<unsigned char>(c))) {
      // Only the words of float literals and booleans: e (exponent), True, False.
      size_t end = i;
      while (end < text.size() && std::isalpha(static_cast<unsigned char>(text[end]))) {
        ++end;
      }
      const std::string_view word = text.substr(i, end - i);
      if (word != "e" && word != "True" && word != "False") {
        return false;
      }
      i = end - 1;
    } else if (std::string_view("0123456789.+-()[], ").find(c) == std::string_view::npos) {
      return false;
    }
  }
  return !inString && !text.empty();
}

} // namespace

CodegenResult emitPythonSteps(std::span<const SegmentStep> steps, const SourceText& source,
                              const CommandTable& commands) {
  (void)source;
  CodegenResult result;
  try {
    Emitter emitter(commands);
    for (const SegmentStep& step : steps) {
      if (step.statement != nullptr) {
        emitter.validate(step.statement, true);
      } else if (!isIdentifier(step.variable) || !isLiteralText(step.pythonValue)) {
        result.error = CodegenError{{}, "a binding is not a name and a literal"};
        return result;
      }
    }
    result.python = emitter.moduleOfSteps(steps);
  } catch (const Refusal& refusal) {
    result.python.clear();
    result.error = refusal.error;
  }
  return result;
}

CodegenResult emitPythonSegment(std::span<const Node* const> statements, const SourceText& source,
                                const CommandTable& commands) {
  (void)source;
  return run(statements, commands, true);
}

} // namespace rcl
