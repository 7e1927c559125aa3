#pragma once
// The environment description of the generation prompt (prompt/environment.h) for a world:
// where the robot starts, what detection reports, how much of the map is known.
#include "prompt/environment.h"
#include "world/world.h"

namespace rcl::verifier {

EnvironmentDescription describeEnvironment(const World& world);

} // namespace rcl::verifier
