# The language server, bottom layer first. Each layer knows only the one below it:
# transport/ (JSON-RPC framing, no LSP semantics) → protocol adapter → analysis API.
add_subdirectory(transport)
