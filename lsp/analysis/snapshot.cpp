#include "analysis/snapshot.h"

namespace rcl::lsp {

std::shared_ptr<const Snapshot> buildSnapshot(std::string uri, std::string path, int64_t version,
                                              std::string text,
                                              std::shared_ptr<const CommandTable> commands,
                                              bool warnings, const Snapshot* previous) {
  auto snapshot = std::make_shared<Snapshot>();
  snapshot->commands = std::move(commands);
  CompileOptions options;
  options.commands = snapshot->commands.get();
  options.warnings = warnings;
  snapshot->uri = std::move(uri);
  snapshot->version = version;
  const auto started = std::chrono::steady_clock::now();
  snapshot->compilation =
      std::make_unique<Compilation>(SourceText(std::move(path), std::move(text)), options,
                                    previous != nullptr ? previous->compilation.get() : nullptr);
  snapshot->buildTime = std::chrono::duration_cast<std::chrono::microseconds>(
      std::chrono::steady_clock::now() - started);
  return snapshot;
}

} // namespace rcl::lsp
