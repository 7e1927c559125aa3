#pragma once
// Helpers shared by the prompt tests: the test robot profile, one command's entry in a prompt,
// whole-word search, and compiling an example as a program.

#include "grammar/command_table.h"

#include <string>
#include <string_view>
#include <vector>

namespace rcl::testing {

/// tests/unit/prompt/test_profile.yaml: no forward, set_grip, wait, approach, get_position or
/// query_user; adds dock and read_label; narrows the ranges of goto's yaw and turnleft.
const CommandTable& testProfile();

/// The prompt's entry for `command`: from its "### " heading to the next heading.
std::string entryOf(std::string_view prompt, const CommandInfo& command);

/// Whether `word` occurs in `text` with no letter, digit or _ right before or after it.
bool containsWord(std::string_view text, std::string_view word);

/// Every diagnostic the compiler gives `program` with `table`, as "line:code message", so a
/// failing expectation shows what went wrong.
std::vector<std::string> diagnosticsOf(const std::string& program, const CommandTable& table);

} // namespace rcl::testing
