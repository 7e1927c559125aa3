// rcl-mcp: RCL's tools for LLM agents over the Model Context Protocol (stdio transport: one
// JSON-RPC message per line). Logs go to standard error; standard output is the protocol.
#include "mcp/line_transport.h"
#include "mcp/mcp_server.h"
#include "transport/fd_stream.h"
#include "transport/logger.h"

#include <csignal>
#include <iostream>
#include <string_view>

#ifndef RCL_VERSION
#define RCL_VERSION "0.0.0"
#endif

int main(int argc, char** argv) {
  using namespace rcl::lsp;
  LogLevel level = LogLevel::Warning;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << "usage: rcl-mcp [--log=debug|info|warning|error] [--version]\n\n"
                   "Serves the tools rcl_check, rcl_verify, rcl_feedback and rcl_prompt over the "
                   "Model Context Protocol\non standard input and output (one JSON-RPC message "
                   "per line). See docs/mcp.md.\n";
      return 0;
    }
    if (arg == "--version") {
      std::cout << "rcl-mcp " << RCL_VERSION << "\n";
      return 0;
    }
    if (arg == "--log=debug") {
      level = LogLevel::Debug;
    } else if (arg == "--log=info") {
      level = LogLevel::Info;
    } else if (arg == "--log=warning") {
      level = LogLevel::Warning;
    } else if (arg == "--log=error") {
      level = LogLevel::Error;
    } else if (arg != "--stdio") {
      std::cerr << "rcl-mcp: unknown option '" << arg << "' (try --help)\n";
      return 2;
    }
  }
  std::signal(SIGPIPE, SIG_IGN); // a vanished client makes writes fail instead of killing us
  FdInputBuffer inBuffer(0);
  FdOutputBuffer outBuffer(1);
  std::istream in(&inBuffer);
  std::ostream out(&outBuffer);
  Logger log(level);
  LineTransport transport(in, out, log);
  mcp::McpServer server(transport, log, RCL_VERSION);
  const LoopExit exit = transport.loop(server);
  return exit == LoopExit::OutputFailed ? 1 : 0;
}
