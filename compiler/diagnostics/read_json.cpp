#include "diagnostics/read_json.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace rcl {

namespace {

using Json = nlohmann::ordered_json;

template <typename Enum, size_t N>
Enum named(const Json& json, const char* key, const Enum (&values)[N]) {
  const std::string name = json.at(key).get<std::string>();
  for (const Enum value : values) {
    if (toString(value) == name) {
      return value;
    }
  }
  throw std::runtime_error(std::string("unknown ") + key + " '" + name + "'");
}

TextRange rangeOf(const SourceText& source, const Json& json) {
  const uint32_t begin =
      source.offsetOf({json.at("line").get<uint32_t>(), json.at("column").get<uint32_t>()});
  const uint32_t end =
      source.offsetOf({json.at("endLine").get<uint32_t>(), json.at("endColumn").get<uint32_t>()});
  return {begin, std::max(begin, end)};
}

} // namespace

Diagnostic diagnosticFromJson(const SourceText& source, const Json& json) {
  static constexpr Phase kPhases[] = {Phase::Lexical, Phase::Syntactic, Phase::Semantic,
                                      Phase::Runtime};
  static constexpr Severity kSeverities[] = {Severity::Error, Severity::Warning, Severity::Info};
  Diagnostic d;
  d.phase = named(json, "phase", kPhases);
  d.severity = named(json, "severity", kSeverities);
  d.code = json.at("code").get<std::string>();
  d.range = rangeOf(source, json);
  d.message = json.at("message").get<std::string>();
  d.hint = json.value("hint", "");
  if (const auto fixes = json.find("fixes"); fixes != json.end()) {
    for (const Json& fix : *fixes) {
      d.fixes.push_back({fix.at("title").get<std::string>(), rangeOf(source, fix),
                         fix.at("newText").get<std::string>()});
    }
  }
  if (const auto related = json.find("related"); related != json.end()) {
    for (const Json& entry : *related) {
      d.related.push_back({rangeOf(source, entry), entry.at("message").get<std::string>()});
    }
  }
  d.unnecessary = json.value("unnecessary", false);
  return d;
}

} // namespace rcl
