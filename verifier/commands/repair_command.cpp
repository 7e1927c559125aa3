// rclc repair --task TEXT --world W --endpoint URL [--model M] [--max-iterations N] [--log F]:
// the VeBot repair loop against an OpenAI-compatible chat endpoint (verifier/repair/).
// Progress goes to stderr, the passing program to stdout.
#include "commands/world_input.h"
#include "driver/commands.h"
#include "picture/output_file.h"
#include "repair/repair_log.h"
#include "repair/repair_loop.h"

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>
#include <memory>

namespace rcl::driver {

namespace {

struct RepairCommandOptions {
  std::string task;
  std::string world;
  verifier::ChatOptions chat;
  int maxIterations = 5;
  std::string log;
};

int runRepair(RepairCommandOptions options) {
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
    if (!verifier::writeOutputFile(options.log, verifier::repairLogJson(header, result), error)) {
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

} // namespace

Runner addRepairCommand(CLI::App& app) {
  auto options = std::make_shared<RepairCommandOptions>();
  CLI::App* repair = app.add_subcommand(
      "repair", "Ask an LLM for a program, check and verify it, send the feedback back, and "
                "repeat until it passes (VeBot's repair loop)");
  repair->add_option("--task,-t", options->task, "The task in natural language")->required();
  repair->add_option("--world,-w", options->world, "World file (YAML: map, robot, objects)")
      ->required()
      ->type_name("WORLD.yaml");
  repair
      ->add_option("--endpoint", options->chat.endpoint,
                   "OpenAI-compatible chat endpoint: .../v1/chat/completions or .../v1")
      ->required()
      ->type_name("URL");
  repair->add_option("--model,-m", options->chat.model, "Model name sent with each request")
      ->capture_default_str();
  repair->add_option("--max-iterations", options->maxIterations, "Most replies to ask for")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  repair->add_option("--log", options->log, "Write every iteration to this JSON file")
      ->type_name("FILE.json");
  repair->add_option("--timeout", options->chat.timeoutSeconds, "Seconds per request")
      ->check(CLI::Range(1L, 3600L))
      ->capture_default_str();
  repair
      ->add_option("--retries", options->chat.retries,
                   "Retries on connection errors, timeouts, HTTP 429 and 5xx")
      ->check(CLI::Range(0, 10))
      ->capture_default_str();
  repair
      ->add_option("--backoff-ms", options->chat.backoffMilliseconds,
                   "Milliseconds before the first retry (doubles each time)")
      ->check(CLI::Range(0L, 60000L))
      ->capture_default_str();
  repair->footer("The API key, if the endpoint needs one, is read from RCL_LLM_API_KEY.\n"
                 "Exit status: 0 a program passed (printed on stdout), 1 none passed within "
                 "the iterations, 2 usage, world-file or endpoint error.");
  return [repair, options]() { return repair->parsed() ? runRepair(*options) : -1; };
}

} // namespace rcl::driver
