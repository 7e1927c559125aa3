#pragma once
// Generates large, valid, realistic RCL programs for benchmarks and linearity tests: commands,
// assignments, arithmetic, conditions and loops in the proportions LLM-written programs show,
// nested up to three blocks deep. Deterministic for a given seed.

#include <cstdint>
#include <string>

namespace rcl::testing {

/// A program of about `lines` lines that checks clean (no errors, no warnings).
std::string generateProgram(size_t lines, uint32_t seed = 1);

} // namespace rcl::testing
