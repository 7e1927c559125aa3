#pragma once
// The control-flow graph of an RCL program: what the semantic analysis runs its dataflow on and
// what the runtime verifier walks (Algorithm 1 of the VeBot paper).
//
// Nodes:
//   Entry, Exit  one each.
//   Block        a basic block: simple statements (Assign, Command, Pass) run in order.
//   Branch       the condition of an if/elif or a while: edges True and False.
//   ForHead      one iteration step of `for v in e`: edge True enters the body with the next
//                element in v, edge False leaves when the list is exhausted. The iterable is
//                evaluated once, in the block before the head (an instruction of kind ForInit).
// Edges are labelled Next, True, False or Back (to a loop head). Statements after a break,
// continue or an endless loop sit in blocks with no predecessor: unreachable.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "parser/ast.h"
#include "source/source_text.h"

namespace rcl {

enum class CfgNodeKind : uint8_t { Entry, Exit, Block, Branch, ForHead };
enum class EdgeLabel : uint8_t { Next, True, False, Back };

std::string_view toString(CfgNodeKind kind);
std::string_view toString(EdgeLabel label);

struct CfgEdge {
  uint32_t target;
  EdgeLabel label;
};

/// One thing a Block does. `statement` is the Assign/Command/Pass node, or for ForInit the For
/// node (whose iterable the instruction evaluates).
struct Instruction {
  enum Kind : uint8_t { Statement, ForInit } kind = Statement;
  const Node* node = nullptr;

  TextRange range() const;
};

struct CfgNode {
  uint32_t id = 0;
  CfgNodeKind kind = CfgNodeKind::Block;
  std::vector<Instruction> instructions; // Block only
  /// Branch: the If/While node and its condition; ForHead: the For node (condition = null).
  const Node* statement = nullptr;
  const Node* condition = nullptr;
  std::vector<CfgEdge> successors;
  std::vector<uint32_t> predecessors;
  /// The source text the node stands for: its instructions, or its condition or header.
  TextRange range;
};

class ControlFlowGraph {
public:
  /// Builds the graph of a program (the Program node). Statements flagged with errors are kept
  /// as instructions; later phases decide what to do with them.
  static ControlFlowGraph build(const Node* program);

  uint32_t entry() const { return 0; }
  uint32_t exit() const { return 1; }
  const std::vector<CfgNode>& nodes() const { return nodes_; }
  const CfgNode& node(uint32_t id) const { return nodes_[id]; }

  // --- the API the runtime verifier walks with --------------------------------------------
  /// The instruction at `index` in node `id`, or nullptr past the end (Algorithm 1 line 3).
  const Instruction* instructionAt(uint32_t id, size_t index) const;
  std::span<const CfgEdge> successors(uint32_t id) const { return nodes_[id].successors; }
  /// The successor along `label` (Next for a Block, True/False for a branch), or exit().
  uint32_t successor(uint32_t id, EdgeLabel label) const;
  /// The variables a Branch condition or a ForHead's list reads: what must be known before
  /// the verifier can choose the next node (Algorithm 1 line 16).
  std::vector<std::string_view> dependsOn(uint32_t id) const;
  /// Nodes no path from the entry reaches.
  std::vector<bool> reachable() const;

private:
  std::vector<CfgNode> nodes_;
  friend class CfgBuilder;
};

/// The variables an expression reads, in order of first use.
void collectReads(const Node* expression, std::vector<std::string_view>& out);

/// Graphviz DOT, one record per node with its source lines; edges labelled.
std::string cfgToDot(const ControlFlowGraph& graph, const SourceText& source);
/// JSON: {"entry": 0, "exit": 1, "nodes": [{"id", "kind", "line", "endLine", "instructions":
/// [{"line", "column", "endLine", "endColumn", "text"}], "condition": {...} | null,
/// "successors": [{"target", "label"}]}]} — documented in docs/cfg.md.
std::string cfgToJson(const ControlFlowGraph& graph, const SourceText& source);

} // namespace rcl
