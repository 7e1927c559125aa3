#pragma once
// Quick fixes: the compiler's own fix-its (diagnostics/diagnostic.h), offered for the
// diagnostics that touch the range the editor asks about. The compiler decides what the fix is
// (insert ';' or ':', the did-you-mean command or variable, insert 'slam;', clamp a constant);
// the server only carries it to the editor.

#include "pipeline/compilation.h"

#include <vector>

namespace rcl::lsp {

struct QuickFix {
  std::string title;
  const Diagnostic* diagnostic = nullptr; // the one it fixes, in the compilation's list
  std::vector<FixIt> edits;
  bool preferred = false; // the diagnostic's only fix
};

/// Fixes for every diagnostic that overlaps `range` (an empty range touching it counts).
std::vector<QuickFix> quickFixes(const Compilation& unit, TextRange range);
/// The same for another list of diagnostics of the document (the runtime verifier's).
std::vector<QuickFix> quickFixes(const std::vector<Diagnostic>& diagnostics, TextRange range);

} // namespace rcl::lsp
