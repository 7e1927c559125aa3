#include "arm/ik_solver.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace rcl::verifier {
namespace {

// Damping, in metres: lambda^2 is added to J J^T. Small enough not to slow convergence far
// from singularities, raised when a step makes things worse.
constexpr double kInitialDamping = 0.05;
constexpr double kMinDamping = 1e-4;
constexpr double kMaxDamping = 10.0; // beyond this the steps are negligible: a local minimum
// Largest joint change per step (radians or metres): the Jacobian is only a local model.
constexpr double kMaxStep = 0.5;
// Progress check: a descent that gains less than this over kStallWindow iterations is stuck in
// a local minimum or a limit corner; another seed is a better use of the time.
constexpr int kStallWindow = 10;
constexpr double kStallGain = 1e-5; // metres
// A joint this close to a limit counts as on it.
constexpr double kLimitSlack = 1e-12;

double radicalInverse(int index, int base) {
  double result = 0;
  double fraction = 1.0 / base;
  for (int i = index; i > 0; i /= base) {
    result += fraction * (i % base);
    fraction /= base;
  }
  return result;
}

constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};

/// Where seeds for joint i range: its limits, or one turn for an unbounded joint.
std::pair<double, double> seedRange(const KinematicChain& arm, int i) {
  const JointLimits& limits = arm.variableJoint(i).limits;
  const double lower = std::isfinite(limits.lower) ? limits.lower : -std::numbers::pi;
  const double upper = std::isfinite(limits.upper) ? limits.upper : std::numbers::pi;
  return {lower, upper};
}

} // namespace

std::vector<Eigen::VectorXd> ikSeeds(const KinematicChain& arm, const IkOptions& options) {
  std::vector<Eigen::VectorXd> seeds;
  const int n = arm.dof();
  if (options.seed && options.seed->size() == n) {
    seeds.push_back(arm.clampToLimits(*options.seed));
  }
  Eigen::VectorXd middle(n);
  for (int i = 0; i < n; ++i) {
    const auto [lower, upper] = seedRange(arm, i);
    middle[i] = (lower + upper) / 2;
  }
  seeds.push_back(middle);
  // Halton points (index from 1: index 0 is the lower corner) spread the rest over the box.
  for (int index = 1; static_cast<int>(seeds.size()) < std::max(options.restarts, 1); ++index) {
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) {
      const auto [lower, upper] = seedRange(arm, i);
      const int base = kPrimes[static_cast<std::size_t>(i) % std::size(kPrimes)];
      q[i] = lower + (upper - lower) * radicalInverse(index, base);
    }
    seeds.push_back(q);
  }
  return seeds;
}

IkSolution solveIkFrom(const KinematicChain& arm, const Eigen::Vector3d& target,
                       const Eigen::VectorXd& start, const IkOptions& options) {
  const int n = arm.dof();
  const Eigen::VectorXd lower = arm.lowerLimits();
  const Eigen::VectorXd upper = arm.upperLimits();
  IkSolution best;
  best.q = arm.clampToLimits(start);
  Eigen::Vector3d residual = target - arm.fk(best.q).translation();
  best.error = residual.norm();
  double damping = kInitialDamping;
  double windowStartError = best.error;
  for (; best.iterations < options.maxIterations; ++best.iterations) {
    if (best.error < options.convergence || n == 0) {
      break;
    }
    if (best.iterations % kStallWindow == kStallWindow - 1) {
      if (windowStartError - best.error < kStallGain && best.error > options.tolerance) {
        break;
      }
      windowStartError = best.error;
    }
    Eigen::Matrix<double, 3, Eigen::Dynamic> jacobian =
        arm.jacobian(best.q).topRows<3>(); // position only
    // A joint on a limit that the descent pushes further out would be clamped back every step
    // and waste the step; taking its column out lets the others do the work.
    const Eigen::VectorXd gradient = jacobian.transpose() * residual;
    for (int i = 0; i < n; ++i) {
      const bool atLower = best.q[i] <= lower[i] + kLimitSlack && gradient[i] < 0;
      const bool atUpper = best.q[i] >= upper[i] - kLimitSlack && gradient[i] > 0;
      if (atLower || atUpper) {
        jacobian.col(i).setZero();
      }
    }
    const Eigen::Matrix3d jjt = jacobian * jacobian.transpose();
    Eigen::VectorXd step =
        jacobian.transpose() *
        (jjt + damping * damping * Eigen::Matrix3d::Identity()).ldlt().solve(residual);
    const double largest = step.lpNorm<Eigen::Infinity>();
    if (largest > kMaxStep) {
      step *= kMaxStep / largest;
    }
    const Eigen::VectorXd candidate = arm.clampToLimits(best.q + step);
    const Eigen::Vector3d candidateResidual = target - arm.fk(candidate).translation();
    if (candidateResidual.norm() < best.error) {
      best.q = candidate;
      residual = candidateResidual;
      best.error = residual.norm();
      damping = std::max(damping * 0.5, kMinDamping);
    } else {
      damping *= 4;
      if (damping > kMaxDamping) {
        break; // no descent left from here: a local minimum or a limit corner
      }
    }
  }
  return best;
}

IkSolution solveIk(const KinematicChain& arm, const Eigen::Vector3d& target,
                   const IkOptions& options) {
  IkSolution best;
  best.error = std::numeric_limits<double>::infinity();
  for (const Eigen::VectorXd& seed : ikSeeds(arm, options)) {
    IkSolution solution = solveIkFrom(arm, target, seed, options);
    const bool done = solution.converged(options.tolerance);
    if (solution.error < best.error) {
      best = std::move(solution);
    }
    if (done) {
      break;
    }
  }
  return best;
}

} // namespace rcl::verifier
