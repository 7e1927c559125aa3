#pragma once
// Writing what a user asked for to the file named (--svg FILE, --log FILE; "-" is stdout).
#include <string>
#include <string_view>

namespace rcl::cli {

/// Writes `text` to `path`; false with `error` set ("cannot write 'out.svg': Permission denied").
bool writeOutputFile(const std::string& path, std::string_view text, std::string& error);

} // namespace rcl::cli
