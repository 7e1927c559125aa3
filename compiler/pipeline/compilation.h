#pragma once
// One compilation of one RCL text: every phase the compiler has, run in order, with all their
// diagnostics in one sorted list. The CLI, the language server and the verifier all start here,
// so they can never disagree about what a program means.
//
// The control-flow graph is built on first use of cfg(), once, safely from any thread: no
// diagnostic depends on it, so `rclc check` and the editor's diagnostics on each keystroke do
// not pay for it (it was 7 % of a keystroke); codegen's users, the verifier, `rclc cfg` and
// rcl.showCfg do.

#include "cfg/cfg.h"
#include "diagnostics/diagnostic.h"
#include "grammar/command_table.h"
#include "parser/parser.h"
#include "sema/analyzer.h"
#include "source/source_text.h"

#include <memory>
#include <mutex>
#include <vector>

namespace rcl {

struct CompileOptions {
  const CommandTable* commands = nullptr; // nullptr: the built-in table
  bool warnings = true;                   // report warnings (unused variable, ...)
  size_t maxDiagnostics =
      DiagnosticCap::kDefaultLimit; // more are counted, not kept (hostile input)
};

class Compilation {
public:
  Compilation(SourceText source, CompileOptions options = {});
  /// The same, parsing incrementally: the top-level statements `previous` (the compilation of
  /// the text before an edit) parsed and the edit left alone are reused (parser.h, PreviousParse).
  /// The result is the one the constructor above gives; `previous` is only read, and only
  /// during construction. It is ignored when it was compiled with another command table.
  Compilation(SourceText source, CompileOptions options, const Compilation* previous);

  const SourceText& source() const { return source_; }
  const CommandTable& commands() const { return *commands_; }
  const ParseResult& parse() const { return parse_; }
  const Node* program() const { return parse_.tree.root(); }
  const ControlFlowGraph& cfg() const;
  const SemanticModel& semantics() const { return semantics_; }
  /// All diagnostics of every phase, sorted by position.
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  /// Diagnostics beyond CompileOptions::maxDiagnostics, counted but not kept.
  const DiagnosticCounts& omitted() const { return omitted_; }
  bool hasErrors() const { return rcl::hasErrors(diagnostics_) || omitted_.errors > 0; }

private:
  SourceText source_;
  const CommandTable* commands_;
  ParseResult parse_;
  mutable std::once_flag cfgBuilt_;
  mutable std::unique_ptr<ControlFlowGraph> cfg_;
  SemanticModel semantics_;
  std::vector<Diagnostic> diagnostics_;
  DiagnosticCounts omitted_;
};

} // namespace rcl
