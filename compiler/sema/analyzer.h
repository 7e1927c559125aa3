#pragma once
// Semantic analysis (spec section 6): definite assignment, types, constant ranges,
// prerequisites, operators, loops; and the warnings. Every error in one pass.
//
// The analysis is an abstract interpretation of the structured program, which is the CFG's
// own shape: a branch analyses each arm from the state before it and joins the arms; a loop
// joins the state before it with the state after one pass of its body (a body may run zero
// times), then analyses the body once more from that joined head and reports there. States
// are one slot per variable with an undo log, so an arm costs what it changes, not the number
// of variables: a 100k-line program is analysed in linear time and memory.
//
// Decisions the spec leaves open, written down:
// - "undeclared" means the name is never assigned anywhere in the program; a name assigned
//   somewhere, but not on every path to a use, "may be undefined" (M002), and a name assigned
//   only after its use is "used before it is assigned" (also M002).
// - `while True:` has no exit through its condition, so code after it without a `break` is
//   unreachable (M102) and the loop gets M103. No other condition is evaluated.
// - A tuple holds numbers (spec section 4): another element type is M006.
// - Constants fold as the generated Python computes them, by values/python_ops.h, the model
//   the verifier's evaluator uses too: 1e20 % 3 is 1.0, p[1.5] is p[int(1.5)] = p[1], a
//   string's elements are code points. A constant index Python would refuse into a string or
//   tuple of known length is M006; a constant division by zero is M008, also in an operand
//   `and` / `or` would skip (it is still a mistake in the text).
// - Unreachable statements get one M102 per run of them and are not analysed further.
// - M104 warns about a variable whose name differs from a command's only in case or is one of
//   its aliases (`Goto = 1;`, `pick_up = "cup";`): an LLM that writes it meant the command.
// - Nesting past what CPython compiles is an error (M009, M010: sema/nesting.h), so check and
//   compile agree. Blocks deeper than kMaxBlockDepth are not analysed.
// - The did-you-mean of M001 compares at most kMaxSpellingComparisons names in all.
// - At most kMaxSemanticDiagnostics are kept, chosen as a DiagnosticCap chooses (errors first,
//   then the earliest), so what Compilation's smaller cap shows is the same as with no limit
//   here; the rest are counted in SemanticModel::omitted.

#include "diagnostics/diagnostic.h"
#include "grammar/command_table.h"
#include "parser/ast.h"
#include "parser/parser.h"
#include "sema/types.h"
#include "source/source_text.h"

#include <memory>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace rcl {

namespace sema {
struct Checkpoints;
}

struct VariableInfo {
  std::string_view name;
  std::vector<TextRange> definitions; // assignment targets and for variables
  std::vector<TextRange> uses;
  Type type; // the join over every definition
};

/// What the analysis knew at each Name node (a use or a definition): a flat table sorted by the
/// name's offset, built once per analysis. (A hash map from node to type cost 5 % of a full
/// check and 300 bytes per name; this costs 8 bytes per name.)
class NameTypes {
public:
  /// The type at this Name node, or nullptr when the analysis never reached it (unreachable
  /// code, a statement with errors).
  const Type* find(const Node* name) const;

  // For the analyser: add in any order, then seal() once.
  void add(const Node* name, Type type) { entries_.push_back({name->range.begin, type}); }
  void add(uint32_t offset, Type type) { entries_.push_back({offset, type}); }
  void seal();

private:
  struct Entry {
    uint32_t offset;
    Type type;
  };
  std::vector<Entry> entries_;
};

struct SemanticModel {
  std::vector<Diagnostic> diagnostics; // at most kMaxSemanticDiagnostics, sorted by position
  /// Diagnostics past kMaxSemanticDiagnostics: counted, not kept, so a file of a million
  /// mistakes costs bounded memory. Compilation adds them to what it reports as omitted.
  DiagnosticCounts omitted;
  std::vector<VariableInfo> variables; // in order of first appearance
  NameTypes nameTypes;
  /// The state at each top-level statement boundary and what each statement reported, for the
  /// analysis of the next version (PreviousAnalysis); null when it cannot serve as one.
  std::shared_ptr<const sema::Checkpoints> checkpoints;
  /// How many top-level statements were taken over from the previous analysis, not analysed.
  size_t reusedStatements = 0;
};

/// The analysis of the text before an edit, for an incremental analysis (the language server,
/// on every keystroke): the compilation it belongs to must still be alive, and the new parse
/// must have been given its parse (ParseResult::copied names the statements it copied).
struct PreviousAnalysis {
  const SemanticModel& model;
  const SourceText& source; // the text it analysed
};

/// Most diagnostics one analysis keeps (as the parser keeps kMaxSyntaxDiagnostics).
inline constexpr size_t kMaxSemanticDiagnostics = 10000;
/// Most name comparisons the did-you-mean search for undeclared variables makes in one
/// analysis; past it, M001 comes without a suggestion. A real program (a hundred names, a
/// hundred misspellings) never gets near; a file of a million names and a million misspellings
/// would otherwise take days.
inline constexpr size_t kMaxSpellingComparisons = size_t{1} << 22;

SemanticModel analyse(const SourceText& source, const Node* program, const CommandTable& commands,
                      bool warnings = true);
/// The same, given the whole parse: the names on the lines of lexical and syntax errors count as
/// read even where the tree lost them (`n = len(objs);` reads objs), so a variable whose only
/// use sits in a statement skipped for its own error is not "unused".
SemanticModel analyse(const SourceText& source, const ParseResult& parsed,
                      const CommandTable& commands, bool warnings = true);
/// The same, reusing what `previous` found for the top-level statements the edit did not touch.
/// The result is exactly what the analysis above gives (tests/unit/sema/incremental_analysis_test
/// checks it after thousands of random edits):
/// - The state at each top-level statement boundary is kept (sema/checkpoints.h): every
///   variable's definite/possible assignment, value and type, constant and last definition; what
///   had run on every and on some path and one path that lacks each command; reachability. It is
///   everything the analysis of a statement reads, besides the statement's own tree and lines
///   and the whole-program facts below.
/// - The statements are analysed in order. A statement the parser copied from the previous tree
///   (ParseResult::copied), whose lines the edit left alone, is not analysed when the state before
///   it equals the previous run's state before it (offsets moved by the edit): its writes to the
///   state and everything it reported are taken over, moved by the edit (early cut-off: after the
///   edited statements, the first equal state ends the analysis, and what follows is copied).
///   When a message of it names a line ("the 'if' on line 5") and the edit added or removed
///   lines, it is analysed again.
/// - Whole-program facts are computed whole, and cheaply: the names assigned and read anywhere
///   (one walk of the tree), nesting limits (a walk of the statements only) and the closing
///   warnings (one pass over the variables). When the names assigned anywhere differ from the
///   previous run's (M001 and the did-you-mean read them), or when a budget ran out (the
///   diagnostic cap, the did-you-mean comparisons, the constant strings), it is a full analysis.
SemanticModel analyse(const SourceText& source, const ParseResult& parsed,
                      const CommandTable& commands, bool warnings,
                      const PreviousAnalysis* previous);

} // namespace rcl
