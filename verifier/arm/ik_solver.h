#pragma once
// Position-only inverse kinematics for a KinematicChain: damped least squares on the
// geometric Jacobian's linear rows, inside the joint limits.
//
// Position only, because grasp and set_end give a point (an object's box centre, an x, y, z);
// the tip's orientation is left free, which also lets a 5-DoF arm reach points a 6-D pose
// target would rule out. The solver is deterministic: the same chain, target and options give
// the same q.

#include "world/kinematic_chain.h"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace rcl::verifier {

/// A target counts as reached when the tip is this close to it, metres.
inline constexpr double kIkTolerance = 1e-3;

struct IkOptions {
  double tolerance = kIkTolerance;
  /// Iteration stops below this residual; far below `tolerance`, so an accepted solution has
  /// margin to spare (metres).
  double convergence = 1e-6;
  int maxIterations = 150;
  /// Starting points tried, counting `seed` and the middle of the limits.
  int restarts = 16;
  /// Tried first when given (e.g. the arm's current q), clamped to the limits.
  std::optional<Eigen::VectorXd> seed;
};

struct IkSolution {
  Eigen::VectorXd q; // within the joint limits
  double error = 0;  // |target - fk(q).translation()|, metres
  int iterations = 0;
  bool converged(double tolerance = kIkTolerance) const { return error <= tolerance; }
};

/// The deterministic starting points: `options.seed` if given, the middle of the limits, then a
/// Halton sequence over the limits (continuous joints over [-pi, pi]).
std::vector<Eigen::VectorXd> ikSeeds(const KinematicChain& arm, const IkOptions& options);

/// One damped-least-squares descent from `start` towards `target` (arm root frame). Each step
/// freezes the joints that sit on a limit and are pushed past it, then clamps; the damping
/// adapts (Levenberg-Marquardt style) so steps near singularities stay short.
IkSolution solveIkFrom(const KinematicChain& arm, const Eigen::Vector3d& target,
                       const Eigen::VectorXd& start, const IkOptions& options = {});

/// The first converged descent over ikSeeds(), or the one with the smallest residual when none
/// converges.
IkSolution solveIk(const KinematicChain& arm, const Eigen::Vector3d& target,
                   const IkOptions& options = {});

} // namespace rcl::verifier
