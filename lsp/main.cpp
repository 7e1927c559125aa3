// rcl-lsp: the RCL language server, LSP 3.17 over standard input and output. Logs go to
// standard error only; standard output carries nothing but protocol messages.
#include "protocol/lsp_server.h"
#include "transport/fd_stream.h"
#include "transport/logger.h"
#include "transport/stream_transport.h"

#include <csignal>
#include <cstring>
#include <iostream>
#include <string_view>

#ifndef RCL_VERSION
#define RCL_VERSION "0.0.0"
#endif
#ifndef RCL_LSP_DOCS_URI
#define RCL_LSP_DOCS_URI ""
#endif

namespace {

constexpr std::string_view kHelp =
    "usage: rcl-lsp [options]\n"
    "\n"
    "The RCL language server: LSP 3.17 over standard input and output.\n"
    "\n"
    "options:\n"
    "  --stdio                 talk over standard input and output (the default; accepted for\n"
    "                          editors that pass it)\n"
    "  --input-style=delimited read JSON messages separated by '---' lines instead of\n"
    "                          Content-Length frames (hand-written test transcripts)\n"
    "  --log=LEVEL             debug, info (default), warning or error; logs go to stderr\n"
    "  --version               print the version and exit\n"
    "  --help                  print this help and exit\n"
    "\n"
    "Settings (initializationOptions or workspace/didChangeConfiguration, under \"rcl\"):\n"
    "  world         a world YAML (default: rcl-world.yaml found upward from the file)\n"
    "  warnings      report warnings (default true)\n"
    "  robotProfile  a command table in the format of grammar/commands.yaml\n"
    "  docsUri       where docs/diagnostics.md is, for the links of diagnostic codes\n";

bool parseLevel(std::string_view name, rcl::lsp::LogLevel& level) {
  using rcl::lsp::LogLevel;
  if (name == "debug") {
    level = LogLevel::Debug;
  } else if (name == "info") {
    level = LogLevel::Info;
  } else if (name == "warning") {
    level = LogLevel::Warning;
  } else if (name == "error") {
    level = LogLevel::Error;
  } else {
    return false;
  }
  return true;
}

} // namespace

int main(int argc, char** argv) {
  rcl::lsp::TransportOptions transportOptions;
  rcl::lsp::LogLevel level = rcl::lsp::LogLevel::Info;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--version") {
      std::cout << "rcl-lsp " << RCL_VERSION << "\n";
      return 0;
    }
    if (arg == "--help" || arg == "-h") {
      std::cout << kHelp;
      return 0;
    }
    if (arg == "--stdio") {
      continue;
    }
    if (arg == "--input-style=delimited") {
      transportOptions.inputStyle = rcl::lsp::InputStyle::Delimited;
      continue;
    }
    if (arg == "--input-style=standard") {
      continue;
    }
    if (arg.rfind("--log=", 0) == 0 && parseLevel(arg.substr(6), level)) {
      continue;
    }
    std::cerr << "rcl-lsp: unknown option '" << arg << "'; try --help\n";
    return 2;
  }
  // A client that goes away must make writes fail, not kill the server mid-message.
  std::signal(SIGPIPE, SIG_IGN);
  rcl::lsp::Logger log(level);
  rcl::lsp::FdInputBuffer inBuffer(0);
  rcl::lsp::FdOutputBuffer outBuffer(1);
  std::istream in(&inBuffer);
  std::ostream out(&outBuffer);
  rcl::lsp::StreamTransport transport(in, out, log, transportOptions);
  rcl::lsp::ServerOptions options;
  options.docsUri = RCL_LSP_DOCS_URI;
  return rcl::lsp::runServer(transport, log, options);
}
