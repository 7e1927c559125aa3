#pragma once
// The world file a verifier subcommand names with --world: loaded whole, or one clear message
// ("rclc: world.yaml: field 'map': ...") on stderr and null, for the caller to exit 2.
#include "world/world.h"

#include <memory>
#include <string>

namespace rcl::driver {

std::unique_ptr<verifier::World> loadWorldFile(const std::string& path);

} // namespace rcl::driver
