#pragma once
// The RCL parser: a table-driven LL(1) predictive parser (Aho et al., section 4.4) running on
// the table rcl-grammar generates from grammar/rcl.grammar.
//
// The parse stack is explicit, so no input can overflow the C++ stack. Parsing never fails: it
// returns a tree plus diagnostics. After a syntax error the parser repairs what it can (a
// missing ';' or ':' is inserted, an empty block is opened and closed) or resynchronises at ';',
// the end of the line or a dedent, so one pass reports every syntax error without cascades.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "diagnostics/diagnostic.h"
#include "grammar/command_table.h"
#include "lexer/token.h"
#include "parser/ast.h"
#include "source/source_text.h"

namespace rcl {

struct ParseResult {
  SyntaxTree tree;
  std::vector<Token> tokens;
  /// Lexical and syntactic diagnostics, sorted by position.
  std::vector<Diagnostic> diagnostics;
  /// Syntax errors past kMaxSyntaxDiagnostics: counted, not kept, so a file of a million
  /// mistakes costs bounded memory. Compilation adds them to what it reports as omitted.
  uint64_t omittedErrors = 0;
};

/// Most syntax errors one parse keeps (the lexer keeps as many, kMaxLexDiagnostics).
inline constexpr size_t kMaxSyntaxDiagnostics = 10000;

/// Lexes and parses `source`. `commands` decides which names are commands (a robot profile may
/// add some); the tree's Command and Query nodes index into it.
ParseResult parse(const SourceText& source, const CommandTable& commands = CommandTable::builtin());

} // namespace rcl
