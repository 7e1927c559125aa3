#include "arm/arm_check.h"
#include "arm/reach.h"

#include <cmath>
#include <numbers>

namespace rcl::verifier {
namespace {

// Shoulder-to-target distance as a share of the reach bound: 75 % leaves the elbow bent, away
// from the stretched-out singularity and the joint limits; the others are fallbacks for an
// angle where that distance fails IK (a target high above or low below the shoulder).
constexpr double kComfortableShares[] = {0.75, 0.6, 0.9};

} // namespace

std::vector<Pose2D> candidateBasePoses(const RobotModel& robot, const Eigen::Vector3d& targetInMap,
                                       int count) {
  std::vector<Pose2D> poses;
  if (count <= 0) {
    return poses;
  }
  const ReachBound bound = reachBound(robot.arm);
  // Constant on the base, whatever the arm does (reach.h): where the reach is measured from.
  const Eigen::Vector3d shoulder = robot.baseToArmRoot * bound.shoulder;
  const double rise = targetInMap.z() - shoulder.z();
  for (int k = 0; k < count; ++k) {
    const double heading = 2 * std::numbers::pi * k / count; // base -> target, map frame
    const Eigen::Rotation2Dd facing(heading);
    for (const double share : kComfortableShares) {
      const double distance = share * bound.maxReach;
      if (distance < std::abs(rise)) {
        continue;
      }
      const double ahead = std::sqrt(distance * distance - rise * rise);
      // The shoulder `ahead` metres short of the target on the heading, the base behind it.
      const Eigen::Vector2d shoulderXY = targetInMap.head<2>() - facing * Eigen::Vector2d(ahead, 0);
      const Eigen::Vector2d baseXY = shoulderXY - facing * shoulder.head<2>();
      const Pose2D pose{baseXY.x(), baseXY.y(), std::remainder(heading, 2 * std::numbers::pi)};
      if (checkArmTarget(robot, pose, targetInMap, nullptr).verdict ==
          ArmResult::Verdict::Reachable) {
        poses.push_back(pose);
        break;
      }
    }
  }
  return poses;
}

} // namespace rcl::verifier
