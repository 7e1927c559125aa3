#pragma once
// Seeded random scenarios for the closed-loop soundness test: a world (rooms, doorways near the
// robot's width, one-cell walls, furniture against walls, a start map known only around the
// robot, hidden objects, furniture moved into space the start map shows free) and a program
// (drives, turns, goto, approach, grasp, place, a branch on get_objects). Everything is written as
// files, exactly as a user would hand them to `rclc run`, so a failing scenario is its own
// reproducer.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace rcl::verifier::test {

struct Scenario {
  std::uint64_t seed = 0;
  std::string summary; // one line: size, rooms, doorways, furniture, known radius, margin
  std::string program; // RCL text
  // The files of the world, by name: world.yaml, map.yaml, map.pgm, truth.yaml, truth.pgm.
  std::vector<std::pair<std::string, std::string>> files;
};

Scenario generateScenario(std::uint64_t seed);

/// Writes the scenario's files, the example robot's URDF and program.rcl into `dir` (created);
/// returns the world file.
std::filesystem::path writeScenario(const Scenario& scenario, const std::filesystem::path& dir,
                                    const std::filesystem::path& urdf);

} // namespace rcl::verifier::test
