#pragma once
// Go to definition, find references and rename, for variables. RCL has one global scope, so a
// variable is its name: every assignment to it is a definition and every read a use.

#include "pipeline/compilation.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rcl::lsp {

/// Every assignment to the variable at `offset` (empty when there is none).
std::vector<TextRange> definitions(const Compilation& unit, uint32_t offset);
/// Every occurrence of the variable at `offset`, in text order; definitions only when asked.
std::vector<TextRange> references(const Compilation& unit, uint32_t offset,
                                  bool includeDefinitions);

/// The name that a rename at `offset` would change, or nullopt (not a variable: a command,
/// a keyword, a number, nothing).
std::optional<TextRange> prepareRename(const Compilation& unit, uint32_t offset);

struct RenameResult {
  std::vector<TextRange> edits; // each replaced by the new name
  std::string error;            // set when the rename is refused
};

/// Renames the variable at `offset` to `newName`: refused when there is no variable there, or
/// the name is not an identifier, is a keyword or a command, or is another variable already.
RenameResult rename(const Compilation& unit, uint32_t offset, const std::string& newName);

/// Whether `name` is an RCL keyword (control words, commands and queries of the table).
bool isReservedWord(const Compilation& unit, std::string_view name);

} // namespace rcl::lsp
