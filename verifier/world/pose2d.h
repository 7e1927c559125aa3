#pragma once
// A pose in the plane: the map origin, the robot's start, a planner state.

namespace rcl::verifier {

/// x and y in metres, yaw in radians (counter-clockwise from the x axis). World files give the
/// start yaw in degrees; the loader converts.
struct Pose2D {
  double x = 0;
  double y = 0;
  double yaw = 0;
};

} // namespace rcl::verifier
