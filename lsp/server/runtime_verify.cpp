#include "server/runtime_verify.h"

#include "server/uri.h"
#include "server/world_objects.h"

#ifdef RCL_LSP_WITH_VERIFIER
#include "picture/picture.h"
#include "picture/picture_input.h"
#include "runtime/verification_json.h"
#include "runtime/verifier.h"
#include "world/load_error.h"
#include "world/world_loader.h"
#endif

namespace rcl::lsp {

bool runtimeVerifyAvailable() {
#ifdef RCL_LSP_WITH_VERIFIER
  return true;
#else
  return false;
#endif
}

CommandOutput runtimeVerify(const CommandContext& context) {
#ifndef RCL_LSP_WITH_VERIFIER
  (void)context;
  throw CommandFailed("rcl.runtimeVerify: this rcl-lsp is built without the runtime verifier");
#else
  const Snapshot& snapshot = context.snapshot;
  std::optional<std::filesystem::path> worldFile;
  if (!context.arguments.empty() && !context.arguments.front().empty()) {
    const std::string& given = context.arguments.front();
    worldFile = std::filesystem::path(pathFromUri(given).value_or(given));
  } else {
    worldFile = findWorldFile(pathFromUri(snapshot.uri).value_or(""), context.settings);
  }
  if (!worldFile) {
    throw CommandFailed("rcl.runtimeVerify: no world to verify against: pass its path, set "
                        "rcl.world, or put an rcl-world.yaml beside the program");
  }
  verifier::World world;
  try {
    world = verifier::loadWorld(*worldFile);
  } catch (const verifier::LoadError& e) {
    throw CommandFailed(std::string("rcl.runtimeVerify: ") + e.what());
  }
  const Compilation& unit = snapshot.unit();
  verifier::VerificationResult result;
  if (unit.hasErrors()) {
    result.status = verifier::VerificationStatus::Error; // rclc verify: compile errors first
    result.state = verifier::initialRuntimeData(world);
  } else {
    result = verifier::verifyProgram(unit, world);
  }
  auto json = verifier::verificationToJson(unit.source(), result,
                                           verifier::allDiagnostics(unit.diagnostics(), result));
  json["world"] = worldFile->string();
  const verifier::PictureInput picture = verifier::verificationPicture(
      world, unit.source(), result,
      unit.source().path() + ": " + std::string(verifier::toString(result.status)));
  json["svg"] = verifier::renderVerificationSvg(world, world.map, picture);
  return CommandOutput{json.dump(), true, result.diagnostics};
#endif
}

} // namespace rcl::lsp
