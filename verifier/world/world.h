#pragma once
// A world (world-and-runtime.md): what the robot knows when the program starts, plus the ground
// truth the simulator reveals. Produced whole by loadWorld() (world_loader.h) or not at all.

#include "world/map_metadata.h"
#include "world/occupancy_grid.h"
#include "world/pose2d.h"
#include "world/robot_model.h"

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace octomap {
class OcTree;
}

namespace rcl::verifier {

/// An object detection reported at start. Its box is axis-aligned in the map frame; (x, y) is
/// the centre of its footprint and z the bottom of the box (spec section 8), all in metres.
struct WorldObject {
  std::string name;
  double x = 0;
  double y = 0;
  double z = 0;
  double sizeX = 0;
  double sizeY = 0;
  double sizeZ = 0;
  /// false: unknown to the verifier until the simulated robot sees it.
  bool visible = true;
  /// The box centre, which grasp targets.
  Eigen::Vector3d center() const { return {x, y, z + sizeZ / 2}; }
};

struct World {
  std::filesystem::path file; // the world file, as given

  OccupancyGrid map;         // the SLAM map at start
  MapMetadata mapMetadata;   // how it was read
  OccupancyGrid truth;       // the full map for the simulator; shares cells with map by default
  MapMetadata truthMetadata; // equals mapMetadata when truth is not given
  bool hasSeparateTruth = false;

  /// 3-D obstacles for the arm; null when the world has no octomap (arm checks then cover
  /// reach, IK and joint limits only).
  std::shared_ptr<const octomap::OcTree> octomap;

  RobotModel robot;
  Pose2D start{}; // map frame; yaw in radians (the file gives degrees)
  std::vector<WorldObject> objects;
  std::vector<std::string> userInputs; // what query_user returns in simulation, in order

  /// The object with this name, or nullptr.
  const WorldObject* findObject(std::string_view name) const;
};

} // namespace rcl::verifier
