#pragma once
// Document symbols (LSP textDocument/documentSymbol) for an RCL text: the outline.
//
// The program's variables, each once, where it is first defined in the text (detail: the type
// the analysis inferred, joined over all its definitions, "number", "list of strings"), and its
// control blocks as a tree: every arm of an if (`if c`, `elif d`, `else`), `while c` and
// `for x in xs` is a symbol whose children are the blocks and first definitions inside it; a
// for variable is a child of its loop. Names of blocks are their header spaced as the formatter
// spaces it, cut at kMaxHeaderName bytes. Blocks nested deeper than kMaxSymbolDepth are not listed
// (their variables still are, in the deepest listed block), which keeps hostile nesting cheap.
//
// range: the whole definition statement or block arm, from its keyword to its last token;
// selectionRange: the variable's name or the block's keyword. Byte ranges; children sorted and
// inside their parent.
//
// LSP SymbolKind mapping (lspSymbolKind): Variable -> Variable (13); If, Elif, Else, While,
// For -> Namespace (3). A block is a named scope of statements, which is what Namespace means
// to clients (VS Code draws it as `{}`); no LSP kind names a control statement.

#include "pipeline/compilation.h"
#include "source/source_text.h"

#include <cstdint>
#include <string>
#include <vector>

namespace rcl::lsp {

inline constexpr size_t kMaxSymbolDepth = 32;
inline constexpr size_t kMaxHeaderName = 60;

struct DocumentSymbol {
  std::string name;
  enum class Kind : uint8_t { Variable, If, Elif, Else, While, For } kind = Kind::Variable;
  TextRange range, selectionRange;
  std::string detail;
  std::vector<DocumentSymbol> children;
};

/// The LSP SymbolKind number of `kind` (see the mapping above).
int lspSymbolKind(DocumentSymbol::Kind kind);

std::vector<DocumentSymbol> documentSymbols(const Compilation& compilation);

} // namespace rcl::lsp
