#pragma once
// What rclc can do with a world file (--world), when it is built with the runtime verifier.
//
// compiler/ never depends on verifier/, so the subcommands that take --world (feedback,
// prompt) reach the verifier through this interface: the verifier's part of rclc
// (verifier/driver/world_support.cpp) implements it, and a build without the verifier links
// no_world.cpp, where worldSupport() is null and --world is a clear usage error.
#include "diagnostics/diagnostic.h"
#include "pipeline/compilation.h"
#include "prompt/environment.h"

#include <optional>
#include <string>
#include <vector>

namespace rcl::driver {

class WorldSupport {
public:
  virtual ~WorldSupport() = default;
  /// What the generation prompt says about the world; nullopt with `error` set ("world.yaml:
  /// field 'map': ...") when it does not load.
  virtual std::optional<EnvironmentDescription> describeWorld(const std::string& worldFile,
                                                              std::string& error) const = 0;
  /// The runtime diagnostics of one verification pass of an error-free `compilation` against
  /// the world, from its start state; nullopt with `error` set when the world does not load.
  virtual std::optional<std::vector<Diagnostic>> runtimeDiagnostics(const Compilation& compilation,
                                                                    const std::string& worldFile,
                                                                    std::string& error) const = 0;
};

/// The verifier's implementation, or nullptr when rclc is built without it.
const WorldSupport* worldSupport();

} // namespace rcl::driver
