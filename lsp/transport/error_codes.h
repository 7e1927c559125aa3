#pragma once

namespace rcl::lsp {

// JSON-RPC 2.0 and LSP 3.17 error codes (`ErrorCodes` and `LSPErrorCodes` in the spec).
enum class ErrorCode : int {
  ParseError = -32700,
  InvalidRequest = -32600,
  MethodNotFound = -32601,
  InvalidParams = -32602,
  InternalError = -32603,
  ServerNotInitialized = -32002,
  UnknownErrorCode = -32001,
  RequestFailed = -32803,
  ServerCancelled = -32802,
  ContentModified = -32801,
  RequestCancelled = -32800,
};

} // namespace rcl::lsp
