#pragma once
// Reading typed fields out of YAML mappings with errors that name the file, the field path and
// the problem ("expected a number, got 'abc'"). Internal to world/: it exposes yaml-cpp.

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>
#include <yaml-cpp/yaml.h>

namespace rcl::verifier::detail {

/// Parses a YAML file (read with a size cap) and returns its top-level mapping. A syntax error
/// names the line; an empty file or a top level that is not a mapping is an error too.
YAML::Node loadYamlMapping(const std::filesystem::path& path, std::uintmax_t maxBytes);

/// How a value appears in "got ..." ('abc', a list, a mapping, nothing).
std::string describe(const YAML::Node& node);

/// 1-based line of a node, 0 when yaml-cpp does not know it.
int lineOf(const YAML::Node& node);

/// The fields of one YAML mapping. Field names in errors are `prefix.key` ("robot.arm.root").
/// Construction rejects a key given twice (yaml-cpp would silently keep one).
class Fields {
public:
  Fields(std::string file, const YAML::Node& mapping, std::string prefix);

  const std::string& file() const { return file_; }
  std::string path(std::string_view key) const;

  /// The node of a key, or nullopt when absent or null (`key:` / `key: ~`).
  std::optional<YAML::Node> find(std::string_view key) const;
  /// The node of a key that must be there.
  YAML::Node require(std::string_view key) const;
  /// Rejects keys outside `known` (a typo such as `vissible` must not be ignored).
  void rejectUnknown(std::initializer_list<std::string_view> known) const;

  double number(std::string_view key) const;
  double numberOr(std::string_view key, double fallback) const;
  double positiveNumber(std::string_view key) const;
  double nonNegativeNumberOr(std::string_view key, double fallback) const;
  bool boolean(std::string_view key, bool fallback) const; // true/false/yes/no or 0/1
  std::string text(std::string_view key) const;            // a non-empty scalar
  std::string textOr(std::string_view key, std::string fallback) const;
  /// A list of exactly `count` numbers; `shape` names them in errors ("[x, y, yaw]").
  std::vector<double> numbers(std::string_view key, std::size_t count,
                              std::string_view shape) const;

  [[noreturn]] void fail(std::string_view key, const std::string& problem,
                         const YAML::Node& at) const;

private:
  std::string file_;
  std::string prefix_;
  YAML::Node mapping_;
};

/// Converts a node to a finite number or throws naming `file` and `field`.
double toNumber(const YAML::Node& node, const std::string& file, const std::string& field,
                std::string_view expected = "a number");

} // namespace rcl::verifier::detail
