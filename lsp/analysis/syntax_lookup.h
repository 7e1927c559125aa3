#pragma once
// What is under the cursor: the token, the variable, the command. Shared by hover, completion,
// navigation and rename, so they agree on what "at this offset" means: a token that contains
// the offset, or else one that ends exactly there (the cursor just after a word).

#include "pipeline/compilation.h"

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace rcl::lsp {

/// The real (not synthetic) token at `offset`, or null.
const Token* tokenAt(const Compilation& unit, uint32_t offset);
/// Index of the last real token that begins before `offset` (none: nullopt).
std::optional<size_t> lastTokenBefore(const Compilation& unit, uint32_t offset);

struct VariableHit {
  std::string_view name;
  /// What the analysis knows of it; null when the name appears only in statements it skipped
  /// (statements with syntax errors).
  const VariableInfo* variable = nullptr;
  TextRange range; // the occurrence under the cursor
};

/// The variable (an identifier) at `offset`. RCL has one global scope, so a variable is its
/// name: this works from the tokens, and so in statements with errors too, where the semantic
/// model has nothing.
std::optional<VariableHit> variableAt(const Compilation& unit, uint32_t offset);

/// Every identifier token spelt `name`, in text order.
std::vector<TextRange> occurrences(const Compilation& unit, std::string_view name);
/// The occurrences of `name` that assign it: the analysis's definitions, and in statements it
/// skipped, an identifier followed by '=' or in `for name in`. In text order.
std::vector<TextRange> definitionsOf(const Compilation& unit, std::string_view name);

/// The Name node whose range is exactly `range`, or null (its inferred type is in
/// SemanticModel::nameTypes).
const Node* nameNodeAt(const Compilation& unit, TextRange range);

/// The command (or perception call) info of a command token, or null.
const CommandInfo* commandOf(const Compilation& unit, const Token& token);

bool isIdentifierStart(char c);
bool isIdentifierChar(char c);

} // namespace rcl::lsp
