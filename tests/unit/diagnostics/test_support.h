#pragma once
// Builders for diagnostics written by hand against small sources.

#include "diagnostics/diagnostic.h"
#include "source/source_text.h"

#include <stdexcept>
#include <string>
#include <string_view>

namespace rcl::test {

/// The byte range of the `nth` occurrence of `needle` in `source`.
inline TextRange rangeOf(const SourceText& source, std::string_view needle, size_t nth = 0) {
  size_t at = source.text().find(needle);
  for (size_t i = 0; i < nth && at != std::string::npos; ++i) {
    at = source.text().find(needle, at + 1);
  }
  if (at == std::string::npos) {
    throw std::invalid_argument("needle not in source: " + std::string(needle));
  }
  return {static_cast<uint32_t>(at), static_cast<uint32_t>(at + needle.size())};
}

/// The empty range right after the `nth` occurrence of `needle`.
inline TextRange after(const SourceText& source, std::string_view needle, size_t nth = 0) {
  const TextRange r = rangeOf(source, needle, nth);
  return {r.end, r.end};
}

inline Diagnostic makeDiagnostic(Phase phase, Severity severity, std::string code, TextRange range,
                                 std::string message, std::string hint = "") {
  Diagnostic d;
  d.phase = phase;
  d.severity = severity;
  d.code = std::move(code);
  d.range = range;
  d.message = std::move(message);
  d.hint = std::move(hint);
  return d;
}

inline Diagnostic error(std::string code, TextRange range, std::string message,
                        std::string hint = "", Phase phase = Phase::Syntactic) {
  return makeDiagnostic(phase, Severity::Error, std::move(code), range, std::move(message),
                        std::move(hint));
}

inline Diagnostic warning(std::string code, TextRange range, std::string message,
                          std::string hint = "") {
  return makeDiagnostic(Phase::Semantic, Severity::Warning, std::move(code), range,
                        std::move(message), std::move(hint));
}

} // namespace rcl::test
