#pragma once
// Reading the program text the user named: a file, or "-" for standard input. I/O problems
// become one clear message naming the file; the caller exits with status 2.

#include <optional>
#include <string>

#include "source/source_text.h"

namespace rcl::driver {

struct InputError {
  std::string message; // "cannot read 'x.rcl': No such file or directory"
};

/// Reads `path` ("-" is standard input, named "<stdin>" in diagnostics).
std::optional<SourceText> readSource(const std::string& path, InputError& error);

} // namespace rcl::driver
