#pragma once
// Python code generation (shared/spec/world-and-runtime.md, "The generated Python"): an RCL
// program, or a segment the runtime verifier proved, becomes a Python 3 module that drives a
// `robot` object:
//
//   def run(robot):
//       robot.slam()
//       v_objs = robot.get_objects()
//       if "bottle" in v_objs:
//           robot.grasp("bottle")
//
// The module holds only `def run(robot):`, assignments to names, robot calls, if / while / for
// / break / continue / pass, arithmetic, comparisons, `and` / `or` / `not`, subscripts, tuple and
// list displays, constants, and `int(...)` as a subscript's index. No comments and no docstring,
// so nothing from the RCL text reaches the module except through a re-escaped literal.
//
// Decisions (the spec leaves them open):
// - Names. Every RCL variable `x` is `v_x`; generated temporaries are `_t1`, `_t2`, ... No RCL
//   name can produce a temporary, `robot` or `int`, nor a Python keyword (`v_class`).
// - Commands. One robot method per command, named as the command (the table's names, which must
//   be plain Python identifiers not starting with '_'), arguments in table order. A pose
//   command with one argument `goto p;` is `robot.goto(v_p[0], v_p[1], v_p[2])`; when the
//   argument is not a plain name it is evaluated once into a temporary first
//   (`_t1 = robot.get_position("cup")`), and a literal 3-tuple `goto (1, 2, 90);` passes its
//   elements directly. `slam;` is `robot.slam()`, a query is `robot.get_objects()`, ....
// - Indexing. RCL numbers are floats and Python sequences need int indices, so `a[i]` is
//   `a[int(i)]`, and `int` is allowed only in that position (the one call that is not the
//   robot's). int() truncates toward zero, so a non-integral index takes the element toward
//   zero; a negative one counts from the end, as in Python. A whole constant index is an int
//   literal: `a[0]`.
// - Numbers are Python floats spelt as repr() spells them (python_literals.h); booleans are
//   True / False; strings are re-escaped printable ASCII.
// - Precedence. Every unary and binary expression is parenthesised, so Python's precedence can
//   never differ from RCL's: `x = -a + b * c;` is `v_x = (-v_a) + (v_b * v_c)` (the outermost
//   pair is dropped where an expression stands alone: after `=`, as an argument, in a header).
// - Deep expressions. Python refuses more than 200 nested brackets and recurses on deep
//   trees, so a subexpression that would sit deeper than kMaxInlineDepth is computed into a
//   temporary first (`_t1 = <48 levels>` then `v_x = 1.0 + (... _t1 ...)`), about one
//   temporary per kMaxInlineDepth levels. Python's left-to-right order is kept: operands left
//   of a split one go to temporaries first unless they are leaves (constants and names, which
//   nothing can change in between). `and` / `or` keep their short-circuit: `a and <split b>`
//   is `_t1 = a`, then `if _t1:` b's statements and `_t1 = b`; nested right operands get a
//   guard temporary (`_t3 = (_t1 and _t2)`) so the guarded statements stay one level deep.
//   A `while` whose condition is split becomes `while True:` + the condition's statements +
//   `if (not c): break`, so the condition is computed before every test, after `continue`
//   too; an `elif` whose condition is split turns its if-chain into a flat sequence of `if`s
//   on "no arm taken yet" temporaries (nesting `else: if` would run out of indentation). An
//   if-chain of more than kMaxElifArms arms is emitted flat the same way: CPython nests each
//   `elif` in the previous arm's else, and its compiler runs out of recursion depth near 1500
//   arms ("maximum recursion depth exceeded during compilation").
// - Limits Python itself has: a program nesting blocks deeper than kMaxBlockDepth or loops
//   deeper than kMaxLoopDepth (CPython's 100 indentation levels and 20 nested loops,
//   codegen/python_limits.h) is refused rather than emitted as a module Python cannot compile.
// - Refusal. A tree with an error node or a flagged node anywhere (compound statements do not
//   inherit their children's flags, so the whole tree is walked), a block where a statement is
//   expected (an unexpected indent), a block with no statements (recovery's empty block),
//   `break` / `continue` outside a loop, or a malformed node is refused: the result carries the
//   first such node's range and a message, and no text.

#include "codegen/python_limits.h"
#include "grammar/command_table.h"
#include "parser/ast.h"
#include "source/source_text.h"

#include <cstddef>
#include <optional>
#include <span>
#include <string>

namespace rcl {

struct CodegenError {
  TextRange range;     // the node that could not be emitted
  std::string message; // "the program has syntax errors", "blocks nested deeper than ..."
};

struct CodegenResult {
  std::string python;                // the module; empty when refused
  std::optional<CodegenError> error; // set when refused

  bool ok() const { return !error.has_value(); }
};

/// Nesting depth of Python brackets and calls an expression may reach before it is split.
inline constexpr int kMaxInlineDepth = 48;
/// Longest `if` / `elif` chain emitted as one; longer chains become a flat sequence of `if`s.
inline constexpr size_t kMaxElifArms = 200;

/// The module for a whole program (a Program node).
CodegenResult emitPython(const Node* program, const SourceText& source,
                         const CommandTable& commands);

/// The module for a segment the runtime verifier proved: a straight list of simple statements
/// (Assign, Command, Pass), in order. Any other statement kind is refused. The segment is
/// emitted on its own, exactly like a program of those statements: a variable it reads that
/// an earlier segment assigned is a local of that earlier run(), so the executor must carry
/// such values across (the spec's `def run(robot):` contract has no place for them yet).
CodegenResult emitPythonSegment(std::span<const Node* const> statements, const SourceText& source,
                                const CommandTable& commands);

/// One step of a verified segment as the runtime verifier hands it over: a simple statement,
/// or the assignment of a value the verifier knows to an RCL variable (a `for` variable's
/// element in an unrolled loop, or a value an earlier segment's run() computed), given as a
/// Python literal made with python_literals.h.
struct SegmentStep {
  const Node* statement = nullptr; // Assign, Command or Pass; null for a binding
  std::string variable;            // binding: the RCL name (emitted with its prefix)
  std::string pythonValue;         // binding: a literal: "1.0", "\"cup\"", "[\"a\", \"b\"]"
};

/// The module for a segment of steps: like emitPythonSegment, with bindings emitted as
/// `v_name = <literal>`. A binding's name must be an RCL identifier and its value a literal
/// made by python_literals.h (or a list/tuple display of them); anything else is refused.
CodegenResult emitPythonSteps(std::span<const SegmentStep> steps, const SourceText& source,
                              const CommandTable& commands);

} // namespace rcl
