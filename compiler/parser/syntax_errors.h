#pragma once
// Turns a point where the LL(1) parser got stuck into a diagnostic a person or an LLM
// understands: "forward takes 1 argument (distance), got 2" rather than "unexpected ','".
//
// The parser decides how to recover; this file only decides what to say.

#include "diagnostics/diagnostic.h"
#include "grammar/command_table.h"
#include "lexer/token.h"
#include "source/source_text.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rcl {

/// A syntactic error: the one way the parser's messages (this file and foreign_constructs.cpp)
/// become diagnostics.
inline Diagnostic syntaxError(std::string_view code, TextRange range, std::string message,
                              std::string hint) {
  return makeDiagnostic(Phase::Syntactic, Severity::Error, code, range, std::move(message),
                        std::move(hint));
}

/// The same, offering `fix` when there is one. By reference, so that a hint worded from `fix`
/// in the same call still sees it: the fix is moved only once every argument is evaluated.
inline Diagnostic syntaxError(std::string_view code, TextRange range, std::string message,
                              std::string hint, std::optional<FixIt>&& fix) {
  Diagnostic d = syntaxError(code, range, std::move(message), std::move(hint));
  if (fix) {
    d.fixes.push_back(std::move(*fix));
  }
  return d;
}

/// Python functions the program defines (`def main():`), found when a message needs them: a
/// call `main()` is then explained as the call of the function RCL does not have.
struct FunctionDefinitions {
  struct Definition {
    std::string_view name;
    size_t header = 0;   // the 'def' token
    size_t blockEnd = 0; // the DEDENT that ends its block (0: none)
    bool parameters = false;
  };
  bool scanned = false;
  std::vector<Definition> list;
};

struct SyntaxErrorContext {
  const SourceText& source;
  const std::vector<Token>& tokens;
  const CommandTable& commands;
  size_t at = 0;                            // the token the parser could not use
  size_t statementStart = 0;                // first token of the statement being parsed
  uint64_t expected = 0;                    // mask of the token kinds that could have come instead
  std::optional<size_t> command;            // the command or query whose arguments are being parsed
  FunctionDefinitions* functions = nullptr; // filled on first use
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

/// Code written the way of another language, mostly Python (foreign_constructs.cpp): `def
/// main():`, `import math`, `x += 1`, `a = b = 0`, keyword arguments, `is`, `range(3)`,
/// conditional expressions, units after numbers. Empty when the error is something else.
std::optional<Diagnostic> describeForeignConstruct(const SyntaxErrorContext& context);

/// A statement that starts with a name RCL does not know, not followed by '=': the command it
/// most likely names (`SLAM` is slam, `graps` grasp, `print` say), with the S005 diagnostic to
/// report. `context.at` is the name. Empty when no command is a likely match.
struct TakenAsCommand {
  Diagnostic diagnostic;
  uint16_t command = 0;
};
std::optional<TakenAsCommand> takeAsCommand(const SyntaxErrorContext& context);

/// The names a broken assignment at token `start` assigns: `x, y = 1, 2` assigns x and y,
/// `a = b = 0` a and b, `let d = 0.5` d. Empty for any other statement. Later phases count them
/// as defined (spec section 6), so one mistake gives one diagnostic.
std::vector<size_t> assignedNames(const SourceText& source, const std::vector<Token>& tokens,
                                  size_t start);

/// `if __name__ == "__main__":` at `context.at`: the S016 diagnostic, or empty.
std::optional<Diagnostic> pythonMainGuard(const SyntaxErrorContext& context);

/// True when the token at `index` begins a new simple statement (`x = ...`, a command), so a
/// `;` before it was forgotten: `forward 1 turnleft 90;`.
bool startsStatement(const std::vector<Token>& tokens, size_t index);

} // namespace rcl
