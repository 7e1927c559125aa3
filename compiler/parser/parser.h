#pragma once
// The RCL parser: a table-driven LL(1) predictive parser (Aho et al., section 4.4) running on
// the table rcl-grammar generates from grammar/rcl.grammar.
//
// The parse stack is explicit, so no input can overflow the C++ stack. Parsing never fails: it
// returns a tree plus diagnostics. After a syntax error the parser repairs what it can (a
// missing ';' or ':' is inserted, an empty block is opened and closed) or resynchronises at ';',
// the end of the line or a dedent, so one pass reports every syntax error without cascades.

#include "diagnostics/diagnostic.h"
#include "grammar/command_table.h"
#include "lexer/token.h"
#include "parser/ast.h"
#include "source/source_text.h"

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

namespace rcl {

/// A top-level statement (or the statements of one top-level line) whose parse may be reused
/// by the next parse of an edited text: the parser reached it at the top level with nothing
/// pending, and parsing it reported nothing, repaired nothing and asked nothing of the text
/// around it. Indexes are into its ParseResult's tokens and reusableValues.
struct ReusableStatement {
  uint32_t tokenBegin = 0;
  uint32_t tokenEnd = 0; // tokens[tokenEnd] is the lookahead that ended it
  uint32_t valuesBegin = 0;
  uint32_t valuesEnd = 0;
  uint32_t statementStart = 0; // the parser's state after it: where the next statement starts
  uint32_t lastHeader = 0;     // and the last header token, when it is inside the statement
};

/// What a reusable statement left on the parser's value stack: a node, or a token (its index).
struct ReusableValue {
  const Node* node = nullptr;
  uint32_t token = 0;
};

struct ParseResult {
  SyntaxTree tree;
  std::vector<Token> tokens;
  /// Lexical and syntactic diagnostics, sorted by position.
  std::vector<Diagnostic> diagnostics;
  /// Syntax errors past kMaxSyntaxDiagnostics: counted, not kept, so a file of a million
  /// mistakes costs bounded memory. Compilation adds them to what it reports as omitted.
  uint64_t omittedErrors = 0;
  /// The top-level statements a later parse may reuse (see PreviousParse), in source order.
  std::vector<ReusableStatement> reusable;
  std::vector<ReusableValue> reusableValues;
  /// How many of them this parse copied from the previous one instead of parsing.
  size_t reusedStatements = 0;
  /// The nodes this parse copied from the previous one, each with the node it copies, in source
  /// order: what the incremental analysis reuses (sema/analyzer.h, PreviousAnalysis). The second
  /// nodes are the previous parse's, valid only while it lives: Compilation clears this list
  /// once its analysis has read it.
  std::vector<std::pair<const Node*, const Node*>> copied;
};

/// The parse of the text before an edit, for an incremental parse. `text` is the text it was
/// parsed from (its string views point into it, so it must still be alive) and it must have
/// been parsed with the same command table.
struct PreviousParse {
  const ParseResult& result;
  std::string_view text;
};

/// Most syntax errors one parse keeps (the lexer keeps as many, kMaxLexDiagnostics).
inline constexpr size_t kMaxSyntaxDiagnostics = 10000;

/// Lexes and parses `source`. `commands` decides which names are commands (a robot profile may
/// add some); the tree's Command and Query nodes index into it.
ParseResult parse(const SourceText& source, const CommandTable& commands = CommandTable::builtin());

/// The same, reusing the top-level statements of `previous` that the edit did not touch (the
/// language server, on every keystroke). The text is lexed in full; at each top-level statement
/// boundary, a statement of the previous parse at the same place before the edit or shifted by
/// it, whose bytes and tokens are the same and whose lookahead token is of the same kind, is
/// copied into the new tree instead of parsed. Reuse is limited to statements whose parse
/// depended on nothing but their own tokens (ReusableStatement), so the result is exactly what
/// parse() gives: tests/unit/parser/incremental_parse_test.cpp checks it after thousands of
/// random edits.
ParseResult parse(const SourceText& source, const CommandTable& commands,
                  const PreviousParse* previous);

} // namespace rcl
