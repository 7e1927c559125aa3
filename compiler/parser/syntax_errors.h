#pragma once
// Turns a point where the LL(1) parser got stuck into a diagnostic a person or an LLM
// understands: "forward takes 1 argument (distance), got 2" rather than "unexpected ','".
//
// The parser decides how to recover; this file only decides what to say.

#include <cstdint>
#include <optional>
#include <vector>

#include "diagnostics/diagnostic.h"
#include "grammar/command_table.h"
#include "lexer/token.h"
#include "source/source_text.h"

namespace rcl {

struct SyntaxErrorContext {
  const SourceText& source;
  const std::vector<Token>& tokens;
  const CommandTable& commands;
  size_t at = 0;              // the token the parser could not use
  size_t statementStart = 0;  // first token of the statement being parsed
  uint64_t expected = 0;      // mask of the token kinds that could have come instead
  std::optional<size_t> command; // the command or query whose arguments are being parsed
};

inline bool expects(uint64_t mask, TokenKind kind) {
  return (mask >> static_cast<int>(kind)) & 1U;
}

/// The diagnostic for a token the parser cannot use (the parser then resynchronises).
Diagnostic describeSyntaxError(const SyntaxErrorContext& context);

/// `;` is missing after the token before `context.at`.
Diagnostic missingSemicolon(const SyntaxErrorContext& context);
/// `:` is missing after the header that starts at `context.statementStart`.
Diagnostic missingColon(const SyntaxErrorContext& context);
/// The block of the header starting at token `header` has no indented body.
Diagnostic emptyBlock(const SyntaxErrorContext& context, size_t header);

/// True when the token at `index` begins a new simple statement (`x = ...`, a command), so a
/// `;` before it was forgotten: `forward 1 turnleft 90;`.
bool startsStatement(const std::vector<Token>& tokens, size_t index);

} // namespace rcl
