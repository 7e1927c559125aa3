#pragma once
// The Python module of a verified segment (Lv): what the robot runs between two verification
// passes (world-and-runtime.md, "The generated Python").
//
// A segment is straight-line code: loops were unrolled by the verifier, so a `for` variable's
// element is an assignment of its value. A segment reads variables earlier segments assigned,
// but each run() starts with no locals, so the module first assigns every such variable the
// value the runtime data holds for it (the executor reported it).
#include "codegen/python_emitter.h"
#include "pipeline/compilation.h"
#include "runtime/verification.h"

#include <optional>
#include <string>

namespace rcl::verifier {

/// A Python literal for a known value: 1.0, "cup", ["a", "b"], (1.0, 2.0, 90.0), True.
std::optional<std::string> pythonLiteral(const RuntimeValue& value);

/// The module for `steps`, run with the variables of `before` (the runtime data at the start
/// of the segment).
CodegenResult segmentPython(const Compilation& compilation, const std::vector<VerifiedStep>& steps,
                            const RuntimeData& before);

} // namespace rcl::verifier
