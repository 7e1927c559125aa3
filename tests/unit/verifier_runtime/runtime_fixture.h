#pragma once
// A world for runtime tests: the example robot (examples/world/robot.urdf: a 0.45 x 0.35 m
// box base, 0.55 x 0.45 m with its margin; an arm reaching 0.78 m from its shoulder) on a
// small hand-built map, so every expected verdict follows from the geometry.
#include "pipeline/compilation.h"
#include "runtime/verifier.h"
#include "world/world.h"

#include <gtest/gtest.h>
#include <memory>
#include <string>

namespace rcl::verifier::test {

/// A 10 x 5 m room of free 0.05 m cells, walls of occupied cells on every side, the robot at
/// (1.0, 2.5) facing east (+x); no objects.
World roomWorld();
/// Marks the cells whose centres lie in [x0, x1] x [y0, y1] (metres).
void fill(OccupancyGrid& map, double x0, double y0, double x1, double y1, std::int8_t value);
WorldObject object(std::string name, double x, double y, double z, double sx, double sy, double sz);

/// Compiles `program` (which must have no compile errors: the test fails otherwise).
std::unique_ptr<Compilation> compile(const std::string& program);

/// The 1-based line of each verified step.
std::vector<uint32_t> verifiedLines(const Compilation& compilation, const VerificationResult& r);

/// The one error diagnostic of a result (the test fails unless there is exactly one).
Diagnostic onlyError(const VerificationResult& result);

} // namespace rcl::verifier::test
