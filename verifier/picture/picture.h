#pragma once
// A picture of what the runtime verifier saw, as SVG: the map (free, occupied, unknown), the
// robot's footprint along its planned paths, exploration targets, the suspension point, the
// failing instruction's place, the objects (detected and hidden), and a legend. For someone
// reviewing a program an LLM wrote: `rclc verify --svg`, `rclc run --svg`, the language server.
//
// The input is plain data (PictureInput), so one pass of the verifier, the rounds of the closed
// loop or a test can all be drawn; picture_input.h builds it from a VerificationResult.
//
// Output rules:
// - Deterministic: the same input gives the same bytes (fixed number formatting, no clocks).
// - Bounded: the map is drawn as merged runs of cells, downsampled until at most
//   kMaxMapRects rectangles remain, so even a 2000 x 2000 noisy map stays a few MB.
// - Stable ids for tests and tools: g#map (with path#map-free, path#map-occupied), g#paths
//   (polyline.path per motion), g#footprints, g#clearance (a .clearance-point ring per motion
//   at the obstacle point nearest it, with data-line and data-metres; labelled "0.144 m" unless
//   another label lies close, the smallest one bold), g#explore (.explore-target markers),
//   g#objects, g#suspension, g#failure, g#legend.
#include "world/footprint.h"
#include "world/occupancy_grid.h"
#include "world/pose2d.h"
#include "world/world.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace rcl::verifier {

/// The most rectangles the map layer may hold (about 25 bytes each).
inline constexpr std::size_t kMaxMapRects = 60000;

/// How close a motion came to a known obstacle (motion/clearance_margin.h).
struct PictureClearance {
  Point2 at;         // the obstacle's nearest point, map frame
  double metres = 0; // the margin, rounded down to the millimetre
};

/// One motion the verifier passed: the poses the robot follows, the program line, and its
/// clearance margin (unset: no known obstacle in range).
struct PictureMotion {
  std::vector<Pose2D> path;
  int line = 0;
  std::optional<PictureClearance> clearance;
};

/// I*: drive to `target` (known free space) so the map gets updated toward `goal`.
struct PictureExploration {
  Pose2D target;
  Pose2D goal;
  std::vector<Pose2D> path;
  int line = 0;
};

/// Where a pass stopped to wait for execution (a value, an exploration, the step limit).
struct PictureSuspension {
  Pose2D robot; // the predicted pose when it suspends
  int line = 0;
  std::string reason;
};

/// One verification pass (one round of the closed loop).
struct PictureRound {
  std::vector<PictureMotion> motions;
  std::vector<PictureExploration> explore;
  std::optional<PictureSuspension> suspension;
};

/// The failing instruction: its line, the error text and where it happened.
struct PictureFailure {
  int line = 0;
  std::string code;    // R001
  std::string message; // the diagnostic's message
  Pose2D robot;        // the robot's pose when the instruction starts
  /// The collision's contact point or blocked target (VerificationResult::errorAt); unset
  /// when the error has no place, then the robot's pose is marked.
  std::optional<Point2> at;
};

struct PictureObject {
  std::string name;
  double x = 0; // centre of its footprint, map frame
  double y = 0;
  double sizeX = 0;
  double sizeY = 0;
  bool detected = true; // false: hidden from the verifier (not yet seen)
};

struct PictureInput {
  std::string title; // e.g. "fetch_bottle.rcl: error" (empty: none)
  Pose2D start;
  Footprint footprint; // base_link frame, usually the padded footprint
  std::vector<PictureRound> rounds;
  std::optional<PictureFailure> failure;
  std::vector<PictureObject> objects;
  /// Metres between footprints drawn along a path (the ends are always drawn).
  double footprintSpacing = 0.6;
};

/// The picture as a standalone SVG document. `map` is the grid to draw (the start map for one
/// pass, the updated map for a closed-loop run); `world` names the robot and the map in the
/// legend.
std::string renderVerificationSvg(const World& world, const OccupancyGrid& map,
                                  const PictureInput& input);

} // namespace rcl::verifier
