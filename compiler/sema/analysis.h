#pragma once
// The Analyzer: one semantic analysis of one program (the public entry is analyse(), in
// sema/analyzer.h, with the decisions the analysis makes). Internal to compiler/sema; its
// methods are implemented by what they analyse, as clang splits Sema:
//   flow_state.cpp   the state per path: definite assignment, commands run, joins at merges
//   statements.cpp   blocks, assignments, if, while and for
//   commands.cpp     a command's argument types and constant ranges, its prerequisites
//   expressions.cpp  walking an expression: literals, names, tuples, lists, queries
//   operators.cpp    unary and binary operators and indexing: result type and errors; the
//                    constant from values/python_ops.h, the model the verifier uses too
//   analyzer.cpp     the run: the names of the program, the walk, the warnings at the end
//   incremental.cpp  the top-level walk: checkpoints at statement boundaries, and reusing the
//                    previous version's for the statements an edit did not touch

#include "sema/abstract_value.h"
#include "sema/analyzer.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace rcl::sema {

struct Checkpoints;
struct StatementCheckpoint;
class StringPool;
struct EditMap;

/// No byte offset, no argument index.
inline constexpr uint32_t kNone = UINT32_MAX;

struct VarState {
  bool must = false; // assigned on every path here
  bool may = false;  // assigned on some path here
  Value value;
  uint32_t lastDefinition = kNone; // byte offset of the last assignment seen on this path
  friend bool operator==(const VarState&, const VarState&) = default;
};

/// A path on which a command does not run: what a prerequisite message names ("it does not
/// run in the 'else' branch on line 5"). It holds byte offsets, not nodes: the state at a
/// top-level statement boundary holds no pointer into the tree, so the next version of the
/// document can compare its state with this one's and carry it on (sema/checkpoints.h).
struct MissingPath {
  enum class Kind : uint8_t {
    None,
    Arm,      // `at` is an If; arm `arm` of it is taken (the last arm of an if with else: else)
    NoArm,    // `at` is an If without else; none of its conditions holds
    ZeroRuns, // `at` is a loop that runs zero times
    FirstRun, // `at` is a loop; inside its body, on the first run, before the command
    Break,    // `at` is a break that leaves its loop before the command runs
  };
  uint32_t at = kNone;    // the first byte of the if, loop or break; kNone: none
  uint32_t loop = kNone;  // Break: the first byte of the loop it leaves
  uint32_t place = kNone; // the byte whose line the message names
  uint32_t arm = 0;
  Kind kind = Kind::None;
  bool isFor = false;          // ZeroRuns, FirstRun: the loop is a for (else a while)
  bool isElse = false;         // Arm: the arm is the else branch
  bool manyConditions = false; // NoArm: the if has elif branches too

  /// The path `kind` at the statement `s` (arm `arm` of an if; `loop`, the loop a break leaves).
  static MissingPath of(const Node* s, Kind kind, uint32_t arm = 0, const Node* loop = nullptr);
  friend bool operator==(const MissingPath&, const MissingPath&) = default;
};

/// What ran on every path (must) and on some path (may), per command index, and for each
/// command that ran on some paths only, one path on which it did not.
struct CommandState {
  uint64_t must = 0;
  uint64_t may = 0;
  std::vector<std::pair<uint16_t, MissingPath>> missing; // only for commands in may & ~must

  MissingPath missingPath(uint16_t command) const {
    for (const auto& [c, path] : missing) {
      if (c == command) {
        return path;
      }
    }
    return {};
  }
};

/// The state at the end of one path, as changes from a base state, and which path it is.
struct Delta {
  std::vector<std::pair<uint32_t, VarState>> vars;
  CommandState commands;
  bool alive = true;
  MissingPath path; // how a prerequisite message names this path
};

struct Loop {
  const Node* node; // the while or for
  size_t base;      // undo-log position where the loop began
  std::vector<Delta> breaks;
  std::vector<Delta> continues;
};

class Analyzer {
public:
  Analyzer(const SourceText& source, const CommandTable& commands, bool warnings)
      : source_(source), commands_(commands), warnings_(warnings) {}

  /// `parsed`, when given, has the tokens and the earlier phases' diagnostics; `previous`, when
  /// given, is the analysis of the text before an edit (analyzer.h, PreviousAnalysis), whose
  /// parse `parsed` was given.
  SemanticModel run(const Node* program, const ParseResult* parsed = nullptr,
                    const PreviousAnalysis* previous = nullptr);
  /// True when a reused statement would have overspent a budget the previous run did not: the
  /// result is not to be used, and the analysis is run again without the previous one.
  bool abandoned() const { return abandoned_; }
  /// What the analysis knows of `name` where the program ends, after run(): its value when it
  /// is assigned on every path there, else nullptr. For tests that hold the constant folding
  /// to the generated Python (tests/unit/verifier_python_parity).
  const Value* finalValue(std::string_view name) const;

private:
  // --- state ---------------------------------------------------------------------------
  uint32_t varId(std::string_view name);
  void set(uint32_t var, VarState state);
  Delta capture(size_t base);
  /// True the first time `var` is seen since the last ++sightings_: capture() and joinInto()
  /// collect each variable once without a set per call.
  bool firstSight(uint32_t var);
  void rollback(size_t base);
  /// `before` is what had run when the if or loop whose paths join began: a command that runs
  /// on some of the paths only is explained by one path that lacks it (CommandState::missing).
  void joinInto(size_t base, const std::vector<Delta>& paths, const CommandState& before);
  /// "in the 'else' branch on line 5": the path, in the words of a prerequisite message.
  std::string describe(const MissingPath& path) const;
  uint64_t bit(uint16_t command) const { return command < 64 ? 1ULL << command : 0; }

  /// Adds the names on the lines of lexical and syntax errors to readAnywhere_, including the
  /// `{name}`s of an f-string: the tree may have lost them, the tokens have not.
  void readNamesOnErrorLines(const ParseResult& parsed);

  // --- the top level and its checkpoints (incremental.cpp) ---------------------------------
  /// The program's statements, as block() at depth 0, keeping a checkpoint after each and
  /// reusing `previous`'s where the state and the statement are the same.
  void topLevel(const Node* program, const ParseResult* parsed, const PreviousAnalysis* previous);
  /// Analyses one top-level statement (`reportedHere`: an M102 was reported for the dead run).
  void freshStatement(const Node* s, bool& reportedHere);
  /// Takes over statement `k` of `old`, moved by `edit`; false (nothing changed) when one of
  /// its positions is inside the edit.
  bool replayStatement(const Checkpoints& old, size_t k, const EditMap& edit, bool& reportedHere);
  void beginCheckpoint();
  void endCheckpoint(TextRange range, bool reportedHere);
  /// The variable of this analysis for variable `var` of `old`, created on first use.
  uint32_t mappedVar(const Checkpoints& old, uint32_t var);
  /// `var` is used by the statement being analysed: the first time, in its touched list.
  void touch(uint32_t var);
  /// A top-level statement sets `var` to `state`: kept in its checkpoint.
  void recordWrite(uint32_t var, const VarState& state);
  /// A Name the reporting pass recorded, kept in the statement's checkpoint.
  void recordFact(uint32_t var, TextRange range, Type type, bool definition);
  void recordClean(uint32_t var);
  void recordGuess(std::string_view name);
  void recordDiagnostic(const Diagnostic& d);
  // Comparing the state with the previous run's since the boundary where they were last equal.
  void resetComparison();
  void sizeComparison();
  const VarState& previousState(uint32_t var) const;
  void compareVar(uint32_t var);
  /// Moves the previous run's state over old statement k's writes; false when it cannot be
  /// compared (a variable this run does not have, a position inside the edit).
  bool advancePrevious(const Checkpoints& old, size_t k, const EditMap& edit);
  bool sameCommandState(const Checkpoints& old, size_t boundary, const EditMap& edit,
                        bool reportedHere) const;
  /// Where a variable's name lives after the run: this text, or the pool.
  void settleNames();

  // --- walking -------------------------------------------------------------------------
  void block(const Node* block, size_t depth);
  /// M102 on `s`, the first of a run of statements that can never run (one per run).
  void reportUnreachable(const Node* s);
  void statement(const Node* s, size_t depth);
  void assign(const Node* target, Value value, bool poisoned);
  void command(const Node* c);
  /// `command` has run on every path here.
  void ran(uint16_t command);
  void ifStatement(const Node* s, size_t depth);
  void loop(const Node* s, size_t depth);
  void loopBody(const Node* s, size_t depth, const Value& element);

  // --- expressions ---------------------------------------------------------------------
  Value evaluate(const Node* e);
  Value evaluateDeep(const Node* e);
  Value evaluateNode(const Node* e, std::span<const Value> operands);
  Value name(const Node* e);
  /// M001 for the name `e`, never assigned anywhere: a did-you-mean, or what RCL writes
  /// instead (True for true, a quoted name for an object).
  Diagnostic undeclared(const Node* e);
  Value unary(const Node* e, const Value& operand);
  Value binary(const Node* e, const Value& lhs, const Value& rhs);
  Value index(const Node* e, const Value& base, const Value& at);
  /// What to say about `a + b` that mixes a string with something else.
  std::string addHint(const Node* e, const Type& a, const Type& b) const;
  /// What to say about `a < b` that is not two numbers.
  std::string compareHint(const Node* e, const Type& a, const Type& b) const;
  /// `say "n = " + n` as 'say "n = "; say n;': the + chain's parts, said one after the other.
  std::string sayParts(const Node* chain) const;
  /// True when `e` is sayChain_ or an Add on its left spine (the chain as written).
  bool onSayChain(const Node* e) const;
  void checkArgument(const Node* c, const CommandInfo& info, size_t index, const Node* arg,
                     const Value& value);
  /// A constant argument out of its range (M004): `c` is the command, `where` the argument (or
  /// the tuple element) holding `value`.
  void checkRange(const Node* c, const Node* where, const CommandInfo& info, const CommandArg& arg,
                  double value, bool literal);

  // --- fix-its (fixes.cpp) ---------------------------------------------------------------
  /// The statement's range with its ';'.
  TextRange withSemicolon(const Node* statement) const;
  /// Removes a statement of currentBlock_ (its whole line when it is alone there), or replaces
  /// it with 'pass;' when it is the block's only statement. `what` names it in the title.
  FixIt removeStatement(const Node* statement, const std::string& what) const;

  /// A diagnostic not yet kept, for callers that add fix-its or related places before keep().
  Diagnostic diagnostic(std::string_view code, TextRange range, std::string message,
                        std::string hint, Severity severity = Severity::Error) const;
  /// Into the cap (kMaxSemanticDiagnostics), unless this is a quiet pass.
  void keep(Diagnostic d);
  void report(std::string_view code, TextRange range, std::string message, std::string hint,
              Severity severity = Severity::Error);
  /// The names assigned anywhere, sorted: the did-you-mean candidates, built once.
  const std::vector<std::string>& assignedNames();
  std::string text(const Node* n) const { return std::string(source_.slice(n->range)); }
  uint32_t line(uint32_t offset) const { return source_.lineColumn(offset).line; }

  const SourceText& source_;
  const CommandTable& commands_;
  bool warnings_;
  SemanticModel model_;
  DiagnosticCap kept_{kMaxSemanticDiagnostics};

  struct WorkItem {
    const Node* node;
    bool expanded;
  };
  std::vector<WorkItem> workStack_; // evaluateDeep()'s, kept between expressions
  std::vector<Value> valueStack_;
  /// Levels evaluate() recurses before handing the rest to evaluateDeep(): far below what any
  /// stack holds, far above what real expressions nest.
  static constexpr size_t kRecursiveEvaluationDepth = 64;
  size_t evaluationDepth_ = 0;
  ValueStore store_;

  std::unordered_map<std::string_view, uint32_t> ids_;
  std::vector<VarState> vars_;
  std::vector<std::pair<uint32_t, VarState>> log_;
  std::vector<uint32_t> seen_; // per variable: the sightings_ count it was last seen at
  uint32_t sightings_ = 0;
  size_t openScopes_ = 0; // arms and loop bodies being analysed, which roll the log back
  CommandState ran_;
  std::unordered_set<std::string_view> assignedAnywhere_;
  std::vector<std::string> assignedNames_; // sorted, built on the first undeclared use
  bool assignedNamesBuilt_ = false;
  size_t spellingBudget_ = kMaxSpellingComparisons; // did-you-mean comparisons left
  std::vector<bool> cleanlyDefined_;                // assigned by a statement without errors
  std::unordered_set<std::string_view> readAnywhere_;
  std::vector<Loop> loops_;
  const Node* currentBlock_ = nullptr; // the block whose statement is being analysed
  /// The argument of a command that takes any value (say), while it is a + chain being
  /// evaluated, and that command: a string + number in it is fixed by saying the parts.
  const Node* sayChain_ = nullptr;
  const Node* sayCommand_ = nullptr;
  /// The argument being evaluated when it must be a string (grasp cup): an undeclared name
  /// there is fixed by quoting it.
  const Node* stringArgument_ = nullptr;
  const Node* argumentOf_ = nullptr; // the command whose argument is being evaluated
  bool alive_ = true;
  bool reporting_ = true;

  // --- checkpoints (incremental.cpp) ---------------------------------------------------------
  std::shared_ptr<Checkpoints> out_; // being built, or null
  bool inStatement_ = false;         // a top-level statement is being analysed or reused
  bool checkpointsUsable_ = true;    // no budget ran out: the next analysis may reuse them
  bool abandoned_ = false;
  bool comparing_ = false;             // there is a previous run to compare the state with
  mutable bool mentionsLines_ = false; // a message of this statement names a line
  uint32_t statementNumber_ = 0;       // 1 + the index of the statement being analysed
  std::vector<uint32_t> touchMark_;    // per variable: the statementNumber_ it was last used in
  size_t statementSpellingStart_ = 0;
  size_t statementStoreStart_ = 0;
  std::vector<uint32_t> oldToNew_; // the previous run's variables to this run's
  // Since the boundary where the states were last equal (epoch_): per variable, the previous
  // run's state where it differs from the value at that boundary (shadow_), this run's value at
  // that boundary before this run wrote it (saved_), and whether the two runs differ now.
  uint32_t epoch_ = 1;
  std::vector<uint32_t> shadowEpoch_, savedEpoch_, differsEpoch_;
  std::vector<VarState> shadow_, saved_;
  size_t differing_ = 0;
};

} // namespace rcl::sema
