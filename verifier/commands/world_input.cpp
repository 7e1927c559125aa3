#include "commands/world_input.h"

#include "world/load_error.h"
#include "world/world_loader.h"

#include <CLI/CLI.hpp>
#include <iostream>

namespace rcl::driver {

std::unique_ptr<verifier::World> loadWorldFile(const std::string& path) {
  try {
    return std::make_unique<verifier::World>(verifier::loadWorld(path));
  } catch (const verifier::LoadError& e) {
    std::cerr << "rclc: " << e.what() << "\n";
    return nullptr;
  }
}

void addProgramWorldOptions(CLI::App& command, ProgramWorldOptions& options,
                            const std::vector<std::string>& formats) {
  command.add_option("file", options.file, "RCL file ('-' reads standard input)")->required();
  command.add_option("--world,-w", options.world, "World file (YAML: map, robot, objects)")
      ->required()
      ->type_name("WORLD.yaml");
  command.add_option("--format,-f", options.format, "Output format")->check(CLI::IsMember(formats));
  command.add_option("--color", options.color, "Colour in human output")
      ->check(CLI::IsMember({"auto", "always", "never"}));
}

} // namespace rcl::driver
