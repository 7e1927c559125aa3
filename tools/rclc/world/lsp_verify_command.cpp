// rclc-world lsp-verify --world W --name NAME [--commands PROFILE.yaml] [--no-warnings]: the
// language server's rcl.runtimeVerify (lsp/server/runtime_verify.h), run here so that rcl-lsp
// starts without the verifier's libraries (issue 16). Internal: rclc does not offer it, and
// rclc-world's --help does not list it.
//
// The document's text is standard input; NAME is its path as the server names it (in the
// picture's title). Standard output is one JSON document: the verification JSON
// (verifier/api/verification_json.h) plus "world" (the world file) and "svg" (the picture of
// `rclc verify --svg`), exactly the value rcl.runtimeVerify replies with. Exit status 0 then,
// whatever the verification found; 2 when the world file or the robot profile does not load,
// with the problem (naming the file) as the only line of standard error.
#include "api/verification_json.h"
#include "api/verify.h"
#include "cli/cli.h"
#include "grammar/command_table.h"
#include "picture/picture.h"
#include "picture/picture_input.h"
#include "rclc/source_input.h"
#include "rclc/world/world_commands.h"
#include "world/load_error.h"
#include "world/world_loader.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace rcl::rclc {

namespace {

struct LspVerifyOptions {
  std::string world;
  std::string name;
  std::string commands;
  bool noWarnings = false;
};

/// The problem alone on standard error, for the server to show after "rcl.runtimeVerify: ".
int fail(const std::string& problem) {
  std::cerr << problem << "\n";
  return 2;
}

int runLspVerify(const LspVerifyOptions& options) {
  std::optional<CommandTable> profile;
  if (!options.commands.empty()) {
    InputError error;
    const auto text = readSource(options.commands, error);
    if (!text) {
      return fail(error.message);
    }
    try {
      profile = CommandTable::fromYaml(text->text(), options.commands);
    } catch (const std::exception& e) {
      return fail(e.what());
    }
  }
  std::ostringstream text;
  text << std::cin.rdbuf();
  verifier::World world;
  try {
    world = verifier::loadWorld(options.world);
  } catch (const verifier::LoadError& e) {
    return fail(e.what());
  }
  CompileOptions compile;
  compile.commands = profile ? &*profile : nullptr;
  compile.warnings = !options.noWarnings;
  const Compilation unit(SourceText(options.name, text.str()), compile);
  const verifier::VerificationResult result = verifier::verifyCompiled(unit, world);
  nlohmann::ordered_json json = verifier::verificationJson(unit, result);
  json["world"] = options.world;
  const verifier::PictureInput picture = verifier::verificationPicture(
      world, unit.source(), result,
      unit.source().path() + ": " + std::string(verifier::toString(result.status)));
  json["svg"] = verifier::renderVerificationSvg(world, world.map, picture);
  // As the server's transport writes it: bytes that are not UTF-8 (in a world's object names)
  // become U+FFFD here rather than there.
  std::cout << json.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
  std::cout.flush();
  return std::cout ? 0 : 2;
}

} // namespace

Subcommand addLspVerifyCommand(CLI::App& app) {
  auto options = std::make_shared<LspVerifyOptions>();
  CLI::App* command = app.add_subcommand("lsp-verify", "rcl-lsp's rcl.runtimeVerify (internal)");
  command->group(""); // not listed: the language server's, not the user's
  command->add_option("--world", options->world, "World file")->required();
  command->add_option("--name", options->name, "The document's path, as the server names it")
      ->required();
  command->add_option("--commands", options->commands, "Robot profile (a command table)");
  cli::addNoWarningsFlag(*command, options->noWarnings, "Leave warnings out");
  return {command, [] { return Part::World; }, [options] { return runLspVerify(*options); }};
}

} // namespace rcl::rclc
