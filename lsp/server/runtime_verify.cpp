#include "server/runtime_verify.h"

#include "diagnostics/read_json.h"
#include "server/child_process.h"
#include "server/uri.h"
#include "server/world_objects.h"
#include "support/trim.h"

namespace rcl::lsp {

namespace {

using Json = nlohmann::ordered_json;

/// The last line of what the part wrote to standard error (its one-line problem), trimmed.
std::string problemOf(const std::string& err) {
  const std::string_view text = trimmed(err, "\n\r ");
  const size_t newline = text.rfind('\n');
  return std::string(newline == std::string_view::npos ? text : text.substr(newline + 1));
}

std::vector<std::string> partCommandLine(const CommandContext& context,
                                         const std::filesystem::path& worldFile) {
  std::vector<std::string> argv = {context.worldPart, "lsp-verify",
                                   "--world",         worldFile.string(),
                                   "--name",          context.snapshot.source().path()};
  // The profile the snapshot was compiled with (a profile that failed to load left the
  // built-in table, which the part uses without one).
  if (context.snapshot.commands && !context.settings.robotProfile.empty()) {
    argv.insert(argv.end(), {"--commands", context.settings.robotProfile});
  }
  if (!context.settings.warnings) {
    argv.emplace_back("--no-warnings");
  }
  return argv;
}

} // namespace

CommandOutput runtimeVerify(const CommandContext& context) {
  const Snapshot& snapshot = context.snapshot;
  std::optional<std::filesystem::path> worldFile;
  if (!context.arguments.empty() && !context.arguments.front().empty()) {
    const std::string& given = context.arguments.front();
    worldFile = std::filesystem::path(pathFromUri(given).value_or(given));
  } else {
    worldFile = findWorldFile(pathFromUri(snapshot.uri).value_or(""), context.settings);
  }
  if (!worldFile) {
    throw CommandFailed("rcl.runtimeVerify: no world to verify against: pass its path, set "
                        "rcl.world, or put an rcl-world.yaml beside the program");
  }
  if (context.worldPart.empty()) {
    throw CommandFailed("rcl.runtimeVerify: this rcl-lsp does not know where rclc-world, the "
                        "part that runs the verifier, is installed");
  }
  ChildResult child;
  try {
    child = runChild(partCommandLine(context, *worldFile), snapshot.source().text(), context.stop);
  } catch (const ChildNotStarted& e) {
    throw CommandFailed(std::string("rcl.runtimeVerify: ") + e.what() +
                        " (the runtime verifier runs there; is rcl installed completely?)");
  }
  if (child.stopped) {
    throw CommandFailed("rcl.runtimeVerify: cancelled");
  }
  if (child.exitStatus == 2 && !problemOf(child.err).empty()) {
    throw CommandFailed("rcl.runtimeVerify: " + problemOf(child.err)); // the world, the profile
  }
  Json json;
  if (child.exitStatus == 0) {
    json = Json::parse(child.out, nullptr, /*allow_exceptions=*/false);
  }
  if (child.exitStatus != 0 || !json.is_object() || !json.contains("diagnostics")) {
    const std::string how = child.exitStatus >= 0
                                ? "exit status " + std::to_string(child.exitStatus)
                                : "signal " + std::to_string(child.signal);
    const std::string problem = problemOf(child.err);
    throw CommandFailed("rcl.runtimeVerify: " + context.worldPart + " failed (" + how + ")" +
                        (problem.empty() ? std::string() : ": " + problem));
  }
  // The runtime diagnostics, as values, for the protocol layer to publish: the part's JSON
  // holds every diagnostic of the pass, the compile ones (which the snapshot has) first.
  std::vector<Diagnostic> runtime;
  for (const Json& d : json["diagnostics"]) {
    if (d.value("phase", "") == toString(Phase::Runtime)) {
      runtime.push_back(diagnosticFromJson(snapshot.source(), d));
    }
  }
  return CommandOutput{{}, std::move(json), std::move(runtime)};
}

} // namespace rcl::lsp
