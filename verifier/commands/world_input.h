#pragma once
// The world file a verifier subcommand names with --world: loaded whole, or one clear message
// ("rclc: world.yaml: field 'map': ...") on stderr and null, for the caller to exit 2.
#include "world/world.h"

#include <memory>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace rcl::driver {

std::unique_ptr<verifier::World> loadWorldFile(const std::string& path);

/// The options every subcommand that takes a program and a world shares (verify, run).
struct ProgramWorldOptions {
  std::string file;
  std::string world;
  std::string format = "human";
  std::string color = "auto";
};

/// Declares `file`, `--world`, `--format` (one of `formats`) and `--color` on `command`.
void addProgramWorldOptions(CLI::App& command, ProgramWorldOptions& options,
                            const std::vector<std::string>& formats);

} // namespace rcl::driver
