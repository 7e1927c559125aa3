#pragma once
// What the user configures: through initializationOptions and
// workspace/didChangeConfiguration (the protocol layer reads the JSON into this struct).

#include <string>

namespace rcl::lsp {

struct Settings {
  /// A world YAML for object-name completion and runtime verification; empty: look for an
  /// rcl-world.yaml in the document's folder and upward.
  std::string worldPath;
  /// Report warnings (unused variable, unreachable code, ...).
  bool warnings = true;
  /// A robot profile: a command table in the format of grammar/commands.yaml; empty: the
  /// built-in table.
  std::string robotProfile;
  /// Where docs/diagnostics.md is; diagnostics link to "<docsUri>#<code>".
  std::string docsUri;
};

} // namespace rcl::lsp
