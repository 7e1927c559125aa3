#pragma once
// The table of `rclc eval` (docs/eval.md, "The table"), counted from the programs' records
// (record.h) and nothing else, so one run and a --merge of its shards give the same table.
//
// Every program lands in exactly one outcome, the first that applies:
//   not evaluated   the record has "error" (unreadable file)
//   lexical, syntax, semantic
//                   compile errors; the phase of the first error (the program is not run)
//   runtime         the closed loop ended with a runtime error; counted by its first code
//   stuck           the loop ended without completing and without an error (no progress, the
//                   round limit, a search budget exhausted)
//   completed       the loop completed in the simulator
// and, besides its outcome:
//   passed first time  it compiles and the first verification pass, from the world's start,
//                      found no error (what `rclc verify` would pass: complete, or suspended
//                      waiting for execution): the program would be handed to the robot as
//                      the LLM wrote it
//   suspended          some pass of the loop suspended (needs a value, an exploration, the
//                      step limit): verification took more than one round
//   explored           some pass planned exploration steps (I*) toward unknown space
//   collisions         motions that hit the truth map (verifier bugs; must stay 0)
//   environment changes (the table's "env stops")
//                      motions the simulator stopped short of an obstacle the robot's map
//                      showed free (furniture moved); summed over the programs, never a
//                      failure: the loop re-verified from the stop and the outcome says how
//                      that ended
//   minClearance       the smallest clearance margin to a known obstacle of any verified
//                      motion (the run's "minClearance", metres rounded down to the mm); unset
//                      when no motion had one within range (and for programs not run)
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace rcl::rclc {

struct EvalCounts {
  size_t programs = 0;
  size_t passedFirstTime = 0;
  size_t lexical = 0;
  size_t syntax = 0;
  size_t semantic = 0;
  size_t runtime = 0;
  std::map<std::string, size_t> runtimeByCode; // "R001" -> programs
  size_t stuck = 0;
  size_t notEvaluated = 0;
  size_t suspended = 0;
  size_t explored = 0;
  size_t completed = 0;
  size_t collisions = 0;
  size_t environmentChanges = 0;
  std::optional<double> minClearance; // metres; the smallest over the programs counted

  void add(const EvalCounts& other);
};

/// A program that did not complete, with its first diagnostic (or the loop's reason).
struct EvalFailure {
  std::string file;
  std::string outcome; // lexical, syntax, semantic, runtime, stuck, not evaluated
  std::optional<size_t> line, column;
  std::string code; // "" when there is no diagnostic (stuck, not evaluated)
  std::string message;
  std::optional<double> minClearance; // the run's, when it ran a motion near an obstacle
};

/// A program's smallest clearance margin, and the line of the motion that kept it.
struct EvalClearance {
  std::string file;
  std::optional<double> metres; // unset: no verified motion had a known obstacle in range
  std::optional<size_t> line;
};

class EvalSummary {
public:
  /// Counts one record. Throws std::invalid_argument naming the missing or mistyped field when
  /// the record is not one record.h describes (a --merge input).
  void add(const nlohmann::ordered_json& record);

  /// {"world", "programs", "total": counts, "models": [{"model", "total", "categories":
  /// [{"category", counts...}]}], "failing": [...], "clearance": [...]} (docs/eval.md,
  /// "--format json").
  nlohmann::ordered_json toJson() const;
  /// The table, the runtime failures by code, and the failing programs, for a person.
  std::string table() const;

  const EvalCounts& total() const { return total_; }

private:
  std::string clearanceLine() const;

  std::string world_;
  EvalCounts total_;
  std::map<std::string, std::map<std::string, EvalCounts>> rows_; // model -> category -> counts
  std::vector<EvalFailure> failing_;
  std::vector<EvalClearance> clearance_; // every program that ran, in record order
};

} // namespace rcl::rclc
