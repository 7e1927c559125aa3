// rclc repair --task TEXT --world W --endpoint URL [--model M] [--max-iterations N] [--log F]:
// the VeBot repair loop against an OpenAI-compatible chat endpoint (verifier/repair/).
// Progress goes to stderr, the passing program to stdout.
#include "rclc/repair/repair_command.h"

#include "cli/output_file.h"
#include "rclc/world_input.h"
#include "repair/chat_client.h"
#include "repair/repair_log.h"
#include "repair/repair_loop.h"

#include <cstdlib>
#include <iostream>
#include <memory>

namespace rcl::rclc {

int runRepair(const RepairCommandOptions& given) {
  RepairCommandOptions options = given;
  const std::unique_ptr<verifier::World> world = loadWorldFile(options.world);
  if (!world) {
    return 2;
  }
  // The key comes from the environment so it stays out of shell history and logs.
  if (const char* key = std::getenv("RCL_LLM_API_KEY")) {
    options.chat.apiKey = key;
  }
  const verifier::ChatClient client(options.chat);
  verifier::RepairOptions repair{options.task, options.maxIterations};
  const verifier::RepairResult result = verifier::runRepairLoop(
      *world, repair, [&](const auto& messages) { return client.complete(messages); },
      [](const verifier::RepairIteration& it) {
        std::cerr << "rclc: iteration " << it.number << ": " << it.status
                  << (it.passed ? " (passes)" : "") << "\n";
      });
  if (!options.log.empty()) {
    std::string error;
    const verifier::RepairLogHeader header{options.task, options.chat.endpoint, options.chat.model,
                                           options.maxIterations};
    if (!cli::writeOutputFile(options.log, verifier::repairLogJson(header, result), error)) {
      std::cerr << "rclc: " << error << "\n";
      return 2;
    }
  }
  if (result.error) {
    std::cerr << "rclc: " << *result.error << "\n";
    return 2;
  }
  if (!result.passed) {
    std::cerr << "rclc: no program passed after " << result.iterations.size() << " iteration"
              << (result.iterations.size() == 1 ? "" : "s") << "\n";
    return 1;
  }
  std::cout << result.iterations.back().program;
  std::cout.flush();
  return std::cout ? 0 : 2;
}

} // namespace rcl::rclc
