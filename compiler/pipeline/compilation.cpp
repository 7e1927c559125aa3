#include "pipeline/compilation.h"

namespace rcl {

namespace {

bool reusable(const Compilation* previous, const CommandTable& commands) {
  return previous != nullptr && &previous->commands() == &commands;
}

ParseResult parseAfter(const SourceText& source, const CommandTable& commands,
                       const Compilation* previous) {
  if (!reusable(previous, commands)) {
    return parse(source, commands);
  }
  const PreviousParse before{previous->parse(), previous->source().text()};
  return parse(source, commands, &before);
}

SemanticModel analyseAfter(const SourceText& source, const ParseResult& parsed,
                           const CommandTable& commands, bool warnings,
                           const Compilation* previous) {
  if (!reusable(previous, commands)) {
    return analyse(source, parsed, commands, warnings);
  }
  const PreviousAnalysis before{previous->semantics(), previous->source()};
  return analyse(source, parsed, commands, warnings, &before);
}

} // namespace

Compilation::Compilation(SourceText source, CompileOptions options)
    : Compilation(std::move(source), options, nullptr) {}

Compilation::Compilation(SourceText source, CompileOptions options, const Compilation* previous)
    : source_(std::move(source)),
      commands_(options.commands ? options.commands : &CommandTable::builtin()),
      parse_(parseAfter(source_, *commands_, previous)),
      semantics_(analyseAfter(source_, parse_, *commands_, options.warnings, previous)) {
  // The previous parse's nodes it names do not outlive `previous`.
  parse_.copied.clear();
  parse_.copied.shrink_to_fit();
  // Every phase runs on every program (spec section 6); each skips what an earlier phase
  // already reported.
  DiagnosticCap cap(options.maxDiagnostics);
  for (const auto* list : {&parse_.diagnostics, &semantics_.diagnostics}) {
    for (const Diagnostic& d : *list) {
      if (options.warnings || d.severity != Severity::Warning) {
        cap.add(d);
      }
    }
  }
  omitted_ = cap.omitted();
  // The parser's and the analyser's own caps (kMaxSyntaxDiagnostics, kMaxSemanticDiagnostics).
  omitted_.errors += parse_.omittedErrors;
  omitted_ += semantics_.omitted; // analyse() was given options.warnings: it counted none
  diagnostics_ = cap.take();
}

const ControlFlowGraph& Compilation::cfg() const {
  std::call_once(cfgBuilt_, [this] {
    cfg_ = std::make_unique<ControlFlowGraph>(ControlFlowGraph::build(parse_.tree.root()));
  });
  return *cfg_;
}

} // namespace rcl
