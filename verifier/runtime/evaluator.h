#pragma once
// Evaluates RCL expressions over what the verifier knows, with the semantics the generated
// Python has (the robot runs Python): so `goto p;` is checked at the pose p really holds, and a
// branch is followed when its condition is known. Every operator's result comes from
// values/python_ops.h, the model sema's constant folding uses too; this file walks the tree,
// keeps unknowns unknown and words the errors.
//
// A value that only execution gives (get_objects, query_user, get_position of an object not yet
// detected, and anything computed from them) is Unknown, with the reason kept for the
// suspension message. A Python runtime error the program would raise on every run (an index out
// of range, a division by zero, `in` on a number) is an evaluation error.
#include "grammar/command_table.h"
#include "parser/ast.h"
#include "runtime/runtime_value.h"
#include "values/python_ops.h"
#include "world/world.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rcl::verifier {

/// A variable's value and, when unknown, where the unknown came from ("get_objects on line 3").
struct Binding {
  RuntimeValue value;
  std::string unknownOrigin;
};

/// Results of queries the robot evaluated at a suspension point, by the query node's source
/// offset; each is used once (a loop condition asks again on its next test).
using QueryResults = std::map<uint32_t, RuntimeValue>;

struct EvaluationContext {
  const std::map<std::string, Binding, std::less<>>* variables = nullptr;
  const QueryResults* queryResults = nullptr;
  const std::vector<WorldObject>* detectedObjects = nullptr;
  const CommandTable* commands = nullptr;
  const SourceText* source = nullptr;
};

struct EvaluationError {
  TextRange range;
  std::string message;
  std::string hint; // empty: the usual R012 hint (check the value before using it)
  /// What the generated Python raises here, by cause; empty when the error is the verifier's
  /// own limit (nesting depth, value size) or RCL's rule rather than a Python exception.
  std::optional<python::Error> raises;
};

struct Evaluation {
  RuntimeValue value;
  /// Unknown value: why ("'objs' holds what get_objects on line 3 returns").
  std::string unknownBecause;
  TextRange unknownAt;
  /// The query whose result is missing, when the unknown comes straight from one in this
  /// expression (`if "cup" in get_objects:`): execution must evaluate it before resuming.
  const Node* pendingQuery = nullptr;
  std::optional<EvaluationError> error;

  bool known() const { return !error && value.isKnown(); }
};

Evaluation evaluate(const Node* expression, const EvaluationContext& context);

/// What a query instruction yields before execution, for the origin text of an unknown
/// ("get_objects on line 3").
std::string describeOrigin(const Node* query, const EvaluationContext& context);

} // namespace rcl::verifier
