#include "arm/arm_check.h"

#include <cmath>
#include <cstdio>

namespace rcl::verifier {
namespace {

/// Up to 4 decimals without trailing zeros: "0", "0.08", "1.5708".
std::string shortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", value);
  std::string out = text;
  out.erase(out.find_last_not_of('0') + 1);
  if (out.back() == '.') {
    out.pop_back();
  }
  return out == "-0" ? "0" : out;
}

} // namespace

GripResult checkGrip(const RobotModel& robot, double width) {
  const GripperJoint& joint = robot.gripper;
  GripResult result;
  result.lower = joint.limits.lower;
  result.upper = joint.limits.upper;
  // The same slack as JointLimits::contains: a width typed as the limit is within it.
  result.ok = std::isfinite(width) && joint.limits.contains(width);
  const char* unit = joint.type == JointType::Prismatic ? " m" : " rad";
  result.description = joint.name + " allows " + shortNumber(result.lower) + " to " +
                       shortNumber(result.upper) + unit;
  return result;
}

} // namespace rcl::verifier
