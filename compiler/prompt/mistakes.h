#pragma once
// The "Common mistakes" section: the errors LLMs make in RCL (spec sections 2, 3 and 6, and the
// VeBot paper's Table II and Fig. 1), each with wrong code and, where a one-line program can
// show it, the right code. Written in the robot's own commands, chosen from the table.

#include "diagnostics/diagnostic.h"
#include "prompt/examples.h"

#include <optional>
#include <string>
#include <vector>

namespace rcl::prompt {

struct Mistake {
  std::string rule;                 // what to do, in one sentence
  std::string wrong;                // the mistake, as code; never a valid program
  std::optional<std::string> right; // a complete one-line program that does it right
  Phase phase = Phase::Syntactic;   // the phase that reports `wrong`
};

std::vector<Mistake> commonMistakes(const ExampleCommands& with);

} // namespace rcl::prompt
