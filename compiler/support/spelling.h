#pragma once
// "Did you mean" suggestions: the closest candidate by edit distance, for misspelt commands and
// variables.

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace rcl {

/// Damerau-Levenshtein distance (adjacent transpositions count 1), capped: returns
/// `limit + 1` as soon as the distance is known to exceed `limit`.
size_t editDistance(std::string_view a, std::string_view b, size_t limit);

/// The candidate closest to `word`, if it is close enough to be a likely typo: at most one
/// edit for words up to 4 letters, two up to 8, three beyond. Ties go to the earlier candidate.
std::optional<std::string> closestMatch(std::string_view word,
                                        std::span<const std::string> candidates);

} // namespace rcl
