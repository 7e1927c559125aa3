#include "analysis/navigation.h"

#include "analysis/syntax_lookup.h"

#include <algorithm>

namespace rcl::lsp {

namespace {

constexpr std::string_view kControlKeywords[] = {"if",    "elif",  "else",     "while", "for",
                                                 "in",    "not",   "and",      "or",    "True",
                                                 "False", "break", "continue", "pass"};

bool isIdentifier(std::string_view name) {
  if (name.empty() || !isIdentifierStart(name.front())) {
    return false;
  }
  return std::all_of(name.begin(), name.end(), isIdentifierChar);
}

} // namespace

bool isReservedWord(const Compilation& unit, std::string_view name) {
  if (std::find(std::begin(kControlKeywords), std::end(kControlKeywords), name) !=
      std::end(kControlKeywords)) {
    return true;
  }
  return unit.commands().find(name) != nullptr;
}

std::vector<TextRange> definitions(const Compilation& unit, uint32_t offset) {
  const auto hit = variableAt(unit, offset);
  return hit ? definitionsOf(unit, hit->name) : std::vector<TextRange>{};
}

std::vector<TextRange> references(const Compilation& unit, uint32_t offset,
                                  bool includeDefinitions) {
  const auto hit = variableAt(unit, offset);
  if (!hit) {
    return {};
  }
  std::vector<TextRange> ranges = occurrences(unit, hit->name);
  if (!includeDefinitions) {
    const std::vector<TextRange> defined = definitionsOf(unit, hit->name);
    std::erase_if(ranges, [&](TextRange r) {
      return std::find(defined.begin(), defined.end(), r) != defined.end();
    });
  }
  return ranges;
}

std::optional<TextRange> prepareRename(const Compilation& unit, uint32_t offset) {
  const auto hit = variableAt(unit, offset);
  if (!hit) {
    return std::nullopt;
  }
  return hit->range;
}

RenameResult rename(const Compilation& unit, uint32_t offset, const std::string& newName) {
  RenameResult result;
  const auto hit = variableAt(unit, offset);
  if (!hit) {
    result.error = "there is no variable here to rename";
    return result;
  }
  if (!isIdentifier(newName)) {
    result.error = "'" + newName +
                   "' is not a valid name: use letters, digits and '_', not starting with a digit";
    return result;
  }
  if (isReservedWord(unit, newName)) {
    result.error = "'" + newName + "' is a keyword of RCL and cannot name a variable";
    return result;
  }
  if (newName == hit->name) {
    return result; // nothing to change
  }
  if (!occurrences(unit, newName).empty()) {
    result.error = "'" + newName + "' is already a variable; renaming would merge the two";
    return result;
  }
  result.edits = references(unit, offset, true);
  return result;
}

} // namespace rcl::lsp
