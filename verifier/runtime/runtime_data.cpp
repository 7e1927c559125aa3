#include "runtime/runtime_data.h"

#include <cmath>
#include <numbers>
#include <utility>

namespace rcl::verifier {

const WorldObject* RuntimeData::findObject(std::string_view name) const {
  for (const WorldObject& o : objects) {
    if (o.name == name) {
      return &o;
    }
  }
  return nullptr;
}

WorldObject* RuntimeData::findObject(std::string_view name) {
  return const_cast<WorldObject*>(std::as_const(*this).findObject(name));
}

RuntimeData initialRuntimeData(const World& world) {
  RuntimeData data;
  data.pose = world.start;
  data.map = world.map;
  const JointLimits& grip = world.robot.gripper.limits;
  data.gripOpening = std::isfinite(grip.upper) ? grip.upper : 0.0;
  for (const WorldObject& o : world.objects) {
    if (o.visible) {
      data.objects.push_back(o);
    }
  }
  return data;
}

double toRadians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}
double toDegrees(double radians) {
  return radians * 180.0 / std::numbers::pi;
}

double normalizedDegrees(double radians) {
  double d = std::remainder(toDegrees(radians), 360.0);
  if (d <= -180.0) {
    d += 360.0;
  }
  return d == 0 ? 0 : d; // no "-0"
}

} // namespace rcl::verifier
