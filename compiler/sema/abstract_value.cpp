#include "sema/abstract_value.h"

namespace rcl {

Value join(const Value& a, const Value& b, ValueStore& store) {
  Value out;
  out.type = join(a.type, b.type);
  if (a.number == b.number) {
    out.number = a.number;
  }
  if (a.string == b.string) {
    out.string = a.string;
  }
  if (a.boolean == b.boolean) {
    out.boolean = a.boolean;
  }
  if (a.elements.size() == b.elements.size()) {
    if (std::equal(a.elements.begin(), a.elements.end(), b.elements.begin())) {
      out.elements = a.elements; // the usual case: nothing new to store
    } else {
      std::vector<std::optional<double>> elements;
      elements.reserve(a.elements.size());
      for (size_t i = 0; i < a.elements.size(); ++i) {
        elements.push_back(a.elements[i] == b.elements[i] ? a.elements[i] : std::nullopt);
      }
      out.elements = store.keep(std::move(elements));
    }
  }
  out.poisoned = a.poisoned || b.poisoned;
  return out;
}

} // namespace rcl
