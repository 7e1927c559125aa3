#pragma once
// `rclc format` and the language server's formatting: one canonical layout for RCL
// (docs/formatting.md has the rules).
//
// The formatter rewrites only the layout between tokens: every token is written exactly as it
// was spelt, in the same order, so the program's meaning cannot change. It works on the token
// stream plus the comments between tokens, without recursion, so deep nesting and long files
// cost linear time. Formatting is idempotent: formatting the output again gives the output.

#include "pipeline/compilation.h"

#include <optional>
#include <string>

namespace rcl {

/// The canonically laid-out text of `compilation`'s source, or nullopt when the program has a
/// lexical or syntactic error: where the structure is not known, moving line breaks or
/// indentation could change what the program means. Semantic errors and warnings do not stop
/// formatting.
std::optional<std::string> formatSource(const Compilation& compilation);

} // namespace rcl
