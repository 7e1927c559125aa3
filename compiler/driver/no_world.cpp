// rclc built without the runtime verifier (RCL_BUILD_VERIFIER=OFF): no world support.
#include "driver/world_support.h"

namespace rcl::driver {

const WorldSupport* worldSupport() {
  return nullptr;
}

} // namespace rcl::driver
