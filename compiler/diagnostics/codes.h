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

// Semantic
inline constexpr std::string_view UndeclaredVariable = "M001";
inline constexpr std::string_view MaybeUndefined = "M002"; // not assigned on every path
inline constexpr std::string_view ArgumentType = "M003";
inline constexpr std::string_view ArgumentRange = "M004";       // a constant out of range
inline constexpr std::string_view MissingPrerequisite = "M005"; // goto before slam
inline constexpr std::string_view OperandType = "M006";
inline constexpr std::string_view BreakOutsideLoop = "M007";
inline constexpr std::string_view DivisionByZero = "M008";
inline constexpr std::string_view NestedTooDeeply = "M009";
inline constexpr std::string_view LoopsNestedTooDeeply = "M010"; // more than Python compiles
// Semantic warnings
inline constexpr std::string_view UnusedVariable = "M101";
inline constexpr std::string_view UnreachableStatement = "M102";
inline constexpr std::string_view EndlessLoop = "M103";      // while True with no break
inline constexpr std::string_view LooksLikeCommand = "M104"; // a variable named like a command

// Runtime (the verifier; spec section 8)
inline constexpr std::string_view Collision = "R001";        // a motion hits a known obstacle
inline constexpr std::string_view TargetBlocked = "R002";    // goto's pose is not free
inline constexpr std::string_view Unreachable = "R003";      // no collision-free path
inline constexpr std::string_view UnknownObject = "R004";    // the object is not detected
inline constexpr std::string_view OutOfWorkspace = "R005";   // beyond the arm's reach
inline constexpr std::string_view IkFailure = "R006";        // no joint-limited arm pose
inline constexpr std::string_view ArmCollision = "R007";     // the arm hits the OctoMap
inline constexpr std::string_view GripperState = "R008";     // grasp while holding, place empty
inline constexpr std::string_view GripperLimits = "R009";    // set_grip beyond the joint
inline constexpr std::string_view OutsideMap = "R010";       // a target or motion leaves the map
inline constexpr std::string_view RuntimeRange = "R011";     // a computed argument out of range
inline constexpr std::string_view EvaluationError = "R012";  // index out of range, x / 0, ...
// Runtime notes (info): where a pass stopped without an error
inline constexpr std::string_view SuspendedForValue = "R100"; // waits for the robot to run
inline constexpr std::string_view ExploreFirst = "R101";      // target in unknown space

} // namespace rcl::codes
