#pragma once
// file:// URIs as editors send them, and the local paths they name.

#include <optional>
#include <string>
#include <string_view>

namespace rcl::lsp {

/// The local path of a file:// URI (percent-decoded), or nullopt for another scheme
/// (untitled:, vscode-notebook-cell:, ...).
std::optional<std::string> pathFromUri(std::string_view uri);
/// The file:// URI of an absolute path, percent-encoding what a URI needs.
std::string uriFromPath(std::string_view path);

} // namespace rcl::lsp
