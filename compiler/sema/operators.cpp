#include "diagnostics/codes.h"
#include "sema/analysis.h"
#include "values/python_ops.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace rcl::sema {

namespace {

/// The constant `v` holds, as values/python_ops.h reads it; nothing when it holds none (a
/// tuple counts only when every element is known).
std::optional<python::ValueView> constant(const Value& v) {
  switch (v.type.kind) {
  case ValueType::Number:
    return v.number ? std::optional(python::ValueView::ofNumber(*v.number)) : std::nullopt;
  case ValueType::String:
    return v.string ? std::optional(python::ValueView::ofString(*v.string)) : std::nullopt;
  case ValueType::Bool:
    return v.boolean ? std::optional(python::ValueView::ofBool(*v.boolean)) : std::nullopt;
  case ValueType::Tuple: {
    if (v.elements.empty() ||
        std::any_of(v.elements.begin(), v.elements.end(), [](const auto& e) { return !e; })) {
      return std::nullopt;
    }
    const auto at = [](const void* data, size_t i) {
      return python::ValueView::ofNumber(*static_cast<const std::optional<double>*>(data)[i]);
    };
    return python::ValueView::ofSequence(python::Kind::Tuple,
                                         {v.elements.data(), v.elements.size(), at});
  }
  default:
    return std::nullopt;
  }
}

} // namespace

bool Analyzer::onSayChain(const Node* e) const {
  for (const Node* n = sayChain_; n != nullptr && n->kind == NodeKind::Binary && n->op == Op::Add &&
                                  (n == sayChain_ || (n->flags & NodeParenthesized) == 0);
       n = n->child(0)) {
    if (n == e) {
      return true;
    }
  }
  return false;
}

std::string Analyzer::sayParts(const Node* chain) const {
  // The operands of the + chain in order (its left spine, as '+' groups to the left; a
  // parenthesised sum is one operand); adjacent string literals stay joined.
  std::vector<const Node*> leaves;
  const Node* n = chain;
  while (n->kind == NodeKind::Binary && n->op == Op::Add && n->children.size() == 2 &&
         (n == chain || (n->flags & NodeParenthesized) == 0)) {
    leaves.push_back(n->child(1));
    n = n->child(0);
  }
  leaves.push_back(n);
  std::reverse(leaves.begin(), leaves.end());
  const std::string& say = commands_.at(sayCommand_->command).name;
  std::string out;
  std::string group;
  for (size_t i = 0; i < leaves.size(); ++i) {
    const bool literal = leaves[i]->kind == NodeKind::String;
    const bool parenthesized = (leaves[i]->flags & NodeParenthesized) != 0;
    group += (group.empty() ? "" : " + ") +
             (parenthesized ? "(" + text(leaves[i]) + ")" : text(leaves[i]));
    const bool next = i + 1 < leaves.size() && literal && leaves[i + 1]->kind == NodeKind::String;
    if (!next) {
      out += (out.empty() ? "" : " ") + say + " " + group + ";";
      group.clear();
    }
  }
  return out;
}

std::string Analyzer::addHint(const Node* e, const Type& a, const Type& b) const {
  if (a.kind != ValueType::String && b.kind != ValueType::String) {
    return "";
  }
  // "count: " + n: Python's str(n) has no RCL form, but say takes any value.
  if (onSayChain(e)) {
    return "RCL cannot join text and " + (a.kind == ValueType::String ? b : a).describe() +
           "; say the parts one after the other: '" + sayParts(sayChain_) + "'";
  }
  if (a.kind == ValueType::List || b.kind == ValueType::List) {
    return "'+' cannot join text and a list";
  }
  return "RCL cannot join text and " + (a.kind == ValueType::String ? b : a).describe() +
         "; say the parts one after the other, e.g. 'say \"count:\"; say n;'";
}

std::string Analyzer::compareHint(const Node* e, const Type& a, const Type& b) const {
  if (a.kind == ValueType::String && b.kind == ValueType::String) {
    return "strings have no order in RCL; compare them with '==' or '!='";
  }
  if ((a.kind == ValueType::List && b.kind == ValueType::Number) ||
      (a.kind == ValueType::Number && b.kind == ValueType::List)) {
    // objs > 0 for len(objs) > 0: the list is meant to be non-empty.
    const Node* list = e->child(a.kind == ValueType::List ? 0 : 1);
    return "RCL has no len(); to test that a list is not empty write '" + text(list) + " != []'";
  }
  if (a.kind == ValueType::List || b.kind == ValueType::List) {
    return "to test whether a list holds a value use 'in', e.g. 'if \"cup\" in objs:'";
  }
  return "";
}

Value Analyzer::unary(const Node* e, const Value& v) {
  Value out;
  out.poisoned = v.poisoned;
  if (e->op == Op::Not) {
    out.type = Type::of(ValueType::Bool);
    if (const auto c = constant(v)) {
      out.boolean = python::unary(Op::Not, *c).boolean;
    }
    return out;
  }
  if (!v.type.isUnknown() && v.type.kind != ValueType::Number) {
    if (reporting_ && !v.poisoned) {
      report(codes::OperandType, e->range,
             "'" + std::string(toString(e->op)) + "' needs a number, got " + v.type.describe(), "");
    }
    out.poisoned = true;
    return out;
  }
  out.type = Type::of(ValueType::Number);
  if (v.number) {
    out.number = python::sign(e->op, *v.number);
  }
  return out;
}

Value Analyzer::binary(const Node* e, const Value& lhs, const Value& rhs) {
  Value out;
  out.poisoned = lhs.poisoned || rhs.poisoned;
  const Type& a = lhs.type;
  const Type& b = rhs.type;
  const bool unknown = a.isUnknown() || b.isUnknown();
  const std::string_view op = toString(e->op); // only messages use it: no string per operator
  auto mismatch = [&](const std::string& message, const std::string& hint) {
    if (reporting_ && !out.poisoned) {
      report(codes::OperandType, e->range, message, hint);
    }
    out.poisoned = true;
    out.type = Type::unknown();
    return out;
  };
  const bool numbers = a.kind == ValueType::Number && b.kind == ValueType::Number;
  switch (e->op) {
  case Op::Add:
    if (unknown) {
      out.type =
          a.isUnknown()
              ? (b.kind == ValueType::Number || b.kind == ValueType::String ? b : Type::unknown())
              : a;
      if (!(out.type.kind == ValueType::Number || out.type.kind == ValueType::String)) {
        out.type = Type::unknown();
      }
      return out;
    }
    if (numbers) {
      out.type = a;
      if (lhs.number && rhs.number) {
        out.number = python::arithmetic(Op::Add, *lhs.number, *rhs.number);
      }
      return out;
    }
    if (a.kind == ValueType::String && b.kind == ValueType::String) {
      out.type = a;
      if (lhs.string && rhs.string &&
          lhs.string->size() + rhs.string->size() <= kMaxConstantStringBytes) {
        python::Outcome joined = python::binary(Op::Add, python::ValueView::ofString(*lhs.string),
                                                python::ValueView::ofString(*rhs.string));
        out.string = store_.keep(std::move(joined.text));
      }
      return out;
    }
    if (reporting_ && !out.poisoned && onSayChain(e) &&
        (a.kind == ValueType::String || b.kind == ValueType::String)) {
      // The fix says the parts one after the other: say "n = "; say n;
      Diagnostic d = diagnostic(codes::OperandType, e->range,
                                "cannot add " + a.describe() + " and " + b.describe() +
                                    ": '+' adds two numbers or joins two strings",
                                addHint(e, a, b));
      d.fixes.push_back(
          {"Say the parts one after the other", withSemicolon(sayCommand_), sayParts(sayChain_)});
      keep(std::move(d));
      out.poisoned = true;
      out.type = Type::unknown();
      return out;
    }
    return mismatch("cannot add " + a.describe() + " and " + b.describe() +
                        ": '+' adds two numbers or joins two strings",
                    addHint(e, a, b));
  case Op::Sub:
  case Op::Mul:
  case Op::Div:
  case Op::Mod: {
    if (!unknown && !numbers) {
      return mismatch("'" + std::string(op) + "' needs two numbers, got " + a.describe() + " and " +
                          b.describe(),
                      "");
    }
    out.type = Type::of(ValueType::Number);
    // Python raises whatever the dividend is, so a known divisor is enough.
    if (rhs.number && python::dividesByZero(e->op, *rhs.number)) {
      if (reporting_) {
        report(codes::DivisionByZero, e->range,
               std::string(e->op == Op::Div ? "division" : "remainder") + " by zero: '" +
                   text(e->child(1)) + "' is always 0",
               "divide by a value that is never 0");
      }
      out.poisoned = true;
      return out;
    }
    if (lhs.number && rhs.number) {
      out.number = python::arithmetic(e->op, *lhs.number, *rhs.number);
    }
    return out;
  }
  case Op::Lt:
  case Op::Le:
  case Op::Gt:
  case Op::Ge:
    if (!unknown && !numbers) {
      return mismatch("'" + std::string(op) + "' compares two numbers, got " + a.describe() +
                          " and " + b.describe(),
                      compareHint(e, a, b));
    }
    out.type = Type::of(ValueType::Bool);
    if (lhs.number && rhs.number) {
      out.boolean = python::compare(e->op, *lhs.number, *rhs.number);
    }
    return out;
  case Op::Eq:
  case Op::Ne:
    out.type = Type::of(ValueType::Bool);
    if (const auto l = constant(lhs), r = constant(rhs); l && r) {
      out.boolean = python::binary(e->op, *l, *r).boolean;
    }
    return out;
  case Op::In:
  case Op::NotIn:
    out.type = Type::of(ValueType::Bool);
    if (!b.isUnknown() && b.kind != ValueType::List && b.kind != ValueType::String) {
      return mismatch("'" + std::string(op) + "' needs a list or a string on its right, got " +
                          b.describe(),
                      "look in a list, e.g. 'objs = get_objects;' then 'if \"cup\" in objs:'");
    }
    if (!a.isUnknown() && a.kind != ValueType::String) {
      return mismatch("'" + std::string(op) + "' looks for a string, got " + a.describe(),
                      "write the name in quotes, e.g. 'if \"cup\" in objs:'");
    }
    if (const auto l = constant(lhs), r = constant(rhs); l && r) {
      if (const python::Outcome found = python::binary(e->op, *l, *r); !found.failed()) {
        out.boolean = found.boolean;
      }
    }
    return out;
  case Op::And:
  case Op::Or:
    out.type = a == b ? a : Type::unknown();
    return out;
  default:
    return out;
  }
}

Value Analyzer::index(const Node* e, const Value& base, const Value& at) {
  Value out;
  out.poisoned = base.poisoned || at.poisoned;
  if (!at.type.isUnknown() && at.type.kind != ValueType::Number) {
    if (reporting_ && !at.poisoned) {
      report(codes::OperandType, e->child(1)->range,
             "an index must be a number, got " + at.type.describe(),
             "index with a number, e.g. '" + text(e->child(0)) + "[0]'");
    }
    out.poisoned = true;
    return out;
  }
  // Where the element is, for a known index into a sequence of known length; an index Python
  // refuses is reported at the index. `what()` names the sequence, built only for a report.
  // Only a string can be empty (a tuple holds two or more).
  const auto position = [&](size_t length, const auto& what) -> std::optional<size_t> {
    const python::Outcome found = python::sequenceIndex(*at.number, length);
    if (!found.failed()) {
      return found.element;
    }
    if (reporting_) {
      const std::string i = formatNumber(*at.number);
      report(codes::OperandType, e->child(1)->range,
             found.error == python::Error::IndexNotFinite
                 ? "index " + i + " is not a whole number Python can use: int() of it fails"
             : length == 0 ? "index " + i + " is out of range: the string is empty"
                           : "index " + i + " is out of range for " + what() + " (valid: 0 to " +
                                 std::to_string(length - 1) + ")",
             "");
    }
    out.poisoned = true;
    return std::nullopt;
  };
  switch (base.type.kind) {
  case ValueType::String:
    out.type = Type::of(ValueType::String);
    if (base.string && at.number) {
      // A string's elements are its code points, as in Python.
      const size_t length = python::codePointCount(*base.string);
      const auto what = [length] {
        return "a string of " + std::to_string(length) +
               (length == 1 ? " character" : " characters");
      };
      if (position(length, what)) {
        python::Outcome element = python::subscript(python::ValueView::ofString(*base.string),
                                                    python::ValueView::ofNumber(*at.number));
        out.string = store_.keep(std::move(element.text));
      }
    }
    break;
  case ValueType::List:
    out.type = base.type.elementType();
    break;
  case ValueType::Tuple:
  case ValueType::Position: {
    out.type = Type::of(ValueType::Number);
    // A literal tuple's elements give its length past Type's 255.
    const size_t length = base.type.kind == ValueType::Position ? 3
                          : base.elements.empty()               ? base.type.length
                                                                : base.elements.size();
    if (at.number) {
      const std::optional<size_t> i = position(length, [&] { return base.type.describe(); });
      if (i && *i < base.elements.size()) {
        out.number = base.elements[*i];
      }
    }
    break;
  }
  case ValueType::Unknown:
    break;
  default:
    if (reporting_ && !base.poisoned) {
      report(codes::OperandType, e->child(0)->range,
             "cannot index " + base.type.describe() +
                 ": only strings, lists, tuples and positions have elements",
             "");
    }
    out.poisoned = true;
    break;
  }
  return out;
}

} // namespace rcl::sema
