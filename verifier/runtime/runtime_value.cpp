#include "runtime/runtime_value.h"

#include "sema/types.h"

namespace rcl::verifier {

namespace {

// describe() keeps messages to one line: a string is cut after this many bytes, a sequence
// after this many elements.
constexpr size_t kDescribedStringBytes = 60;
constexpr size_t kDescribedElements = 10;

} // namespace

RuntimeValue RuntimeValue::number(double value) {
  RuntimeValue v;
  v.kind_ = Kind::Number;
  v.number_ = value;
  return v;
}

RuntimeValue RuntimeValue::string(std::string value) {
  RuntimeValue v;
  v.kind_ = Kind::String;
  v.string_ = std::move(value);
  v.size_ = 1 + v.string_.size();
  return v;
}

RuntimeValue RuntimeValue::boolean(bool value) {
  RuntimeValue v;
  v.kind_ = Kind::Bool;
  v.number_ = value ? 1 : 0;
  return v;
}

RuntimeValue RuntimeValue::tuple(std::vector<RuntimeValue> elements) {
  RuntimeValue v = list(std::move(elements)); // the same sequence, read as a tuple
  v.kind_ = Kind::Tuple;
  return v;
}

RuntimeValue RuntimeValue::list(std::vector<RuntimeValue> elements) {
  RuntimeValue v;
  v.kind_ = Kind::List;
  v.elements_ = std::move(elements);
  for (const RuntimeValue& e : v.elements_) {
    v.size_ += e.size();
  }
  return v;
}

python::ValueView RuntimeValue::view() const {
  switch (kind_) {
  case Kind::Number:
    return python::ValueView::ofNumber(number_);
  case Kind::Bool:
    return python::ValueView::ofBool(number_ != 0);
  case Kind::String:
    return python::ValueView::ofString(string_);
  case Kind::Tuple:
  case Kind::List: {
    const auto at = [](const void* data, size_t i) {
      return (*static_cast<const std::vector<RuntimeValue>*>(data))[i].view();
    };
    return python::ValueView::ofSequence(kind_ == Kind::Tuple ? python::Kind::Tuple
                                                              : python::Kind::List,
                                         {&elements_, elements_.size(), at});
  }
  case Kind::Unknown:
    break;
  }
  return {}; // callers view known values only
}

bool RuntimeValue::truthy() const {
  return isKnown() && python::truthy(view());
}

bool RuntimeValue::holdsThreeNumbers() const {
  if (!isSequence() || elements_.size() != 3) {
    return false;
  }
  for (const RuntimeValue& e : elements_) {
    if (e.kind_ != Kind::Number && e.kind_ != Kind::Bool) {
      return false;
    }
  }
  return true;
}

bool operator==(const RuntimeValue& a, const RuntimeValue& b) {
  return a.isKnown() && b.isKnown() && python::equal(a.view(), b.view());
}

std::string RuntimeValue::describe() const {
  switch (kind_) {
  case Kind::Unknown:
    return "unknown";
  case Kind::Number:
    return formatNumber(number_);
  case Kind::Bool:
    return number_ != 0 ? "True" : "False";
  case Kind::String:
    if (string_.size() > kDescribedStringBytes) {
      return "\"" + string_.substr(0, kDescribedStringBytes) + "...\" (" +
             std::to_string(string_.size()) + " bytes)";
    }
    return "\"" + string_ + "\"";
  case Kind::Tuple:
  case Kind::List: {
    std::string out = kind_ == Kind::Tuple ? "(" : "[";
    for (size_t i = 0; i < elements_.size(); ++i) {
      if (i == kDescribedElements) {
        out += ", ... (" + std::to_string(elements_.size()) + " elements)";
        break;
      }
      out += (i ? ", " : "") + elements_[i].describe();
    }
    return out + (kind_ == Kind::Tuple ? ")" : "]");
  }
  }
  return "unknown";
}

} // namespace rcl::verifier
