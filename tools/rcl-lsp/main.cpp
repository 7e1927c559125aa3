// rcl-lsp: the RCL language server (lsp/), LSP 3.17 over standard input and output. Logs go to
// standard error only; standard output carries nothing but protocol messages.
#include "cli/cli.h"
#include "cli/log_level.h"
#include "protocol/lsp_server.h"
#include "server/uri.h"
#include "transport/fd_stream.h"
#include "transport/logger.h"
#include "transport/stream_transport.h"

#include <csignal>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

// RCL_DIAGNOSTICS_DOCS_URI, RCL_DOCS_FROM_BIN and RCL_PARTS_FROM_BIN come from CMake.
#if !defined(RCL_DIAGNOSTICS_DOCS_URI) || !defined(RCL_DOCS_FROM_BIN) ||                           \
    !defined(RCL_PARTS_FROM_BIN)
#error "tools/rcl-lsp/CMakeLists.txt defines the install layout's paths"
#endif

namespace {

/// The directory of this executable (/proc/self/exe), or empty when it cannot be read.
std::filesystem::path selfDirectory() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : self.parent_path();
}

/// rclc-world, which runs rcl.runtimeVerify's verification (server/runtime_verify.h): rclc's
/// part, found the way rclc finds it (tools/rclc/part.h), in the install layout's libexec/rcl
/// relative to this executable's bin (the build tree is laid out alike). Whether it is there is
/// checked when it is needed, and the command's error says where it was looked for.
std::string defaultWorldPart() {
  const std::filesystem::path bin = selfDirectory();
  if (bin.empty()) {
    return {};
  }
  return (bin / RCL_PARTS_FROM_BIN / "rclc-world").lexically_normal().string();
}

/// Where diagnostics' codes link to: RCL_DIAGNOSTICS_DOCS_URI when the build names a place, else
/// docs/diagnostics.md where the install (or the build tree, laid out alike) put it beside this
/// executable. Empty when neither exists, so the server sends no link rather than a dead one.
std::string defaultDocsUri() {
  if (const std::string configured = RCL_DIAGNOSTICS_DOCS_URI; !configured.empty()) {
    return configured;
  }
  const std::filesystem::path bin = selfDirectory();
  if (bin.empty()) {
    return {};
  }
  std::error_code error;
  const std::filesystem::path page =
      (bin / RCL_DOCS_FROM_BIN / "diagnostics.md").lexically_normal();
  if (!std::filesystem::is_regular_file(page, error)) {
    return {};
  }
  return rcl::lsp::uriFromPath(page.string());
}

} // namespace

int main(int argc, char** argv) {
  using namespace rcl::lsp;
  const auto app = rcl::cli::makeApp(
      "The RCL language server: LSP 3.17 over standard input and output.", "rcl-lsp");
  bool stdio = true; // the only transport: the flag changes nothing
  app->add_flag("--stdio", stdio,
                "Talk over standard input and output (the default; accepted for editors that "
                "pass it)");
  std::string inputStyle = "standard";
  app->add_option("--input-style", inputStyle,
                  "delimited: read JSON messages separated by '---' lines instead of "
                  "Content-Length frames (hand-written test transcripts)")
      ->check(CLI::IsMember({"standard", "delimited"}))
      ->capture_default_str();
  std::string level = "info";
  rcl::cli::addLogOption(*app, level);
  app->footer("Settings (initializationOptions or workspace/didChangeConfiguration, under "
              "\"rcl\"):\n"
              "  world         a world YAML (default: rcl-world.yaml found upward from the file)\n"
              "  warnings      report warnings (default true)\n"
              "  robotProfile  a command table in the format of grammar/commands.yaml\n"
              "  docsUri       where docs/diagnostics.md is, for the links of diagnostic codes");
  if (const auto status = rcl::cli::parse(*app, argc, argv)) {
    return *status;
  }
  TransportOptions transportOptions;
  if (inputStyle == "delimited") {
    transportOptions.inputStyle = InputStyle::Delimited;
  }
  // A client that goes away must make writes fail, not kill the server mid-message.
  std::signal(SIGPIPE, SIG_IGN);
  Logger log(rcl::cli::logLevel(level));
  FdInputBuffer inBuffer(0);
  FdOutputBuffer outBuffer(1);
  std::istream in(&inBuffer);
  std::ostream out(&outBuffer);
  StreamTransport transport(in, out, log, transportOptions);
  ServerOptions options;
  options.docsUri = defaultDocsUri();
  options.worldPart = defaultWorldPart();
  return runServer(transport, log, options);
}
