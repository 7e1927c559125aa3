#pragma once
// One version of one document, compiled. A snapshot is immutable. A new version is compiled
// given the snapshot before it: its parse and its analysis reuse the top-level statements the
// edit did not touch (Compilation's incremental constructor; the analysis's state at each
// top-level statement boundary is kept in the compilation, compiler/sema/checkpoints.h), and the
// result is exactly what compiling the text from scratch gives, so nothing kept can go stale.

#include "pipeline/compilation.h"

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

namespace rcl::lsp {

struct Snapshot {
  std::string uri;
  int64_t version = 0;
  /// The command table the compilation points into (a robot profile), kept alive with it.
  std::shared_ptr<const CommandTable> commands;
  std::unique_ptr<Compilation> compilation; // never null
  std::chrono::microseconds buildTime{0};

  const Compilation& unit() const { return *compilation; }
  const SourceText& source() const { return compilation->source(); }
};

/// Compiles `text`; `path` names the file in diagnostics and LLM feedback. `commands` null
/// means the built-in table. `previous`, when given, is an earlier snapshot of the same document
/// whose parse may be reused (only read while this runs).
std::shared_ptr<const Snapshot> buildSnapshot(std::string uri, std::string path, int64_t version,
                                              std::string text,
                                              std::shared_ptr<const CommandTable> commands,
                                              bool warnings, const Snapshot* previous = nullptr);

} // namespace rcl::lsp
