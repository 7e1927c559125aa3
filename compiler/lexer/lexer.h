#pragma once
// The RCL lexer (spec sections 1 and 2): UTF-8 text to tokens, with Python-style
// INDENT/DEDENT, implicit line joining inside brackets and bracket balancing.
//
// The lexer never fails. Each bad token gives exactly one diagnostic and is handed on as the
// token most likely meant, so the parser always sees a well-formed stream.

#include "diagnostics/diagnostic.h"
#include "grammar/command_table.h"
#include "lexer/token.h"
#include "source/source_text.h"

#include <cstddef>
#include <vector>

namespace rcl {

struct LexResult {
  /// Always ends with EndOfFile, preceded by the NEWLINE and DEDENTs that close the text.
  std::vector<Token> tokens;
  std::vector<Diagnostic> diagnostics;
};

/// The lexer keeps at most this many diagnostics and then adds one S099 info at the end of the
/// file, "too many lexical errors: N more not shown"; scanning and the TokenHasError flags go on
/// to the end, so a hostile input (a binary file, a UTF-16 file) costs bounded memory.
inline constexpr size_t kMaxLexDiagnostics = 10000;

LexResult lex(const SourceText& source, const CommandTable& commands = CommandTable::builtin());

/// The same, into `out`, whose previous contents are replaced but whose capacity is reused: for
/// callers that lex again and again (the language server on every edit, benchmarks), where
/// fresh pages for a large token vector cost more than the scan.
void lexInto(const SourceText& source, LexResult& out,
             const CommandTable& commands = CommandTable::builtin());

} // namespace rcl
