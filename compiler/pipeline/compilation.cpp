#include "pipeline/compilation.h"

namespace rcl {

Compilation::Compilation(SourceText source, CompileOptions options)
    : source_(std::move(source)),
      commands_(options.commands ? options.commands : &CommandTable::builtin()),
      parse_(rcl::parse(source_, *commands_)) {
  DiagnosticCap cap(options.maxDiagnostics);
  for (const Diagnostic& d : parse_.diagnostics) {
    if (options.warnings || d.severity != Severity::Warning) {
      cap.add(d);
    }
  }
  omitted_ = cap.omitted();
  diagnostics_ = cap.take();
}

} // namespace rcl
