#include "sema/nesting.h"

#include "codegen/python_limits.h"
#include "diagnostics/codes.h"

#include <string>
#include <vector>

namespace rcl {

namespace {

Diagnostic nestingError(std::string_view code, TextRange range, std::string message,
                        std::string hint) {
  return makeDiagnostic(Phase::Semantic, Severity::Error, code, range, std::move(message),
                        std::move(hint));
}

TextRange loopHeader(const Node* loop) {
  const Node* head = loop->child(loop->kind == NodeKind::For ? 1 : 0);
  return {loop->range.begin, head ? head->range.end : loop->range.begin};
}

} // namespace

void checkNesting(const Node* program, DiagnosticCap& out) {
  // A Block or Program item carries its own level (the program is 0); a statement carries the
  // level of the block it is in. `loops` is how many loops enclose the node.
  struct Item {
    const Node* node;
    int depth;
    int loops;
  };
  std::vector<Item> work;
  if (program) {
    work.push_back({program, 0, 0});
  }
  bool reportedBlock = false;
  while (!work.empty()) {
    const Item item = work.back();
    work.pop_back();
    const Node* n = item.node;
    const bool isBlock = n->kind == NodeKind::Program || n->kind == NodeKind::Block;
    const bool isLoop = n->kind == NodeKind::While || n->kind == NodeKind::For;
    if (isBlock && item.depth > kMaxBlockDepth) {
      if (!reportedBlock) {
        reportedBlock = true;
        out.add(nestingError(
            codes::NestedTooDeeply,
            n->range.empty() ? n->range : TextRange{n->range.begin, n->range.begin + 1},
            "blocks are nested more than " + std::to_string(kMaxBlockDepth) +
                " levels deep, more than Python can compile; rcl does not check deeper",
            "flatten the program: combine conditions with 'and', or move the inner part into a "
            "separate block after this one"));
      }
      continue; // what is inside is the same mistake
    }
    if (isLoop && item.loops == kMaxLoopDepth) {
      out.add(nestingError(
          codes::LoopsNestedTooDeeply, loopHeader(n),
          "this loop is nested inside " + std::to_string(kMaxLoopDepth) +
              " other loops, but Python allows at most " + std::to_string(kMaxLoopDepth) +
              " levels of loops, so the program cannot be compiled",
          "flatten it: move the inner part into a separate loop after this one, or use fewer "
          "levels of loops"));
    }
    if (!isBlock && !isLoop && n->kind != NodeKind::If) {
      continue; // simple statements hold no blocks
    }
    const int loops = item.loops + (isLoop ? 1 : 0);
    for (size_t i = n->children.size(); i-- > 0;) {
      const Node* child = n->children[i];
      if (child == nullptr) {
        continue;
      }
      if (child->kind == NodeKind::Block) {
        // An arm or a body; inside a block, an indented block with no header.
        work.push_back({child, item.depth + 1, loops});
      } else if (isBlock) {
        work.push_back({child, item.depth, loops});
      }
    }
  }
}

} // namespace rcl
