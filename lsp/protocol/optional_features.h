#pragma once
// Formatting, semantic tokens, folding ranges and document symbols: the features built on the
// formatter (compiler/format/) and on lsp/analysis's rcl_lsp_ide, advertised and dispatched
// here.

#include "protocol/server_state.h"

namespace rcl::lsp {

void addOptionalFeatureHandlers(HandlerTable& table);

} // namespace rcl::lsp
