// rclc run FILE --world W [--format human|json] [--max-rounds N] [--svg FILE]: the closed loop of
// VeBot Fig. 4 on the simulated robot (verifier/api/closed_loop.h), printed for a person or as
// the loop's JSON.
#include "api/clearance.h"
#include "api/closed_loop.h"
#include "api/verification_json.h"
#include "cli/cli.h"
#include "cli/output_file.h"
#include "diagnostics/render.h"
#include "picture/picture.h"
#include "picture/picture_input.h"
#include "rclc/world/world_commands.h"
#include "rclc/world_input.h"
#include "runtime/runtime_diagnostics.h"

#include <algorithm>
#include <iostream>
#include <memory>

namespace rcl::rclc {

namespace {

bool writePicture(const RunCommandOptions& options, const Compilation& compilation,
                  const verifier::World& world, const verifier::LoopReport& report) {
  verifier::PictureInput picture;
  picture.title = compilation.source().path() + ": " + std::string(toString(report.status));
  picture.start = world.start;
  picture.footprint = world.robot.paddedFootprint;
  for (const verifier::LoopRound& round : report.rounds) {
    picture.rounds.push_back(verifier::pictureRound(compilation.source(), round.result));
    if (auto failure = verifier::pictureFailure(compilation.source(), round.result)) {
      picture.failure = std::move(failure);
    }
  }
  picture.objects = verifier::pictureObjects(world, report.final);
  std::string error;
  if (!cli::writeOutputFile(
          options.svg, verifier::renderVerificationSvg(world, report.final.map, picture), error)) {
    std::cerr << "rclc: " << error << "\n";
    return false;
  }
  return true;
}

void printHuman(const RunCommandOptions& options, const Compilation& compilation,
                const verifier::LoopReport& report) {
  const SourceText& source = compilation.source();
  for (size_t i = 0; i < report.rounds.size(); ++i) {
    const verifier::LoopRound& round = report.rounds[i];
    std::cout << "round " << i + 1 << ": " << verifier::toString(round.result.status) << ", "
              << round.result.verified.size() << " step"
              << (round.result.verified.size() == 1 ? "" : "s") << " verified\n";
    if (!round.result.verified.empty()) {
      std::cout << round.python;
    }
    for (const auto& e : round.result.explore) {
      std::cout << "  explore: drive to " << verifier::formatPoint(e.target.x, e.target.y) << "\n";
    }
    if (round.result.suspendedAt) {
      std::cout << "  suspended at line "
                << source.lineColumn(round.result.suspendedAt->range.begin).line << ": "
                << round.result.suspendedAt->message << "\n";
    }
    for (const std::string& said : round.execution.said) {
      std::cout << "  robot says: " << said << "\n";
    }
    for (const std::string& name : round.execution.revealedObjects) {
      std::cout << "  detected: " << name << "\n";
    }
    for (const std::string& c : round.execution.collisions) {
      std::cout << "  VERIFIER SOUNDNESS BUG: " << c << "\n";
    }
    if (round.execution.environmentChange) {
      std::cout << "  "
                << verifier::describeEnvironmentChange(source, *round.execution.environmentChange,
                                                       i + 1)
                << "\n";
    }
  }
  if (!report.diagnostics.empty()) {
    HumanRenderOptions human;
    human.color = cli::useColor(options.color);
    std::cout << renderHuman(FileDiagnostics{source, report.diagnostics, compilation.omitted()},
                             human);
  }
  const bool complete = report.status == verifier::LoopStatus::Complete;
  std::cout << "status: " << toString(report.status)
            << (report.reason.empty() || complete ? "" : " (" + report.reason + ")") << "\n";
  std::cout << "collisions on the truth map: " << report.collisions << "\n";
  if (report.environmentChanges > 0) { // furniture moved: no failure, so no line without one
    std::cout << "stops for a changed environment: " << report.environmentChanges << "\n";
  }
  if (std::any_of(report.rounds.begin(), report.rounds.end(),
                  [](const auto& r) { return verifier::verifiedAMotion(r.result); })) {
    std::cout << "smallest clearance: "
              << verifier::clearanceText(source, verifier::smallestClearance(report), true) << "\n";
  }
  std::cout << "robot: " << verifier::describeRobot(report.final) << "\n";
}

} // namespace

int runClosedLoop(const RunCommandOptions& options) {
  const auto loaded = loadProgramInWorld(options.file, options.world);
  if (!loaded) {
    return 2;
  }
  const Compilation& compilation = *loaded->compilation;
  const verifier::World& world = *loaded->world;
  verifier::LoopOptions loop;
  loop.maxRounds = options.maxRounds;
  const verifier::LoopReport report = verifier::runClosedLoop(compilation, world, loop);
  if (!options.svg.empty() && !writePicture(options, compilation, world, report)) {
    return 2;
  }
  if (options.format == "json") {
    std::cout << verifier::jsonText(verifier::closedLoopJson(compilation, report));
  } else {
    printHuman(options, compilation, report);
  }
  std::cout.flush();
  if (!std::cout) {
    return 2;
  }
  if (report.collisions > 0) {
    return 3; // a verifier soundness bug: never expected
  }
  return report.status == verifier::LoopStatus::Complete ? 0 : 1;
}

} // namespace rcl::rclc
