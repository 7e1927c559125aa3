#pragma once
// A robot profile: a command table file in the format of grammar/commands.yaml.

#include "grammar/command_table.h"

#include <memory>
#include <string>

namespace rcl::lsp {

/// The table in `path`, or null with `error` set (the file and the problem).
std::shared_ptr<const CommandTable> loadRobotProfile(const std::string& path, std::string& error);

} // namespace rcl::lsp
