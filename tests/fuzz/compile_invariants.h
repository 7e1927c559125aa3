#pragma once
// What must hold for every text the compiler is given, however hostile (issue 8): the whole
// pipeline runs, every diagnostic's ranges lie inside the document, the list is sorted, the
// renderers and the CFG exporters produce valid JSON, the CFG's edges are consistent, and a
// program that checks clean compiles to a printable-ASCII Python module. A broken invariant
// aborts, so libFuzzer reports it like a crash. Shared by rcl-fuzz-compile and rcl-fuzz-mutate.

#include <string_view>

namespace rcl::fuzz {

void checkCompilation(std::string_view text);

} // namespace rcl::fuzz
