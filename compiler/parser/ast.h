#pragma once
// The RCL syntax tree. Every node keeps its source range; nodes live in an arena owned by the
// SyntaxTree, so building and dropping a tree of a 100k-line program is cheap.
//
// The tree is "lossless enough": punctuation is not kept, but every node's range covers exactly
// the text it came from, and a node built across a syntax or lexical error is flagged so later
// phases can skip it without reporting the same mistake twice (spec section 6, "Phases").

#include <cstdint>
#include <deque>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "source/source_text.h"

namespace rcl {

enum class NodeKind : uint8_t {
  // Statements
  Program,  // children: statements
  Block,    // children: statements
  Assign,   // children: [Name target, value]
  Command,  // command index; children: arguments
  Break,
  Continue,
  Pass,
  If,       // children: [cond, block]* then [else block] when hasElse
  While,    // children: [cond, block]
  For,      // children: [Name variable, iterable, block]
  // Expressions
  Number,   // number
  String,   // text (decoded)
  Bool,     // boolean
  Name,     // text
  Tuple,    // children: elements (two or more)
  List,     // children: elements
  Unary,    // op; children: [operand]
  Binary,   // op; children: [lhs, rhs] (arithmetic, comparison, and/or)
  Index,    // children: [base, index]
  Query,    // command index; children: arguments (get_objects, get_position, query_user)
  Error,    // something that could not be parsed; already reported
};

enum class Op : uint8_t {
  None,
  Add, Sub, Mul, Div, Mod,
  Eq, Ne, Lt, Le, Gt, Ge, In, NotIn,
  And, Or,
  Neg, Plus, Not,
};

std::string_view toString(NodeKind kind);
/// The operator as written in RCL: "+", "not in", "and".
std::string_view toString(Op op);

enum NodeFlags : uint8_t {
  /// The node holds a lexical or syntax error (already reported). Later phases skip it.
  NodeHasError = 1 << 0,
  /// An If whose last child is the else block.
  NodeHasElse = 1 << 1,
  /// The expression was written in parentheses: `forward(10, 5)` passes one tuple.
  NodeParenthesized = 1 << 2,
};

/// 48 bytes: a 100k-line program has about half a million of them, and they were the largest
/// part of `rclc check`'s memory at 56. `number` and `text` share their bytes because no node
/// has both: read `number` only on Number and Bool nodes, `text` only on Name and String nodes
/// (every other node reads as an empty text).
struct Node {
  NodeKind kind = NodeKind::Error;
  Op op = Op::None;
  uint8_t flags = 0;
  uint16_t command = 0; // Command / Query: index into the CommandTable
  TextRange range;
  union {
    std::string_view text{}; // Name: the identifier; String: the decoded value
    double number;           // Number; Bool: 0 or 1
  };
  std::span<Node*> children;

  bool hasError() const { return (flags & NodeHasError) != 0; }
  bool hasElse() const { return (flags & NodeHasElse) != 0; }
  bool isStatement() const { return kind <= NodeKind::For; }
  Node* child(size_t i) const { return i < children.size() ? children[i] : nullptr; }
};
static_assert(sizeof(Node) <= 48, "a Node grew: see the comment above it");

/// Owns the nodes of one parse. Move-only; node pointers stay valid while it lives.
class SyntaxTree {
public:
  SyntaxTree();
  SyntaxTree(SyntaxTree&&) noexcept;
  SyntaxTree& operator=(SyntaxTree&&) noexcept;
  ~SyntaxTree();

  const Node* root() const { return root_; }
  Node* root() { return root_; }
  void setRoot(Node* root) { root_ = root; }

  Node* newNode(NodeKind kind, TextRange range);
  std::span<Node*> newChildren(size_t count);
  /// Keeps a decoded string alive as long as the tree.
  std::string_view keep(std::string text);
  size_t nodeCount() const { return nodeCount_; }

private:
  struct Arena;
  std::unique_ptr<Arena> arena_;
  Node* root_ = nullptr;
  size_t nodeCount_ = 0;
};

/// What a tree walk does after visiting a node.
enum class Walk : uint8_t {
  Into, // go on into the node's children
  Over, // skip its children, go on with the next node
  Stop, // end the walk
};

/// Visits `root` and the nodes under it in source order: pre-order, children first to last
/// (null children are skipped). The stack is a vector, not the C++ stack: a hostile tree is
/// 100 000 levels deep. `visit(node, state)` returns a Walk, or nothing for Walk::Into. `state`
/// is what the parent's visit left in its own copy (the root gets `state`): what a node sets
/// there reaches its subtree only, e.g. a depth, "inside a loop" or the parent node.
template <class State, class Visit> void walkTree(const Node* root, State state, Visit&& visit) {
  std::vector<std::pair<const Node*, State>> stack;
  if (root != nullptr) {
    stack.emplace_back(root, std::move(state));
  }
  while (!stack.empty()) {
    auto [node, here] = std::move(stack.back());
    stack.pop_back();
    Walk next = Walk::Into;
    if constexpr (std::is_void_v<std::invoke_result_t<Visit&, const Node*, State&>>) {
      visit(node, here);
    } else {
      next = visit(node, here);
    }
    if (next == Walk::Stop) {
      return;
    }
    if (next == Walk::Over) {
      continue;
    }
    for (size_t i = node->children.size(); i-- > 0;) {
      if (const Node* child = node->children[i]) {
        stack.emplace_back(child, here);
      }
    }
  }
}

/// walkTree without state: `visit(node)` returns a Walk, or nothing for Walk::Into.
template <class Visit> void walkTree(const Node* root, Visit&& visit) {
  struct NoState {};
  walkTree(root, NoState{}, [&visit](const Node* node, NoState&) {
    if constexpr (std::is_void_v<std::invoke_result_t<Visit&, const Node*>>) {
      visit(node);
      return Walk::Into;
    } else {
      return visit(node);
    }
  });
}

/// An indented, one-node-per-line rendering for tests and `rclc parse --dump`.
std::string dumpTree(const Node* node, const SourceText& source);

} // namespace rcl
