// rclc's world support (compiler/driver/world_support.h), built from the runtime verifier.
#include "driver/world_support.h"

#include "commands/world_environment.h"
#include "runtime/verifier.h"
#include "world/load_error.h"
#include "world/world_loader.h"

namespace rcl::driver {

namespace {

class VerifierWorldSupport final : public WorldSupport {
public:
  std::optional<EnvironmentDescription> describeWorld(const std::string& worldFile,
                                                      std::string& error) const override {
    try {
      return verifier::describeEnvironment(verifier::loadWorld(worldFile));
    } catch (const verifier::LoadError& e) {
      error = e.what();
      return std::nullopt;
    }
  }

  std::optional<std::vector<Diagnostic>> runtimeDiagnostics(const Compilation& compilation,
                                                            const std::string& worldFile,
                                                            std::string& error) const override {
    try {
      const verifier::World world = verifier::loadWorld(worldFile);
      return verifier::verifyProgram(compilation, world).diagnostics;
    } catch (const verifier::LoadError& e) {
      error = e.what();
      return std::nullopt;
    }
  }
};

} // namespace

const WorldSupport* worldSupport() {
  static const VerifierWorldSupport support;
  return &support;
}

} // namespace rcl::driver
