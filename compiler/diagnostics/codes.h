#pragma once
// Stable diagnostic codes. A code never changes meaning once released; docs/diagnostics.md has
// one entry per code (the language server links to it through codeDescription).
//
// L = lexical, S = syntactic, M = semantic, R = runtime. Warnings use the 1xx range of M.

#include <string_view>

namespace rcl::codes {

// Lexical
inline constexpr std::string_view InvalidIdentifier = "L001";  // 1var
inline constexpr std::string_view NumberTwoPoints = "L002";    // 123.23.45
inline constexpr std::string_view MalformedNumber = "L003";    // 12ab, 1e3
inline constexpr std::string_view UnterminatedString = "L004";
inline constexpr std::string_view UnknownEscape = "L005";
inline constexpr std::string_view IllegalCharacter = "L006";   // $ @ ? ...
inline constexpr std::string_view InvalidUtf8 = "L007";
inline constexpr std::string_view InconsistentDedent = "L008";
inline constexpr std::string_view MixedTabsSpaces = "L009";

// Syntactic
inline constexpr std::string_view UnexpectedToken = "S001";
inline constexpr std::string_view MissingSemicolon = "S002";
inline constexpr std::string_view MissingColon = "S003";
inline constexpr std::string_view ExpectedExpression = "S004";
inline constexpr std::string_view UnknownCommand = "S005";
inline constexpr std::string_view UnknownFunction = "S006";
inline constexpr std::string_view AssignToKeyword = "S007";
inline constexpr std::string_view UnclosedBracket = "S008";
inline constexpr std::string_view UnmatchedBracket = "S009";
inline constexpr std::string_view MismatchedBracket = "S010";
inline constexpr std::string_view EmptyBlock = "S011";
inline constexpr std::string_view UnexpectedIndent = "S012";
inline constexpr std::string_view ElseWithoutIf = "S013";
inline constexpr std::string_view ArgumentCount = "S014";
inline constexpr std::string_view TooManyErrors = "S099"; // the rest of a huge error list

} // namespace rcl::codes
