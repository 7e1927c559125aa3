#include "analysis/diagnostic_links.h"

#include <cctype>

namespace rcl::lsp {

std::string diagnosticDocsLink(std::string_view docsUri, std::string_view code) {
  std::string link(docsUri);
  link += '#';
  for (char c : code) {
    link += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return link;
}

} // namespace rcl::lsp
