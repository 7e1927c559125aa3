#include "driver/terminal.h"

#include <unistd.h>

#include <cstdlib>

namespace rcl::driver {

bool useColor(const std::string& mode) {
  if (mode == "always") {
    return true;
  }
  if (mode == "never") {
    return false;
  }
  const char* noColor = std::getenv("NO_COLOR");
  return ::isatty(STDOUT_FILENO) && (noColor == nullptr || *noColor == '\0');
}

} // namespace rcl::driver
