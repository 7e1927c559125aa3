#pragma once
// What the analysis knows of a value: always a type, sometimes a constant.
//
// The analysis copies values constantly (a variable's state is saved on every assignment in a
// branch, read on every use, joined at every merge), so a Value is trivially copyable: its
// string and tuple constants are views, into the syntax tree (literals) or into a ValueStore
// that the analysis owns (concatenations, tuples). Copying one never allocates.

#include "sema/types.h"

#include <algorithm>
#include <deque>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rcl {

/// The longest string constant the analysis tracks. A longer concatenation is a string of
/// unknown value: `s = s + s;` forty times would otherwise build 2^40 bytes in the editor.
inline constexpr size_t kMaxConstantStringBytes = 4096;

struct Value {
  Type type;
  std::optional<double> number;
  std::optional<std::string_view> string;
  std::optional<bool> boolean;
  /// For a tuple: each element's constant, where known.
  std::span<const std::optional<double>> elements;
  /// The value came from an expression that holds an error already reported.
  bool poisoned = false;

  static Value unknown() { return {}; }
  bool isConstant() const { return number || string || boolean; }
  friend bool operator==(const Value& a, const Value& b) {
    return a.type == b.type && a.number == b.number && a.string == b.string &&
           a.boolean == b.boolean && a.poisoned == b.poisoned &&
           std::equal(a.elements.begin(), a.elements.end(), b.elements.begin(), b.elements.end());
  }
};

/// All the concatenated string constants one analysis keeps, in bytes. Nothing in the store is
/// freed before the analysis ends, so without a budget 300 000 lines of `t = s + s;` with a
/// 2 KB `s` would keep 1.2 GB; past it a concatenation is a string of unknown value.
inline constexpr size_t kMaxConstantStoreBytes = size_t{16} << 20;

/// Owns the constants Values view that are not in the syntax tree. Addresses stay stable
/// (deques), and nothing is freed before the analysis ends. Tuples grow with the analysis's
/// own work (one array per tuple expression evaluated or join that changes one); strings are
/// held to kMaxConstantStoreBytes.
class ValueStore {
public:
  /// The kept text, or nothing once the string budget is spent.
  std::optional<std::string_view> keep(std::string text) {
    if (text.size() > kMaxConstantStoreBytes - stringBytes_) {
      refused_ = true;
      return std::nullopt;
    }
    stringBytes_ += text.size();
    return strings_.emplace_back(std::move(text));
  }
  std::span<const std::optional<double>> keep(std::vector<std::optional<double>> elements) {
    return tuples_.emplace_back(std::move(elements));
  }

  /// The string bytes kept so far, and whether a string was ever refused.
  size_t stringBytes() const { return stringBytes_; }
  bool refused() const { return refused_; }
  /// Counts `bytes` as kept (what a statement reused from the previous analysis kept there);
  /// false when that overspends the budget.
  bool charge(size_t bytes) {
    if (bytes > kMaxConstantStoreBytes - stringBytes_) {
      return false;
    }
    stringBytes_ += bytes;
    return true;
  }

private:
  std::deque<std::string> strings_;
  size_t stringBytes_ = 0;
  bool refused_ = false;
  std::deque<std::vector<std::optional<double>>> tuples_;
};

/// Join for constant propagation: equal constants stay, different ones become non-constant.
Value join(const Value& a, const Value& b, ValueStore& store);

} // namespace rcl
