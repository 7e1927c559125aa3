#include "values/python_ops.h"

#include "source/code_points.h"
#include "source/source_text.h"

#include <algorithm>
#include <cmath>

namespace rcl::python {

namespace {

bool holds(Op op, std::partial_ordering o) {
  switch (op) {
  case Op::Lt:
    return std::is_lt(o);
  case Op::Le:
    return std::is_lteq(o);
  case Op::Gt:
    return std::is_gt(o);
  case Op::Ge:
    return std::is_gteq(o);
  default:
    return false;
  }
}

/// `sequence * flag` (or `flag * sequence`): the sequence once or not at all.
Outcome repeat(const ValueView& sequence, bool once, Outcome::Form itself) {
  if (once) {
    return Outcome::of(itself);
  }
  if (sequence.kind == Kind::String) {
    return Outcome::ofString("");
  }
  Outcome out = Outcome::of(Outcome::Form::Empty);
  out.kind = sequence.kind;
  return out;
}

Outcome arithmeticOn(Op op, const ValueView& a, const ValueView& b) {
  if (op == Op::Add) {
    if (a.kind == Kind::String && b.kind == Kind::String) {
      std::string joined;
      joined.reserve(a.text.size() + b.text.size());
      joined.append(a.text).append(b.text);
      return Outcome::ofString(std::move(joined));
    }
    if (a.isSequence() && a.kind == b.kind) {
      Outcome out = Outcome::of(Outcome::Form::Concatenation);
      out.kind = a.kind;
      return out;
    }
  }
  if (op == Op::Mul) {
    const bool aRepeats = a.kind == Kind::String || a.isSequence();
    const bool bRepeats = b.kind == Kind::String || b.isSequence();
    if (aRepeats && b.kind == Kind::Bool) {
      return repeat(a, b.number != 0, Outcome::Form::Left);
    }
    if (bRepeats && a.kind == Kind::Bool) {
      return repeat(b, a.number != 0, Outcome::Form::Right);
    }
  }
  if (!a.isNumeric() || !b.isNumeric()) {
    return Outcome::failure(Error::OperandTypes);
  }
  const std::optional<double> value = arithmetic(op, a.number, b.number);
  return value ? Outcome::ofNumber(*value) : Outcome::failure(Error::DivisionByZero);
}

Outcome contains(Op op, const ValueView& item, const ValueView& container) {
  bool found = false;
  if (container.kind == Kind::String) {
    if (item.kind != Kind::String) {
      return Outcome::failure(Error::SubstringType);
    }
    // A byte search is a code-point search: UTF-8 never starts a sequence inside another.
    found = container.text.find(item.text) != std::string_view::npos;
  } else if (container.isSequence()) {
    for (size_t i = 0; i < container.elements.size() && !found; ++i) {
      found = equal(container.elements[i], item);
    }
  } else {
    return Outcome::failure(Error::ContainerType);
  }
  return Outcome::ofBool(op == Op::In ? found : !found);
}

} // namespace

Outcome Outcome::ofNumber(double value) {
  Outcome out = of(Form::Number);
  out.number = value;
  return out;
}

Outcome Outcome::ofBool(bool value) {
  Outcome out = of(Form::Bool);
  out.boolean = value;
  return out;
}

Outcome Outcome::ofString(std::string value) {
  Outcome out = of(Form::String);
  out.text = std::move(value);
  return out;
}

Outcome Outcome::of(Form form) {
  Outcome out;
  out.form = form;
  return out;
}

Outcome Outcome::failure(Error error) {
  Outcome out = of(Form::Error);
  out.error = error;
  return out;
}

bool truthy(const ValueView& value) {
  switch (value.kind) {
  case Kind::Number:
  case Kind::Bool:
    return value.number != 0; // NaN is true, as in Python
  case Kind::String:
    return !value.text.empty();
  case Kind::Tuple:
  case Kind::List:
    return value.elements.size() != 0;
  }
  return false;
}

bool equal(const ValueView& a, const ValueView& b) {
  if (a.isNumeric() || b.isNumeric()) {
    return a.isNumeric() && b.isNumeric() && a.number == b.number;
  }
  if (a.kind != b.kind) {
    return false; // [1] == (1,) is False
  }
  if (a.kind == Kind::String) {
    return a.text == b.text;
  }
  if (a.elements.size() != b.elements.size()) {
    return false;
  }
  for (size_t i = 0; i < a.elements.size(); ++i) {
    if (!equal(a.elements[i], b.elements[i])) {
      return false;
    }
  }
  return true;
}

std::optional<std::partial_ordering> order(const ValueView& a, const ValueView& b) {
  if (a.isNumeric() && b.isNumeric()) {
    return a.number <=> b.number;
  }
  if (a.kind == Kind::String && b.kind == Kind::String) {
    // Byte order is code-point order in UTF-8; char_traits compares bytes as unsigned.
    return a.text.compare(b.text) <=> 0;
  }
  if (a.isSequence() && a.kind == b.kind) {
    // Python: the first pair that is not equal decides with its own order.
    const size_t common = std::min(a.elements.size(), b.elements.size());
    for (size_t i = 0; i < common; ++i) {
      const ValueView x = a.elements[i];
      const ValueView y = b.elements[i];
      if (!equal(x, y)) {
        return order(x, y);
      }
    }
    return a.elements.size() <=> b.elements.size();
  }
  return std::nullopt;
}

Outcome unary(Op op, const ValueView& operand) {
  if (op == Op::Not) {
    return Outcome::ofBool(!truthy(operand));
  }
  if (!operand.isNumeric()) {
    return Outcome::failure(Error::OperandTypes);
  }
  // -False is the int 0, which has no sign.
  return Outcome::ofNumber(operand.kind == Kind::Bool && op == Op::Neg ? 0.0 - operand.number
                                                                       : sign(op, operand.number));
}

bool decidedByLeft(Op op, const ValueView& lhs) {
  return op == Op::And ? !truthy(lhs) : op == Op::Or && truthy(lhs);
}

Outcome binary(Op op, const ValueView& lhs, const ValueView& rhs) {
  switch (op) {
  case Op::Add:
  case Op::Sub:
  case Op::Mul:
  case Op::Div:
  case Op::Mod:
    return arithmeticOn(op, lhs, rhs);
  case Op::Eq:
    return Outcome::ofBool(equal(lhs, rhs));
  case Op::Ne:
    return Outcome::ofBool(!equal(lhs, rhs));
  case Op::Lt:
  case Op::Le:
  case Op::Gt:
  case Op::Ge: {
    if (lhs.isNumeric() && rhs.isNumeric()) {
      return Outcome::ofBool(compare(op, lhs.number, rhs.number));
    }
    const std::optional<std::partial_ordering> o = order(lhs, rhs);
    return o ? Outcome::ofBool(holds(op, *o)) : Outcome::failure(Error::OperandTypes);
  }
  case Op::In:
  case Op::NotIn:
    return contains(op, lhs, rhs);
  case Op::And:
  case Op::Or:
    return Outcome::of(decidedByLeft(op, lhs) ? Outcome::Form::Left : Outcome::Form::Right);
  default:
    return Outcome::failure(Error::OperandTypes);
  }
}

double remainder(double x, double y) {
  // CPython's float_rem.
  double mod = std::fmod(x, y);
  if (mod != 0) {
    if ((y < 0) != (mod < 0)) {
      mod += y; // the remainder takes the divisor's sign
    }
  } else {
    mod = std::copysign(0.0, y);
  }
  return mod;
}

std::optional<double> truncateToInt(double value) {
  if (!std::isfinite(value)) {
    return std::nullopt;
  }
  return std::trunc(value) + 0.0; // + 0.0: int(-0.5) is 0, not -0
}

std::optional<double> parseInt(std::string_view text) {
  const auto space = [](char c) { return c == ' ' || (c >= '\t' && c <= '\r'); };
  while (!text.empty() && space(text.front())) {
    text.remove_prefix(1);
  }
  while (!text.empty() && space(text.back())) {
    text.remove_suffix(1);
  }
  bool negative = false;
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) {
    negative = text.front() == '-';
    text.remove_prefix(1);
  }
  if (text.empty() || text.front() == '_' || text.back() == '_') {
    return std::nullopt;
  }
  double value = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '_') {
      if (text[i - 1] == '_') {
        return std::nullopt; // "1__0"
      }
      continue;
    }
    if (c < '0' || c > '9') {
      return std::nullopt;
    }
    value = value * 10 + (c - '0'); // past 2^53 inexact, but out of range for any sequence
  }
  return negative ? -value : value;
}

Outcome sequenceIndex(double index, size_t length) {
  const std::optional<double> whole = truncateToInt(index);
  if (!whole) {
    return Outcome::failure(Error::IndexNotFinite);
  }
  const double at = *whole < 0 ? *whole + static_cast<double>(length) : *whole;
  if (!(at >= 0 && at < static_cast<double>(length))) {
    return Outcome::failure(Error::IndexOutOfRange);
  }
  Outcome out = Outcome::of(Outcome::Form::Element);
  out.element = static_cast<size_t>(at);
  return out;
}

Outcome subscript(const ValueView& base, const ValueView& index) {
  // The generated `a[int(i)]` converts the index before it indexes: an index that int()
  // refuses fails first, whatever the base is.
  double raw = index.number;
  if (index.kind == Kind::String) {
    const std::optional<double> parsed = parseInt(index.text);
    if (!parsed) {
      return Outcome::failure(Error::IndexType);
    }
    raw = *parsed;
  } else if (!index.isNumeric()) {
    return Outcome::failure(Error::IndexType);
  } else if (!truncateToInt(raw)) {
    return Outcome::failure(Error::IndexNotFinite);
  }
  if (base.kind != Kind::String && !base.isSequence()) {
    return Outcome::failure(Error::NotSubscriptable);
  }
  const size_t length =
      base.kind == Kind::String ? codePointCount(base.text) : base.elements.size();
  Outcome at = sequenceIndex(raw, length);
  if (at.failed() || base.kind != Kind::String) {
    return at;
  }
  const size_t begin = codePointOffset(base.text, at.element);
  const uint32_t bytes = utf8SequenceLength(base.text, begin);
  return Outcome::ofString(std::string(base.text.substr(begin, bytes == 0 ? 1 : bytes)));
}

size_t codePointCount(std::string_view text) {
  size_t count = 0;
  for (size_t at = 0; at < text.size(); ++count) {
    const uint32_t length = utf8SequenceLength(text, at);
    at += length == 0 ? 1 : length;
  }
  return count;
}

} // namespace rcl::python
