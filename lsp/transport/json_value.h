#pragma once

// The transport's interfaces name JSON values without including the JSON library, which costs
// about two seconds per translation unit; code that builds or reads values includes
// <nlohmann/json.hpp> itself.
#include <nlohmann/json_fwd.hpp>

namespace rcl::lsp {
using Json = nlohmann::json;
} // namespace rcl::lsp
