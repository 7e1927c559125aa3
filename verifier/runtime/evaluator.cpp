#include "runtime/evaluator.h"

#include "runtime/command_behaviour.h"
#include "sema/types.h"
#include "support/enum_names.h"
#include "values/python_ops.h"

namespace rcl::verifier {

namespace {

using Kind = RuntimeValue::Kind;

/// What kind of value `v` is, as an error names it ("a number").
std::string kindName(const RuntimeValue& v) {
  static constexpr std::string_view kNames[] = {"an unknown value", "a number", "a string",
                                                "a bool",           "a tuple",  "a list"};
  return std::string(enumName<Kind::List>(v.kind(), kNames));
}

class Evaluator {
public:
  explicit Evaluator(const EvaluationContext& context) : context_(context) {}

  // Expressions are evaluated recursively, with a depth guard: a program that checks clean
  // may still nest an expression 100 000 deep (`not not ... True`), and the verifier runs
  // inside the language server too, where a stack overflow would take the editor's server
  // down. Past kMaxEvaluationDepth the evaluation fails with a message instead (R012).
  Evaluation eval(const Node* node) {
    if (node == nullptr || node->hasError()) {
      return unknown(node, "the expression holds an error");
    }
    if (depth_ >= kMaxEvaluationDepth) {
      Evaluation e =
          fail(node, "the expression is nested more than " + std::to_string(kMaxEvaluationDepth) +
                         " levels deep, more than the verifier evaluates");
      e.error->hint = "split it into several assignments, each nesting less deeply";
      return e;
    }
    ++depth_;
    Evaluation result = dispatch(node);
    --depth_;
    return result;
  }

private:
  // 256 levels: no real program nests an expression nearly that deep, and each level's frames
  // (several Evaluation values) are large enough under ASan that 2000 overflowed 8 MB.
  static constexpr int kMaxEvaluationDepth = 256;
  int depth_ = 0;

  Evaluation dispatch(const Node* node) {
    switch (node->kind) {
    case NodeKind::Number:
      return known(RuntimeValue::number(node->number));
    case NodeKind::Bool:
      return known(RuntimeValue::boolean(node->number != 0));
    case NodeKind::String:
      return known(RuntimeValue::string(std::string(node->text)));
    case NodeKind::Name:
      return name(node);
    case NodeKind::Tuple:
    case NodeKind::List:
      return sequence(node);
    case NodeKind::Unary:
      return unary(node);
    case NodeKind::Binary:
      return binary(node);
    case NodeKind::Index:
      return index(node);
    case NodeKind::Query:
      return query(node);
    default:
      return unknown(node, "the expression cannot be evaluated");
    }
  }

  static Evaluation known(RuntimeValue value) {
    Evaluation e;
    e.value = std::move(value);
    return e;
  }
  static Evaluation unknown(const Node* node, std::string because) {
    Evaluation e;
    e.unknownBecause = std::move(because);
    if (node != nullptr) {
      e.unknownAt = node->range;
    }
    return e;
  }
  static Evaluation fail(const Node* node, std::string message,
                         std::optional<python::Error> raises = std::nullopt) {
    Evaluation e;
    e.error = EvaluationError{node->range, std::move(message), {}, raises};
    return e;
  }

  Evaluation name(const Node* node) {
    const auto& vars = *context_.variables;
    const auto it = vars.find(node->text);
    if (it == vars.end()) {
      return unknown(node, "'" + std::string(node->text) + "' has no value yet");
    }
    if (!it->second.value.isKnown()) {
      std::string because = "'" + std::string(node->text) + "'";
      because += it->second.unknownOrigin.empty()
                     ? " is only known when the robot runs"
                     : " holds what " + it->second.unknownOrigin + " returns";
      return unknown(node, std::move(because));
    }
    return known(it->second.value);
  }

  /// The R012 for a value that would grow past kMaxRuntimeValueSize.
  /// `size` counts as RuntimeValue::size does; a string's message gives its bytes.
  static Evaluation tooLarge(const Node* node, Kind kind, size_t size) {
    const std::string what =
        kind == Kind::String
            ? "this string would be " + std::to_string(size - 1) + " bytes long"
            : "this " + std::string(kind == Kind::List ? "list" : "tuple") + " would hold " +
                  std::to_string(size - 1) + " values, counting those nested in it";
    Evaluation e = fail(node, what + ", more than the verifier evaluates (at most " +
                                  std::to_string(kMaxRuntimeValueSize - 1) + ")");
    e.error->hint = "keep strings and lists small: a value that doubles each time round a loop "
                    "outgrows any robot's memory";
    return e;
  }

  Evaluation sequence(const Node* node) {
    std::vector<RuntimeValue> elements;
    size_t size = 1;
    for (const Node* child : node->children) {
      Evaluation e = eval(child);
      if (!e.known()) {
        return e;
      }
      size += e.value.size();
      if (size > kMaxRuntimeValueSize) {
        return tooLarge(node, node->kind == NodeKind::Tuple ? Kind::Tuple : Kind::List, size);
      }
      elements.push_back(std::move(e.value));
    }
    return known(node->kind == NodeKind::Tuple ? RuntimeValue::tuple(std::move(elements))
                                               : RuntimeValue::list(std::move(elements)));
  }

  Evaluation unary(const Node* node) {
    Evaluation operand = eval(node->child(0));
    if (!operand.known()) {
      return operand;
    }
    python::Outcome result = python::unary(node->op, operand.value.view());
    if (result.failed()) {
      return fail(node,
                  "'" + std::string(toString(node->op)) + "' needs a number, but the value is " +
                      kindName(operand.value) + " (" + operand.value.describe() + ")",
                  result.error);
    }
    return known(valueOf(std::move(result), operand.value, operand.value));
  }

  Evaluation binary(const Node* node) {
    Evaluation lhs = eval(node->child(0));
    if (!lhs.known()) {
      return lhs;
    }
    // `and` / `or` short-circuit and yield an operand, as in Python.
    if (node->op == Op::And || node->op == Op::Or) {
      return python::decidedByLeft(node->op, lhs.value.view()) ? lhs : eval(node->child(1));
    }
    Evaluation rhs = eval(node->child(1));
    if (!rhs.known()) {
      return rhs;
    }
    const RuntimeValue& a = lhs.value;
    const RuntimeValue& b = rhs.value;
    if (node->op == Op::Add &&
        ((a.isString() && b.isString()) || (a.isSequence() && a.kind() == b.kind())) &&
        a.size() + b.size() > kMaxRuntimeValueSize) {
      return tooLarge(node, a.kind(), a.size() + b.size() - 1);
    }
    python::Outcome result = python::binary(node->op, a.view(), b.view());
    if (!result.failed()) {
      return known(valueOf(std::move(result), a, b));
    }
    const std::string op(toString(node->op));
    switch (result.error) {
    case python::Error::DivisionByZero:
      return fail(node,
                  "division by zero: the right operand of '" + op + "' is 0 when the robot runs",
                  result.error);
    case python::Error::SubstringType:
      return fail(node, "'" + op + "' on a string needs a string on the left, not " + kindName(a),
                  result.error);
    case python::Error::ContainerType:
      return fail(node,
                  "'" + op + "' needs a list or a string on the right, but the value is " +
                      kindName(b) + " (" + b.describe() + ")",
                  result.error);
    default:
      return fail(node,
                  "'" + op + "' cannot combine " + kindName(a) + " (" + a.describe() + ") and " +
                      kindName(b) + " (" + b.describe() + ")",
                  result.error);
    }
  }

  /// The value an operator's outcome names: a new one, or an operand or element of one.
  static RuntimeValue valueOf(python::Outcome result, const RuntimeValue& a,
                              const RuntimeValue& b) {
    using Form = python::Outcome::Form;
    switch (result.form) {
    case Form::Number:
      return RuntimeValue::number(result.number);
    case Form::Bool:
      return RuntimeValue::boolean(result.boolean);
    case Form::String:
      return RuntimeValue::string(std::move(result.text));
    case Form::Left:
      return a;
    case Form::Right:
      return b;
    case Form::Element:
      return a.elements()[result.element];
    case Form::Concatenation:
    case Form::Empty: {
      std::vector<RuntimeValue> all;
      if (result.form == Form::Concatenation) {
        all = a.elements();
        all.insert(all.end(), b.elements().begin(), b.elements().end());
      }
      return result.kind == python::Kind::List ? RuntimeValue::list(std::move(all))
                                               : RuntimeValue::tuple(std::move(all));
    }
    case Form::Error:
      break;
    }
    return RuntimeValue::unknown();
  }

  Evaluation index(const Node* node) {
    Evaluation base = eval(node->child(0));
    if (!base.known()) {
      return base;
    }
    Evaluation at = eval(node->child(1));
    if (!at.known()) {
      return at;
    }
    const RuntimeValue& b = base.value;
    python::Outcome result = python::subscript(b.view(), at.value.view());
    if (!result.failed()) {
      return known(valueOf(std::move(result), b, at.value));
    }
    switch (result.error) {
    case python::Error::IndexType:
      return fail(node, "an index must be a number, not " + kindName(at.value), result.error);
    case python::Error::IndexNotFinite:
      return fail(node,
                  "index " + formatNumber(at.value.asNumber()) +
                      " is not a whole number Python can use: int() of it fails when the robot "
                      "runs",
                  result.error);
    case python::Error::NotSubscriptable:
      return fail(node, "only a string, list, tuple or position can be indexed, not " + kindName(b),
                  result.error);
    default: {
      // int() truncates toward zero; a negative index counts from the end, as in Python.
      const double raw = at.value.isString() ? python::parseInt(at.value.asString()).value_or(0)
                                             : *python::truncateToInt(at.value.asNumber());
      const size_t size = b.isString() ? python::codePointCount(b.asString()) : b.elements().size();
      return fail(node,
                  "index " + formatNumber(raw) + " is out of range: " + b.describe() + " has " +
                      std::to_string(size) + " element" + (size == 1 ? "" : "s"),
                  result.error);
    }
    }
  }

  Evaluation query(const Node* node) {
    if (context_.queryResults != nullptr) {
      const auto it = context_.queryResults->find(node->range.begin);
      if (it != context_.queryResults->end()) {
        return known(it->second);
      }
    }
    const CommandInfo& info = context_.commands->at(node->command);
    const CommandBehaviour* behaviour = findCommandBehaviour(info.name);
    if (behaviour != nullptr && behaviour->predictAnswer != nullptr &&
        node->children.size() == info.args.size()) {
      std::vector<RuntimeValue> args;
      for (const Node* child : node->children) {
        Evaluation arg = eval(child);
        if (!arg.known()) {
          return arg;
        }
        args.push_back(std::move(arg.value));
      }
      PredictedAnswer predicted = behaviour->predictAnswer(args, *context_.detectedObjects);
      if (predicted.value) {
        return known(std::move(*predicted.value));
      }
      if (!predicted.unknownBecause.empty()) {
        Evaluation e = unknown(node, std::move(predicted.unknownBecause));
        e.pendingQuery = node;
        return e;
      }
    }
    Evaluation e = unknown(node, describeOrigin(node, context_) +
                                     " returns what the robot perceives when it runs");
    e.pendingQuery = node;
    return e;
  }

  const EvaluationContext& context_;
};

} // namespace

Evaluation evaluate(const Node* expression, const EvaluationContext& context) {
  return Evaluator(context).eval(expression);
}

std::string describeOrigin(const Node* query, const EvaluationContext& context) {
  std::string name = context.commands->at(query->command).name;
  if (context.source != nullptr) {
    name += " on line " + std::to_string(context.source->lineColumn(query->range.begin).line);
  }
  return name;
}

} // namespace rcl::verifier
