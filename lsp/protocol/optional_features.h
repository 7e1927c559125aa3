#pragma once
// Features whose analysis lives in files other engineers own (the formatter in
// compiler/format/, semantic tokens, folding ranges and document symbols in lsp/analysis/).
// Each is compiled in when its code exists (lsp/CMakeLists.txt defines RCL_LSP_WITH_*), and
// only then advertised.

#include "protocol/server_state.h"

namespace rcl::lsp {

void addOptionalCapabilities(Json& capabilities);
void addOptionalFeatureHandlers(HandlerTable& table);

} // namespace rcl::lsp
