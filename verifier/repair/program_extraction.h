#pragma once
// The RCL program in an LLM's reply. Models are asked for one ```rcl block but answer in many
// ways, so, in order:
//   1. the last block fenced with ```rcl (a model that explains a mistake first and then gives
//      the corrected program puts the answer last);
//   2. otherwise the last fenced block with another or no language tag (```, ```python...);
//   3. otherwise the whole reply, trimmed: a bare program.
// A fence is a line that starts (after spaces) with three backticks; a block that is never
// closed runs to the end of the reply.
#include <string>
#include <string_view>

namespace rcl::verifier {

struct ExtractedProgram {
  std::string text; // ends in a newline unless empty
  enum class From { RclFence, OtherFence, BareText } from = From::BareText;
};

ExtractedProgram extractProgram(std::string_view reply);

std::string_view toString(ExtractedProgram::From from);

} // namespace rcl::verifier
