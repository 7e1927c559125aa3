#pragma once
// What the robot knows when the program starts, as the generation prompt describes it (VeBot
// Fig. 4(a), "environment description"). Plain data: the verifier, which loads worlds, fills it
// in; the compiler does not know where it came from.

#include <optional>
#include <string>
#include <vector>

namespace rcl {

/// The robot's base pose in the map frame: metres, and degrees counter-clockwise.
struct RobotPose {
  double x = 0;
  double y = 0;
  double yaw = 0;
};

/// An object detection reported at start; z is the bottom of its box (metres, map frame).
struct DetectedObject {
  std::string name;
  double x = 0;
  double y = 0;
  double z = 0;
};

/// The size of the SLAM map and how much of it has been seen.
struct MapExtent {
  double width = 0;  // metres
  double height = 0; // metres
  /// Share of the map's cells that are known (free or occupied), 0..1; unset when not known.
  std::optional<double> knownFraction;
};

struct EnvironmentDescription {
  RobotPose robot;
  std::vector<DetectedObject> objects; // in the order to show them
  std::optional<MapExtent> map;
};

} // namespace rcl
