#pragma once
// How rclc talks to a terminal: whether to colour its output.

#include <string>

namespace rcl::driver {

/// `mode` is the --color option: "always", "never" or "auto" (colour when stdout is a terminal
/// and NO_COLOR is unset or empty, https://no-color.org).
bool useColor(const std::string& mode);

} // namespace rcl::driver
