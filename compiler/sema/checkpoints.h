#pragma once
// What one analysis keeps at its top-level statement boundaries, so the analysis of the next
// version of the document (the language server, on every keystroke) can reuse the statements
// an edit did not reach (analyzer.h, PreviousAnalysis). Internal to compiler/sema.
//
// For each top-level statement: what it changed in the analysis state (the variables it wrote,
// what had run on every and on some path after it, whether the code after it is reachable) and
// everything it reported and recorded (diagnostics, definitions and uses with their types, the
// variables it defined cleanly, the names its did-you-mean took as read, the did-you-mean and
// constant-string budgets it spent). All of it is flat: one vector per kind of entry, each
// statement holding where its entries end, so keeping and carrying it costs no allocation per
// statement.
//
// Positions are byte offsets in the text this analysis ran on. The next analysis reads these
// while this one's compilation is still alive, so names and diagnostics may view into its text;
// the constants of the state (strings, tuples) live in a StringPool shared by every version of
// the document, because a reused statement's state is carried from version to version.

#include "diagnostics/diagnostic.h"
#include "sema/analysis.h"

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

namespace rcl::sema {

/// The constants the kept states view: append-only, shared by the analyses of one document's
/// versions (they run one after another, on one thread). Past kMaxPoolBytes the next analysis
/// starts afresh with a new pool, so a long editing session does not grow it without bound.
class StringPool {
public:
  std::string_view intern(std::string_view text);
  std::span<const std::optional<double>> intern(std::span<const std::optional<double>> tuple);
  /// A copy of `value` whose string and tuple constant live in this pool.
  Value intern(const Value& value);
  size_t bytes() const { return bytes_; }

  static constexpr size_t kMaxPoolBytes = size_t{8} << 20;

private:
  std::deque<std::string> strings_;
  std::unordered_set<std::string_view> index_;
  std::deque<std::vector<std::optional<double>>> tuples_;
  size_t bytes_ = 0;
};

/// A variable written at the top level: its state after the statement (`var` is this analysis's
/// variable index).
struct VarWrite {
  uint32_t var;
  VarState state;
};

/// A Name the analysis recorded: a definition (an assignment's or a for's target) or a use.
struct NameFact {
  uint32_t var;
  TextRange range;
  Type type;
  bool definition;
};

/// One top-level statement: where its entries end in each of Checkpoints' vectors (they begin
/// where the previous statement's end), and the state after it.
struct StatementCheckpoint {
  TextRange range; // the statement's node
  uint32_t touchedEnd = 0;
  uint32_t writesEnd = 0;
  uint32_t factsEnd = 0;
  uint32_t cleanEnd = 0;
  uint32_t guessesEnd = 0;
  uint32_t diagnosticsEnd = 0;
  uint32_t missingEnd = 0;
  uint64_t ranMust = 0; // CommandState after it; its `missing` is Checkpoints::missing
  uint64_t ranMay = 0;
  uint32_t spelling = 0;            // did-you-mean comparisons it made
  uint32_t storeBytes = 0;          // constant-string bytes it kept (ValueStore's budget)
  bool alive = true;                // after it: the code is reachable
  bool unreachableReported = false; // after it: an M102 was reported for the dead run
  bool mentionsLines = false;       // a message of it names a line ("the 'if' on line 5")
};

struct Checkpoints {
  const CommandTable* commands = nullptr;
  bool warnings = true;
  std::shared_ptr<StringPool> pool;
  std::vector<std::string_view> names; // per variable index
  /// The names assigned anywhere: the analysis of a statement depends on them (M001 or M002,
  /// the did-you-mean), so statements are reused only when the set is the same.
  std::unordered_set<std::string_view> assignedAnywhere;
  std::vector<StatementCheckpoint> statements;
  std::vector<uint32_t> touched; // per statement, the variables in the order it first used them
  std::vector<VarWrite> writes;
  std::vector<NameFact> facts;
  std::vector<uint32_t> clean;           // variables it assigned from a right side without errors
  std::vector<std::string_view> guesses; // names a did-you-mean of it took as read (in the pool)
  std::vector<Diagnostic> diagnostics;
  std::vector<std::pair<uint16_t, MissingPath>> missing;
};

} // namespace rcl::sema
