#pragma once
// PictureInput from what the verifier returned, so `rclc verify --svg`, `rclc run --svg` (one
// round per pass) and the language server draw the same thing.
#include "picture/picture.h"
#include "runtime/verification.h"

#include <string>

namespace rcl::verifier {

/// One pass as a round: its motions (verified steps with a path), exploration steps and
/// suspension (at the pose the verifier predicts when it suspends).
PictureRound pictureRound(const SourceText& source, const VerificationResult& result);

/// The failing instruction of a pass that ended in an error (its first runtime error), with
/// the place it happened (VerificationResult::errorAt); nullopt when the pass has none.
std::optional<PictureFailure> pictureFailure(const SourceText& source,
                                             const VerificationResult& result);

/// Every object of the world: detected when `state` knows it (at the position it has there),
/// hidden otherwise.
std::vector<PictureObject> pictureObjects(const World& world, const RuntimeData& state);

/// The whole picture of one pass from the world's start: start pose, padded footprint, one
/// round, the failure, the objects. `title` is shown on top.
PictureInput verificationPicture(const World& world, const SourceText& source,
                                 const VerificationResult& result, std::string title);

} // namespace rcl::verifier
