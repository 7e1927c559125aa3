#pragma once
// Folding ranges (LSP textDocument/foldingRange) for an RCL text.
//
// - A block: from the line of its header (`if`, `elif`, `else`, `while`, `for`, the first
//   line of a header that spans lines) to the line of the block's last token, so the header
//   stays visible and an `else:` after the block is not folded away with it. Found from the
//   INDENT / DEDENT tokens, so a text with errors folds too; an unexpected indent (no header)
//   and a same-line body (`if c: a;`) give none.
// - Consecutive comment lines: two or more lines that hold nothing but a comment.
// Sorted by start line; a range always spans at least two lines.

#include "pipeline/compilation.h"

#include <cstdint>
#include <vector>

namespace rcl::lsp {

/// The LSP FoldingRangeKind the client may use to fold all comments, say.
enum class FoldingKind : uint8_t { Region, Comment };

struct FoldingRange {
  uint32_t startLine, endLine; /*0-based*/
  FoldingKind kind = FoldingKind::Region;
  friend bool operator==(const FoldingRange&, const FoldingRange&) = default;
};

std::vector<FoldingRange> foldingRanges(const Compilation& compilation);

} // namespace rcl::lsp
