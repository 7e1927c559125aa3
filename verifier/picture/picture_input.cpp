#include "picture/picture_input.h"

namespace rcl::verifier {

namespace {

int lineOf(const SourceText& source, const TextRange& range) {
  return static_cast<int>(source.lineColumn(range.begin).line);
}

} // namespace

PictureRound pictureRound(const SourceText& source, const VerificationResult& result) {
  PictureRound round;
  for (const VerifiedStep& step : result.verified) {
    if (step.path.size() >= 2) {
      std::optional<PictureClearance> clearance;
      if (step.clearance) {
        clearance = PictureClearance{step.clearance->obstacle,
                                     roundedDownToMillimetre(step.clearance->distance)};
      }
      round.motions.push_back({step.path, lineOf(source, step.range), clearance});
    }
  }
  for (const ExplorationStep& step : result.explore) {
    // A straight-line exploration has no planned path: the robot drives from where the pass
    // leaves it straight to the target.
    std::vector<Pose2D> path =
        step.path.empty() ? std::vector<Pose2D>{result.state.pose, step.target} : step.path;
    round.explore.push_back(
        {step.target, step.goal, std::move(path), lineOf(source, step.instruction)});
  }
  if (result.suspendedAt) {
    round.suspension = PictureSuspension{
        result.state.pose, lineOf(source, result.suspendedAt->range), result.suspendedAt->message};
  }
  return round;
}

std::optional<PictureFailure> pictureFailure(const SourceText& source,
                                             const VerificationResult& result) {
  if (result.status != VerificationStatus::Error) {
    return std::nullopt;
  }
  for (const Diagnostic& d : result.diagnostics) {
    if (d.phase == Phase::Runtime && d.severity == Severity::Error) {
      return PictureFailure{lineOf(source, d.range), d.code, d.message, result.state.pose,
                            result.errorAt};
    }
  }
  return std::nullopt;
}

std::vector<PictureObject> pictureObjects(const World& world, const RuntimeData& state) {
  std::vector<PictureObject> out;
  for (const WorldObject& o : world.objects) {
    const WorldObject* known = state.findObject(o.name);
    const WorldObject& shown = known != nullptr ? *known : o;
    out.push_back({o.name, shown.x, shown.y, shown.sizeX, shown.sizeY, known != nullptr});
  }
  return out;
}

PictureInput verificationPicture(const World& world, const SourceText& source,
                                 const VerificationResult& result, std::string title) {
  PictureInput input;
  input.title = std::move(title);
  input.start = world.start;
  input.footprint = world.robot.paddedFootprint;
  input.rounds.push_back(pictureRound(source, result));
  input.failure = pictureFailure(source, result);
  input.objects = pictureObjects(world, result.state);
  return input;
}

} // namespace rcl::verifier
