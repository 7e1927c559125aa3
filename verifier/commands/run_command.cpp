// rclc run FILE --world W [--format human|json] [--max-rounds N] [--svg FILE]: the closed loop of
// VeBot Fig. 4 on the simulated robot: verify, generate the verified segment's Python, execute it
// in the simulator (truth map), update the runtime data, resume, until the program completes,
// fails, or stops making progress.
#include "commands/world_input.h"
#include "diagnostics/render.h"
#include "diagnostics/render_json.h"
#include "driver/commands.h"
#include "driver/source_input.h"
#include "driver/terminal.h"
#include "picture/output_file.h"
#include "picture/picture.h"
#include "picture/picture_input.h"
#include "runtime/runtime_diagnostics.h"
#include "runtime/segment_python.h"
#include "runtime/verification_json.h"
#include "runtime/verifier.h"
#include "simulator/simulator.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

namespace rcl::driver {

namespace {

struct RunOptions : ProgramWorldOptions {
  int maxRounds = 50;
  std::string svg; // --svg FILE: every round on the map as the robot revealed it
};

struct Round {
  verifier::VerificationResult result;
  std::string python;
  verifier::ExecutionReport execution;
};

/// A round made no progress: nothing verified, nothing explored, the robot and its map as
/// before (the same suspension will come again).
bool madeNoProgress(const verifier::VerificationResult& result,
                    const verifier::ExecutionReport& execution) {
  return result.verified.empty() && execution.cellsRevealed == 0 &&
         execution.revealedObjects.empty() && result.suspendedAt.has_value() &&
         result.suspendedAt->pendingQueries.empty();
}

nlohmann::ordered_json roundToJson(const SourceText& source, const Round& round) {
  nlohmann::ordered_json j = verifier::verificationToJson(source, round.result, {});
  nlohmann::ordered_json out;
  out["verified"] = j["verified"];
  out["python"] = round.python;
  out["explore"] = j["explore"];
  out["suspendedAt"] = j["suspendedAt"];
  out["said"] = round.execution.said;
  out["revealedObjects"] = round.execution.revealedObjects;
  return out;
}

int runLoop(const RunOptions& options) {
  const auto compiled = compileFile(options.file);
  if (!compiled) {
    return 2;
  }
  const Compilation& compilation = *compiled;
  const std::unique_ptr<verifier::World> world = loadWorldFile(options.world);
  if (!world) {
    return 2;
  }
  const bool json = options.format == "json";
  std::vector<Round> rounds;
  std::string status;
  std::string reason;
  std::vector<Diagnostic> diagnostics = compilation.diagnostics();
  verifier::Simulator simulator(compilation, *world);

  if (compilation.hasErrors()) {
    status = "error";
    reason = "the program has compile errors";
  } else {
    verifier::RuntimeVerifier verifier(compilation, *world);
    for (int r = 0; r < options.maxRounds; ++r) {
      const verifier::RuntimeData before = simulator.runtimeData();
      Round round;
      round.result = r == 0 ? verifier.verify(before) : verifier.resume(before);
      const CodegenResult python =
          verifier::segmentPython(compilation, round.result.verified, before);
      round.python = python.ok() ? python.python : "# not generated: " + python.error->message;
      for (const Diagnostic& d : round.result.diagnostics) {
        if (d.severity == Severity::Error) {
          diagnostics.push_back(d);
        }
      }
      round.execution = simulator.execute(round.result);
      const verifier::VerificationStatus s = round.result.status;
      const bool stuck = s == verifier::VerificationStatus::Suspended &&
                         madeNoProgress(round.result, round.execution);
      rounds.push_back(std::move(round));
      if (s == verifier::VerificationStatus::Complete) {
        status = "complete";
        break;
      }
      if (s == verifier::VerificationStatus::Error) {
        status = "error";
        reason = "the verifier found an error";
        break;
      }
      if (stuck) {
        status = "stuck";
        reason = "no progress: " + rounds.back().result.suspendedAt->message;
        break;
      }
    }
    if (status.empty()) {
      status = "stuck";
      reason = "the round limit (" + std::to_string(options.maxRounds) + ") was reached";
    }
  }
  sortDiagnostics(diagnostics);
  const verifier::RuntimeData final = simulator.runtimeData();
  if (!options.svg.empty()) {
    verifier::PictureInput picture;
    picture.title = compilation.source().path() + ": " + status;
    picture.start = world->start;
    picture.footprint = world->robot.paddedFootprint;
    for (const Round& round : rounds) {
      picture.rounds.push_back(verifier::pictureRound(compilation.source(), round.result));
      if (auto failure = verifier::pictureFailure(compilation.source(), round.result)) {
        picture.failure = std::move(failure);
      }
    }
    picture.objects = verifier::pictureObjects(*world, final);
    std::string error;
    if (!verifier::writeOutputFile(
            options.svg, verifier::renderVerificationSvg(*world, final.map, picture), error)) {
      std::cerr << "rclc: " << error << "\n";
      return 2;
    }
  }

  if (json) {
    nlohmann::ordered_json out;
    out["status"] = status;
    if (!reason.empty() && status != "complete") {
      out["reason"] = reason;
    }
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const Round& round : rounds) {
      list.push_back(roundToJson(compilation.source(), round));
    }
    out["rounds"] = std::move(list);
    out["collisions"] = simulator.collisions();
    nlohmann::ordered_json diags = nlohmann::ordered_json::array();
    for (const Diagnostic& d : diagnostics) {
      diags.push_back(diagnosticToJson(compilation.source(), d));
    }
    out["diagnostics"] = std::move(diags);
    verifier::VerificationResult last;
    last.state = final;
    out["robot"] = verifier::verificationToJson(compilation.source(), last, {})["robot"];
    std::cout << out.dump(2) << "\n";
  } else {
    HumanRenderOptions human;
    human.color = useColor(options.color);
    for (size_t i = 0; i < rounds.size(); ++i) {
      const Round& round = rounds[i];
      std::cout << "round " << i + 1 << ": " << verifier::toString(round.result.status) << ", "
                << round.result.verified.size() << " step"
                << (round.result.verified.size() == 1 ? "" : "s") << " verified\n";
      if (!round.result.verified.empty()) {
        std::cout << round.python;
      }
      for (const auto& e : round.result.explore) {
        std::cout << "  explore: drive to " << verifier::formatPoint(e.target.x, e.target.y)
                  << "\n";
      }
      if (round.result.suspendedAt) {
        std::cout << "  suspended at line "
                  << compilation.source().lineColumn(round.result.suspendedAt->range.begin).line
                  << ": " << round.result.suspendedAt->message << "\n";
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
    }
    if (!diagnostics.empty()) {
      std::cout << renderHuman(
          FileDiagnostics{compilation.source(), diagnostics, compilation.omitted()}, human);
    }
    std::cout << "status: " << status
              << (reason.empty() || status == "complete" ? "" : " (" + reason + ")") << "\n";
    std::cout << "collisions on the truth map: " << simulator.collisions() << "\n";
    std::cout << "robot: " << verifier::describeRobot(final) << "\n";
  }
  std::cout.flush();
  if (!std::cout) {
    return 2;
  }
  if (simulator.collisions() > 0) {
    return 3; // a verifier soundness bug: never expected
  }
  return status == "complete" ? 0 : 1;
}

} // namespace

Runner addRunCommand(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand(
      "run", "Run a program on the simulated robot: verify, execute the verified part on the "
             "world's truth map, update what the robot knows, resume (the VeBot loop)");
  addProgramWorldOptions(*run, *options, {"human", "json"});
  run->add_option("--max-rounds", options->maxRounds, "Give up after this many rounds")
      ->check(CLI::Range(1, 100000));
  run->add_option("--svg", options->svg,
                  "Write the picture of every round on the map as the robot revealed it")
      ->type_name("FILE.svg");
  run->footer("Exit status: 0 complete, 1 error or stuck, 2 usage/I/O/world error, 3 a motion "
              "hit the truth map (a verifier bug).");
  return [run, options]() { return run->parsed() ? runLoop(*options) : -1; };
}

} // namespace rcl::driver
