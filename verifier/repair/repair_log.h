#pragma once
// The JSON log of a repair run (`rclc repair --log FILE`):
//   {"task", "endpoint", "model", "maxIterations", "passed": bool, "error": text | null,
//    "prompt": text, "iterations": [{"iteration", "reply", "program", "extractedFrom":
//    "rcl-fence|fence|bare", "status", "passed", "verification": {the verify JSON},
//    "feedback": text}]}
#include "repair/repair_loop.h"

#include <string>

namespace rcl::verifier {

struct RepairLogHeader {
  std::string task;
  std::string endpoint;
  std::string model;
  int maxIterations = 0;
};

std::string repairLogJson(const RepairLogHeader& header, const RepairResult& result);

} // namespace rcl::verifier
