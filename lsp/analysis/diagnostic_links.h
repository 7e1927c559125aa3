#pragma once
// Where a diagnostic code is documented: its entry in docs/diagnostics.md, whose headings are
// the codes ("## S014"), so the anchor is the code in lower case.

#include <string>
#include <string_view>

namespace rcl::lsp {

/// `docsUri` + "#" + the code in lower case: ".../docs/diagnostics.md#s014".
std::string diagnosticDocsLink(std::string_view docsUri, std::string_view code);

} // namespace rcl::lsp
