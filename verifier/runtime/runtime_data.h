#pragma once
// The runtime data D of VeBot's Algorithm 1: everything the verifier knows about the robot and
// its surroundings at one point of the program. The verifier updates a copy of it as it walks
// (update(D, I): the effect an instruction will have once executed); the executor replaces it
// with what the robot reports after running a segment (the closed loop, `rclc run`).
#include "runtime/evaluator.h"
#include "world/world.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rcl::verifier {

struct RuntimeData {
  Pose2D pose{};                      // map frame, yaw in radians
  double gripOpening = 0;             // metres
  std::optional<std::string> holding; // the object in the gripper
  OccupancyGrid map;                  // the SLAM map: cells may be unknown (-1)
  /// What detection has reported so far (objects of the world with visible: true at start).
  std::vector<WorldObject> objects;
  /// Variables with the values execution gave them (or the verifier computed).
  std::map<std::string, Binding, std::less<>> variables;
  /// Query results execution gave for the instruction or branch the verifier suspended at
  /// (Suspension::pendingQueries); cleared once that point is passed.
  QueryResults queryResults;

  const WorldObject* findObject(std::string_view name) const;
  WorldObject* findObject(std::string_view name);
};

/// D at the world's start: its start pose, an open empty gripper, the SLAM map, the objects
/// detection has reported (visible ones).
RuntimeData initialRuntimeData(const World& world);

/// Degrees <-> radians, and a yaw normalised to (-180, 180] degrees for messages.
double toRadians(double degrees);
double toDegrees(double radians);
double normalizedDegrees(double radians);

} // namespace rcl::verifier
