#include "parser/ast.h"

#include <cstdlib>
#include <sstream>

namespace rcl {

std::string_view toString(NodeKind kind) {
  static constexpr std::string_view names[] = {
      "Program", "Block", "Assign", "Command", "Break",  "Continue", "Pass",
      "If",      "While", "For",    "Number",  "String", "Bool",     "Name",
      "Tuple",   "List",  "Unary",  "Binary",  "Index",  "Query",    "Error"};
  return names[static_cast<size_t>(kind)];
}

std::string_view toString(Op op) {
  static constexpr std::string_view names[] = {"",    "+",  "-",  "*", "/",  "%",  "==",
                                               "!=",  "<",  "<=", ">", ">=", "in", "not in",
                                               "and", "or", "-",  "+", "not"};
  return names[static_cast<size_t>(op)];
}

// A bump allocator: nodes and child arrays are carved from 256 KiB blocks and freed together.
// Freed blocks go back to a small per-thread pool: the language server re-parses on every
// keystroke, and fresh memory costs a page fault per 4 KiB (a third of the parse time of a
// 100k-line program when measured without the pool).
namespace {

constexpr size_t kBlockSize = 256 * 1024;
constexpr size_t kPooledBlocks = 128; // at most 32 MiB kept for reuse

using Block = std::unique_ptr<std::byte[]>;

/// The blocks kept for reuse on this thread. A tree may outlive the pool: one held by a
/// static object is destroyed after the thread's thread_locals, so the pool says when it is
/// gone and such a tree frees its blocks instead (found by ASan).
thread_local bool tPoolAlive = false; // trivially destructible: readable even at exit

struct BlockPool {
  std::vector<Block> blocks;
  BlockPool() { tPoolAlive = true; }
  ~BlockPool() { tPoolAlive = false; }
};

BlockPool* blockPool() {
  thread_local BlockPool pool;
  return tPoolAlive ? &pool : nullptr;
}

Block takeBlock() {
  BlockPool* pool = blockPool();
  if (pool == nullptr || pool->blocks.empty()) {
    return std::make_unique_for_overwrite<std::byte[]>(kBlockSize); // no zeroing
  }
  Block block = std::move(pool->blocks.back());
  pool->blocks.pop_back();
  return block;
}

} // namespace

struct SyntaxTree::Arena {
  std::vector<Block> blocks;
  std::vector<Block> oversized; // single requests larger than a block
  size_t used = kBlockSize;
  std::deque<std::string> strings;

  ~Arena() {
    BlockPool* pool = blockPool();
    for (Block& block : blocks) {
      if (pool != nullptr && pool->blocks.size() < kPooledBlocks) {
        pool->blocks.push_back(std::move(block));
      }
    }
  }

  void* allocate(size_t size, size_t align) {
    if (size > kBlockSize) {
      oversized.push_back(std::make_unique_for_overwrite<std::byte[]>(size));
      return oversized.back().get();
    }
    used = (used + align - 1) & ~(align - 1);
    if (used + size > kBlockSize) {
      blocks.push_back(takeBlock());
      used = 0;
    }
    void* p = blocks.back().get() + used;
    used += size;
    return p;
  }
};

SyntaxTree::SyntaxTree() : arena_(std::make_unique<Arena>()) {}
SyntaxTree::SyntaxTree(SyntaxTree&&) noexcept = default;
SyntaxTree& SyntaxTree::operator=(SyntaxTree&&) noexcept = default;
SyntaxTree::~SyntaxTree() = default;

Node* SyntaxTree::newNode(NodeKind kind, TextRange range) {
  ++nodeCount_;
  Node* node = new (arena_->allocate(sizeof(Node), alignof(Node))) Node();
  node->kind = kind;
  node->range = range;
  return node;
}

std::span<Node*> SyntaxTree::newChildren(size_t count) {
  if (count == 0) {
    return {};
  }
  auto** data = static_cast<Node**>(arena_->allocate(sizeof(Node*) * count, alignof(Node*)));
  return {data, count};
}

std::string_view SyntaxTree::keep(std::string text) {
  return arena_->strings.emplace_back(std::move(text));
}

std::string dumpTree(const Node* root, const SourceText& source) {
  std::ostringstream out;
  // Explicit stack: the tree of a hostile input can be 100 000 levels deep.
  std::vector<std::pair<const Node*, int>> stack{{root, 0}};
  while (!stack.empty()) {
    auto [node, depth] = stack.back();
    stack.pop_back();
    out << std::string(depth * 2, ' ');
    if (!node) {
      out << "<null>\n";
      continue;
    }
    const LineColumn at = source.lineColumn(node->range.begin);
    out << toString(node->kind);
    if (node->op != Op::None) {
      out << " " << toString(node->op);
    }
    switch (node->kind) {
    case NodeKind::Number:
      out << " " << node->number;
      break;
    case NodeKind::Bool:
      out << (node->number != 0 ? " True" : " False");
      break;
    case NodeKind::Name:
      out << " " << node->text;
      break;
    case NodeKind::String:
      out << " \"" << node->text << "\"";
      break;
    case NodeKind::Command:
    case NodeKind::Query:
      out << " #" << node->command;
      break;
    default:
      break;
    }
    if (node->hasError()) {
      out << " !error";
    }
    if (node->hasElse()) {
      out << " +else";
    }
    out << " @" << at.line << ":" << at.column << "\n";
    for (size_t i = node->children.size(); i-- > 0;) {
      stack.push_back({node->children[i], depth + 1});
    }
  }
  return out.str();
}

} // namespace rcl
