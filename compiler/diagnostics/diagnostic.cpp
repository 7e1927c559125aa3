#include "diagnostics/diagnostic.h"

#include "diagnostics/codes.h"

#include <algorithm>
#include <tuple>

namespace rcl {

Diagnostic makeDiagnostic(Phase phase, Severity severity, std::string_view code, TextRange range,
                          std::string message, std::string hint) {
  Diagnostic d;
  d.phase = phase;
  d.severity = severity;
  d.code = std::string(code);
  d.range = range;
  d.message = std::move(message);
  d.hint = std::move(hint);
  return d;
}

std::string_view toString(Phase phase) {
  switch (phase) {
  case Phase::Lexical:
    return "lexical";
  case Phase::Syntactic:
    return "syntactic";
  case Phase::Semantic:
    return "semantic";
  case Phase::Runtime:
    return "runtime";
  }
  return "unknown";
}

std::string_view toString(Severity severity) {
  switch (severity) {
  case Severity::Error:
    return "error";
  case Severity::Warning:
    return "warning";
  case Severity::Info:
    return "info";
  }
  return "unknown";
}

bool comesBefore(const Diagnostic& a, const Diagnostic& b) {
  return std::tie(a.range.begin, a.range.end, a.phase) <
         std::tie(b.range.begin, b.range.end, b.phase);
}

void sortDiagnostics(std::vector<Diagnostic>& diagnostics) {
  std::stable_sort(diagnostics.begin(), diagnostics.end(), comesBefore);
}

bool hasErrors(const std::vector<Diagnostic>& diagnostics) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

void DiagnosticCounts::add(Severity severity) {
  switch (severity) {
  case Severity::Error:
    ++errors;
    break;
  case Severity::Warning:
    ++warnings;
    break;
  case Severity::Info:
    ++infos;
    break;
  }
}

DiagnosticCounts& DiagnosticCounts::operator+=(const DiagnosticCounts& other) {
  errors += other.errors;
  warnings += other.warnings;
  infos += other.infos;
  return *this;
}

DiagnosticCounts countDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  DiagnosticCounts counts;
  for (const Diagnostic& d : diagnostics) {
    counts.add(d.severity);
  }
  return counts;
}

bool DiagnosticCap::keptBefore(const Entry& a, const Entry& b) {
  // Severity's enumerators are declared from most to least important.
  if (a.diagnostic.severity != b.diagnostic.severity) {
    return a.diagnostic.severity < b.diagnostic.severity;
  }
  if (comesBefore(a.diagnostic, b.diagnostic)) {
    return true;
  }
  if (comesBefore(b.diagnostic, a.diagnostic)) {
    return false;
  }
  return a.sequence < b.sequence;
}

void DiagnosticCap::add(Diagnostic diagnostic) {
  Entry entry{std::move(diagnostic), sequence_++};
  if (kept_.size() < limit_) {
    kept_.push_back(std::move(entry));
    std::push_heap(kept_.begin(), kept_.end(), keptBefore);
    return;
  }
  if (kept_.empty() || !keptBefore(entry, kept_.front())) {
    omitted_.add(entry.diagnostic.severity);
    return;
  }
  std::pop_heap(kept_.begin(), kept_.end(), keptBefore);
  omitted_.add(kept_.back().diagnostic.severity);
  kept_.back() = std::move(entry);
  std::push_heap(kept_.begin(), kept_.end(), keptBefore);
}

void DiagnosticCap::add(std::vector<Diagnostic> diagnostics) {
  for (Diagnostic& d : diagnostics) {
    add(std::move(d));
  }
}

bool DiagnosticCap::hasErrors() const {
  return omitted_.errors > 0 || std::any_of(kept_.begin(), kept_.end(), [](const Entry& e) {
           return e.diagnostic.severity == Severity::Error;
         });
}

std::vector<Diagnostic> DiagnosticCap::take() {
  // Sorting by sequence first makes the stable position sort keep the order of adding on ties.
  std::sort(kept_.begin(), kept_.end(),
            [](const Entry& a, const Entry& b) { return a.sequence < b.sequence; });
  std::vector<Diagnostic> result;
  result.reserve(kept_.size());
  for (Entry& e : kept_) {
    result.push_back(std::move(e.diagnostic));
  }
  kept_.clear();
  sortDiagnostics(result);
  return result;
}

Diagnostic tooManyDiagnostics(const SourceText& source, const DiagnosticCounts& omitted) {
  const uint64_t total = omitted.total();
  std::string what = "diagnostics";
  if (omitted.errors == total) {
    what = "errors";
  } else if (omitted.warnings == total) {
    what = "warnings";
  }
  Diagnostic d;
  d.phase = Phase::Syntactic;
  d.severity = Severity::Info;
  d.code = std::string(codes::TooManyErrors);
  d.range = {source.size(), source.size()};
  d.message = "too many " + what + ": " + std::to_string(total) + " more not shown";
  if (what == "diagnostics") {
    d.message += " (" + std::to_string(omitted.errors) + " errors, " +
                 std::to_string(omitted.warnings) + " warnings, " + std::to_string(omitted.infos) +
                 " infos)";
  }
  d.hint = "fix the problems shown and check again to see the rest";
  return d;
}

std::string_view codeSummary(std::string_view code) {
  struct Entry {
    std::string_view code;
    std::string_view summary;
  };
  static constexpr Entry kSummaries[] = {
      {codes::InvalidIdentifier, "A name starts with a digit."},
      {codes::NumberTwoPoints, "A number has more than one decimal point."},
      {codes::MalformedNumber, "A number is written in a form RCL does not accept."},
      {codes::UnterminatedString, "A string is not closed on its line."},
      {codes::UnknownEscape, "A string uses an escape RCL does not know."},
      {codes::IllegalCharacter, "A character RCL does not use appears outside a string."},
      {codes::InvalidUtf8, "The file holds bytes that are not valid UTF-8."},
      {codes::InconsistentDedent, "A line is indented less, but to no outer level."},
      {codes::MixedTabsSpaces, "Indentation mixes tabs and spaces inconsistently."},
      {codes::UnexpectedToken, "Something appears where RCL expects something else."},
      {codes::MissingSemicolon, "A statement does not end with ';'."},
      {codes::MissingColon, "A condition or 'else' is not followed by ':'."},
      {codes::ExpectedExpression, "A value is missing where one is needed."},
      {codes::UnknownCommand, "A statement uses a command RCL does not have."},
      {codes::UnknownFunction, "A call of a function RCL does not have."},
      {codes::AssignToKeyword, "A keyword or command name is assigned to."},
      {codes::UnclosedBracket, "An opening bracket is never closed."},
      {codes::UnmatchedBracket, "A closing bracket has no opening bracket."},
      {codes::MismatchedBracket, "A closing bracket does not match the opening one."},
      {codes::EmptyBlock, "An 'if', 'elif', 'else', 'while' or 'for' has no body."},
      {codes::UnexpectedIndent, "A line is indented where no block starts."},
      {codes::ElseWithoutIf, "An 'elif' or 'else' has no 'if' before it."},
      {codes::ArgumentCount, "A command gets the wrong number of arguments."},
      {codes::TooManyErrors, "Too many diagnostics: the rest are not shown."},
      {codes::UndeclaredVariable, "A variable is used but never assigned."},
      {codes::MaybeUndefined, "A variable is not assigned on every path to its use."},
      {codes::ArgumentType, "A command gets an argument of the wrong type."},
      {codes::ArgumentRange, "A command gets a constant outside its valid range."},
      {codes::MissingPrerequisite, "A command runs before a command it needs (goto before slam)."},
      {codes::OperandType, "An operator or condition gets values of the wrong type."},
      {codes::BreakOutsideLoop, "'break' or 'continue' outside a loop."},
      {codes::DivisionByZero, "Division or remainder by a constant zero."},
      {codes::NestedTooDeeply, "Blocks are nested deeper than Python can compile."},
      {codes::LoopsNestedTooDeeply, "Loops are nested deeper than Python can compile."},
      {codes::UnusedVariable, "A variable is assigned but never used."},
      {codes::UnreachableStatement, "A statement can never run."},
      {codes::EndlessLoop, "'while True' has no 'break'."},
      {codes::LooksLikeCommand, "A variable is named like a command, but assigning it does not run "
                                "the command."},
      {codes::Collision, "A motion would hit a known obstacle."},
      {codes::TargetBlocked, "The target pose is not free for the robot's footprint."},
      {codes::Unreachable, "No collision-free path through known free space reaches the target."},
      {codes::UnknownObject, "The object has not been detected."},
      {codes::OutOfWorkspace, "The target is beyond the arm's reach from where the robot stands."},
      {codes::IkFailure, "No arm pose within the joint limits reaches the target."},
      {codes::ArmCollision, "The arm would hit an obstacle in the 3-D map."},
      {codes::GripperState, "The gripper is not in the state the command needs."},
      {codes::GripperLimits, "The gripper opening is beyond the gripper's limits."},
      {codes::OutsideMap, "A target or motion leaves the map."},
      {codes::RuntimeRange, "A computed argument is outside the command's valid range."},
      {codes::EvaluationError, "An expression fails when the robot runs it."},
      {codes::SuspendedForValue, "Verification waits here for a value only the robot can give."},
      {codes::ExploreFirst, "The target lies in unknown space: the robot explores first."},
  };
  for (const Entry& e : kSummaries) {
    if (e.code == code) {
      return e.summary;
    }
  }
  return "An RCL diagnostic; see docs/diagnostics.md.";
}

} // namespace rcl
