// rcl-fuzz-compile: any bytes through the whole compiler pipeline (lex, parse, CFG, semantic
// analysis, renderers, Python), with the invariants of compile_invariants.h.
#include "compile_invariants.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rcl::fuzz::checkCompilation({reinterpret_cast<const char*>(data), size});
  return 0;
}
