#include "analysis/code_actions.h"

namespace rcl::lsp {

namespace {

bool overlaps(TextRange a, TextRange b) {
  return a.begin <= b.end && b.begin <= a.end;
}

} // namespace

std::vector<QuickFix> quickFixes(const Compilation& unit, TextRange range) {
  return quickFixes(unit.diagnostics(), range);
}

std::vector<QuickFix> quickFixes(const std::vector<Diagnostic>& diagnostics, TextRange range) {
  std::vector<QuickFix> fixes;
  for (const Diagnostic& diagnostic : diagnostics) {
    if (!overlaps(diagnostic.range, range)) {
      continue;
    }
    for (const FixIt& fix : diagnostic.fixes) {
      fixes.push_back({fix.title, &diagnostic, {fix}, diagnostic.fixes.size() == 1});
    }
  }
  return fixes;
}

} // namespace rcl::lsp
