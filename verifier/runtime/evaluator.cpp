#include "runtime/evaluator.h"

#include "sema/types.h"

#include <cmath>

namespace rcl::verifier {

namespace {

using Kind = RuntimeValue::Kind;

bool numeric(const RuntimeValue& v) {
  return v.kind() == Kind::Number || v.kind() == Kind::Bool;
}

std::string kindName(const RuntimeValue& v) {
  switch (v.kind()) {
  case Kind::Number:
    return "a number";
  case Kind::String:
    return "a string";
  case Kind::Bool:
    return "a bool";
  case Kind::Tuple:
    return "a tuple";
  case Kind::List:
    return "a list";
  case Kind::Unknown:
    break;
  }
  return "an unknown value";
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
  static Evaluation fail(const Node* node, std::string message) {
    Evaluation e;
    e.error = EvaluationError{node->range, std::move(message), {}};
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
    if (node->op == Op::Not) {
      return known(RuntimeValue::boolean(!operand.value.truthy()));
    }
    if (!numeric(operand.value)) {
      return fail(node, "'" + std::string(toString(node->op)) +
                            "' needs a number, but the value is " + kindName(operand.value) + " (" +
                            operand.value.describe() + ")");
    }
    const double x = operand.value.asNumber();
    return known(RuntimeValue::number(node->op == Op::Neg ? -x : x));
  }

  Evaluation binary(const Node* node) {
    Evaluation lhs = eval(node->child(0));
    if (!lhs.known()) {
      return lhs;
    }
    // `and` / `or` short-circuit and yield an operand, as in Python.
    if (node->op == Op::And || node->op == Op::Or) {
      const bool decided = node->op == Op::And ? !lhs.value.truthy() : lhs.value.truthy();
      return decided ? lhs : eval(node->child(1));
    }
    Evaluation rhs = eval(node->child(1));
    if (!rhs.known()) {
      return rhs;
    }
    const RuntimeValue& a = lhs.value;
    const RuntimeValue& b = rhs.value;
    const std::string op(toString(node->op));
    switch (node->op) {
    case Op::Eq:
      return known(RuntimeValue::boolean(a == b));
    case Op::Ne:
      return known(RuntimeValue::boolean(!(a == b)));
    case Op::In:
    case Op::NotIn: {
      bool found = false;
      if (b.isString()) {
        if (!a.isString()) {
          return fail(node,
                      "'" + op + "' on a string needs a string on the left, not " + kindName(a));
        }
        found = b.asString().find(a.asString()) != std::string::npos;
      } else if (b.isSequence()) {
        for (const RuntimeValue& e : b.elements()) {
          found = found || e == a;
        }
      } else {
        return fail(node, "'" + op + "' needs a list or a string on the right, but the value is " +
                              kindName(b) + " (" + b.describe() + ")");
      }
      return known(RuntimeValue::boolean(node->op == Op::In ? found : !found));
    }
    case Op::Add:
      if (((a.isString() && b.isString()) || (a.isSequence() && a.kind() == b.kind())) &&
          a.size() + b.size() > kMaxRuntimeValueSize) {
        return tooLarge(node, a.kind(), a.size() + b.size() - 1);
      }
      if (a.isString() && b.isString()) {
        return known(RuntimeValue::string(a.asString() + b.asString()));
      }
      if (a.isSequence() && a.kind() == b.kind()) {
        std::vector<RuntimeValue> all = a.elements();
        all.insert(all.end(), b.elements().begin(), b.elements().end());
        return known(a.kind() == Kind::List ? RuntimeValue::list(std::move(all))
                                            : RuntimeValue::tuple(std::move(all)));
      }
      break;
    case Op::Lt:
    case Op::Le:
    case Op::Gt:
    case Op::Ge:
      if (a.isString() && b.isString()) {
        const int c = a.asString().compare(b.asString());
        return known(RuntimeValue::boolean(compare(node->op, c < 0 ? -1.0 : c > 0 ? 1.0 : 0.0, 0)));
      }
      break;
    default:
      break;
    }
    if (!numeric(a) || !numeric(b)) {
      return fail(node, "'" + op + "' cannot combine " + kindName(a) + " (" + a.describe() +
                            ") and " + kindName(b) + " (" + b.describe() + ")");
    }
    const double x = a.asNumber();
    const double y = b.asNumber();
    switch (node->op) {
    case Op::Add:
      return known(RuntimeValue::number(x + y));
    case Op::Sub:
      return known(RuntimeValue::number(x - y));
    case Op::Mul:
      return known(RuntimeValue::number(x * y));
    case Op::Div:
      if (y == 0) {
        return fail(node, "division by zero: the right operand of '/' is 0 when the robot runs");
      }
      return known(RuntimeValue::number(x / y));
    case Op::Mod: {
      if (y == 0) {
        return fail(node, "division by zero: the right operand of '%' is 0 when the robot runs");
      }
      double r = std::fmod(x, y);
      if (r != 0 && ((r < 0) != (y < 0))) {
        r += y; // Python: the result takes the divisor's sign
      }
      return known(RuntimeValue::number(r));
    }
    default:
      return known(RuntimeValue::boolean(compare(node->op, x, y)));
    }
  }

  static bool compare(Op op, double x, double y) {
    switch (op) {
    case Op::Lt:
      return x < y;
    case Op::Le:
      return x <= y;
    case Op::Gt:
      return x > y;
    case Op::Ge:
      return x >= y;
    default:
      return false;
    }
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
    if (!numeric(at.value)) {
      return fail(node, "an index must be a number, not " + kindName(at.value));
    }
    const RuntimeValue& b = base.value;
    const size_t size = b.isString() ? b.asString().size() : b.elements().size();
    if (!b.isString() && !b.isSequence()) {
      return fail(node,
                  "only a string, list, tuple or position can be indexed, not " + kindName(b));
    }
    // int() truncates toward zero; a negative index counts from the end, as in Python.
    const double raw = std::trunc(at.value.asNumber());
    const double i = raw < 0 ? raw + static_cast<double>(size) : raw;
    if (!(i >= 0 && i < static_cast<double>(size))) {
      return fail(node, "index " + formatNumber(raw) + " is out of range: " + b.describe() +
                            " has " + std::to_string(size) + " element" + (size == 1 ? "" : "s"));
    }
    const auto k = static_cast<size_t>(i);
    return known(b.isString() ? RuntimeValue::string(b.asString().substr(k, 1)) : b.elements()[k]);
  }

  Evaluation query(const Node* node) {
    if (context_.queryResults != nullptr) {
      const auto it = context_.queryResults->find(node->range.begin);
      if (it != context_.queryResults->end()) {
        return known(it->second);
      }
    }
    const CommandInfo& info = context_.commands->at(node->command);
    if (info.name == "get_position" && node->children.size() == 1) {
      Evaluation object = eval(node->child(0));
      if (!object.known()) {
        return object;
      }
      if (object.value.isString()) {
        for (const WorldObject& o : *context_.detectedObjects) {
          if (o.name == object.value.asString()) {
            return known(RuntimeValue::tuple(
                {RuntimeValue::number(o.x), RuntimeValue::number(o.y), RuntimeValue::number(o.z)}));
          }
        }
        Evaluation e = unknown(node, "'" + object.value.asString() +
                                         "' has not been detected yet, so its position is only "
                                         "known when the robot runs");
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
