// rclc prompt [--task TEXT] [--commands PROFILE.yaml] [--world WORLD.yaml] : the generation prompt
// for an LLM.
#include "driver/commands.h"
#include "driver/source_input.h"
#include "driver/world_support.h"
#include "grammar/command_table.h"
#include "prompt/prompt.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <optional>

namespace rcl::driver {

namespace {

struct PromptCommandOptions {
  std::string task;
  std::string commands; // a robot profile; empty: the built-in table
  std::string world;    // describe this world's start in the prompt
};

int runPrompt(const PromptCommandOptions& options, bool hasTask) {
  std::optional<CommandTable> profile;
  if (!options.commands.empty()) {
    InputError error;
    auto text = readSource(options.commands, error);
    if (!text) {
      std::cerr << "rclc: " << error.message << "\n";
      return 2;
    }
    try {
      profile = CommandTable::fromYaml(text->text(), options.commands);
    } catch (const CommandTableError& e) {
      std::cerr << "rclc: " << e.what() << "\n";
      return 2;
    }
  }
  PromptOptions prompt;
  prompt.commands = profile ? &*profile : nullptr;
  if (hasTask) {
    prompt.task = options.task;
  }
  if (!options.world.empty()) {
    const WorldSupport* world = worldSupport();
    if (world == nullptr) {
      std::cerr << "rclc: --world needs the runtime verifier, and this rclc is built without it\n";
      return 2;
    }
    std::string error;
    prompt.environment = world->describeWorld(options.world, error);
    if (!prompt.environment) {
      std::cerr << "rclc: " << error << "\n";
      return 2;
    }
  }
  std::cout << generationPrompt(prompt);
  std::cout.flush();
  return std::cout ? 0 : 2;
}

} // namespace

Runner addPromptCommand(CLI::App& app) {
  auto options = std::make_shared<PromptCommandOptions>();
  CLI::App* prompt = app.add_subcommand(
      "prompt", "Print the prompt that asks an LLM for an RCL program: role, the grammar and "
                "commands of RCL, and the task");
  CLI::Option* task =
      prompt->add_option("--task,-t", options->task, "The task in natural language, put last");
  prompt
      ->add_option("--commands", options->commands,
                   "A robot profile: a command table in the format of grammar/commands.yaml")
      ->type_name("PROFILE.yaml");
  prompt
      ->add_option("--world,-w", options->world,
                   "Describe this world in the prompt: the robot's start, the detected objects, "
                   "the map")
      ->type_name("WORLD.yaml");
  prompt->footer("Exit status: 0 prompt printed, 2 usage error, unreadable profile or world.");
  return [prompt, task, options]() {
    return prompt->parsed() ? runPrompt(*options, task->count() > 0) : -1;
  };
}

} // namespace rcl::driver
