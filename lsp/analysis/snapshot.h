#pragma once
// One version of one document, compiled. A snapshot is immutable and rebuilt from scratch on
// every change: the whole pipeline on a 10k-line program takes a few milliseconds (lsp/README.md
// has the measurement), so there is no incremental state that could go stale.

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
/// means the built-in table.
std::shared_ptr<const Snapshot> buildSnapshot(std::string uri, std::string path, int64_t version,
                                              std::string text,
                                              std::shared_ptr<const CommandTable> commands,
                                              bool warnings);

} // namespace rcl::lsp
