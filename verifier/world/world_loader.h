#pragma once
// Loads a world YAML (world-and-runtime.md) and everything it names. Paths inside are relative
// to the world file. Fields:
//   map: house.yaml                 required; a ROS map_server YAML
//   truth: house_truth.yaml         optional; default: the map
//   octomap: house.bt               optional; OctoMap binary tree
//   robot:                          required
//     urdf: robot.urdf              required
//     base_link: base_link          optional; default "base_link"
//     arm: {root: ..., tip: ...}    required
//     gripper_joint: finger_joint   required; prismatic or revolute with limits
//     footprint_margin: 0.05        optional; metres >= 0, default 0.05
//     lidar_range: 4.0              optional; metres > 0, default 4.0
//   start: {x: 0.5, y: 0.5, yaw: 0} required; metres and degrees (yaw optional, default 0);
//                                   must lie on the map
//   objects: [{name, x, y, z, size: [sx, sy, sz], visible}]
//                                   optional; visible defaults to true; names unique; sizes > 0
//   user_inputs: ["..."]            optional
// Unknown fields are errors (a misspelt `vissible:` must not be ignored). Errors are LoadError;
// a field path such as "objects[1].size" counts list items from 0.

#include "world/world.h"

#include <filesystem>

namespace rcl::verifier {

/// Largest world YAML accepted.
inline constexpr std::uintmax_t kMaxWorldYamlBytes = 4u << 20;

World loadWorld(const std::filesystem::path& worldFile);

} // namespace rcl::verifier
