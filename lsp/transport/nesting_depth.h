#pragma once

#include <cstddef>
#include <string_view>

namespace rcl::lsp {

// True if `json` nests arrays and objects deeper than `maxDepth`. A linear scan that skips
// string literals; it does not validate. It runs before the JSON parser because code that walks
// parsed values recursively (nlohmann's dump(), copies, comparisons, our own visitors) would
// overflow the stack on input like 100 000 '['.
bool exceedsNestingDepth(std::string_view json, std::size_t maxDepth);

} // namespace rcl::lsp
