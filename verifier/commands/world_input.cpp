#include "commands/world_input.h"

#include "world/load_error.h"
#include "world/world_loader.h"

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

} // namespace rcl::driver
