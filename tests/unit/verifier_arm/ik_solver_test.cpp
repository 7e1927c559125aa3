// Position IK: reached targets are hit within the tolerance and inside the joint limits, the
// solver is deterministic, and its speed (printed: the figure the verifier's budget needs).

#include "arm/ik_solver.h"
#include "arm_test_support.h"

#include <chrono>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>

namespace rcl::verifier::test {
namespace {

/// Tip positions of random joint-limited configurations: targets known to be reachable.
std::vector<Eigen::Vector3d> reachableTargets(const KinematicChain& arm, int count, unsigned seed) {
  std::mt19937 random(seed);
  std::vector<Eigen::Vector3d> targets;
  for (int n = 0; n < count; ++n) {
    Eigen::VectorXd q(arm.dof());
    for (int i = 0; i < arm.dof(); ++i) {
      const JointLimits& limits = arm.variableJoint(i).limits;
      q[i] = std::uniform_real_distribution<double>(limits.lower, limits.upper)(random);
    }
    targets.push_back(arm.fk(q).translation());
  }
  return targets;
}

TEST(IkSolver, ReachesRandomReachableTargetsWithinLimits) {
  for (const RobotModel& robot : {exampleRobot(), robotFromUrdf(planarArmUrdf())}) {
    const KinematicChain& arm = robot.arm;
    int solved = 0;
    const std::vector<Eigen::Vector3d> targets = reachableTargets(arm, 300, 7);
    for (const Eigen::Vector3d& target : targets) {
      const IkSolution solution = solveIk(arm, target);
      if (!solution.converged()) {
        ADD_FAILURE() << robot.name << ": no solution for " << target.transpose() << ", residual "
                      << solution.error;
        continue;
      }
      ++solved;
      EXPECT_TRUE(arm.withinLimits(solution.q, 0)) << solution.q.transpose();
      // The residual is recomputed here, not taken from the solver.
      EXPECT_LT((arm.fk(solution.q).translation() - target).norm(), kIkTolerance);
    }
    EXPECT_EQ(solved, static_cast<int>(targets.size())) << robot.name;
  }
}

TEST(IkSolver, Deterministic) {
  const RobotModel robot = exampleRobot();
  const Eigen::Vector3d target(0.35, -0.2, 0.4);
  const IkSolution first = solveIk(robot.arm, target);
  const IkSolution second = solveIk(robot.arm, target);
  ASSERT_TRUE(first.converged());
  EXPECT_EQ(first.q, second.q); // bit for bit
  EXPECT_EQ(first.iterations, second.iterations);
}

TEST(IkSolver, SeedsAreInsideTheLimitsAndTheGivenSeedComesFirst) {
  const KinematicChain& arm = exampleRobot().arm;
  IkOptions options;
  options.restarts = 12;
  Eigen::VectorXd mine = Eigen::VectorXd::Constant(arm.dof(), 9.0); // clamped to the upper limits
  options.seed = mine;
  const std::vector<Eigen::VectorXd> seeds = ikSeeds(arm, options);
  ASSERT_EQ(seeds.size(), 12u);
  EXPECT_EQ(seeds[0], arm.upperLimits());
  EXPECT_TRUE(seeds[1].isZero()); // the example's limits are symmetric: their middle is zero
  for (const Eigen::VectorXd& seed : seeds) {
    EXPECT_TRUE(arm.withinLimits(seed, 0));
  }
  for (std::size_t i = 1; i < seeds.size(); ++i) {
    EXPECT_NE(seeds[i], seeds[i - 1]);
  }
}

TEST(IkSolver, JointLimitsAreNeverLeftEvenWhenTheTargetPullsOut) {
  // Behind the planar arm: only joints past their limits would get there.
  const KinematicChain& arm = robotFromUrdf(planarArmUrdf()).arm;
  const IkSolution solution = solveIk(arm, kPlanarShoulder + Eigen::Vector3d(-0.5, 0, 0));
  EXPECT_FALSE(solution.converged());
  EXPECT_GT(solution.error, 0.1);
  EXPECT_TRUE(arm.withinLimits(solution.q, 0));
}

TEST(IkSolver, MicrobenchmarkTimePerSolve) {
  const RobotModel robot = exampleRobot();
  const std::vector<Eigen::Vector3d> targets = reachableTargets(robot.arm, 500, 11);
  int iterations = 0;
  int converged = 0;
  const auto start = std::chrono::steady_clock::now();
  for (const Eigen::Vector3d& target : targets) {
    const IkSolution solution = solveIk(robot.arm, target);
    iterations += solution.iterations;
    converged += solution.converged() ? 1 : 0;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // A target outside the joint-limited workspace runs every seed: the worst case.
  const Eigen::Vector3d behind(-0.05, 0, -0.6);
  const auto failStart = std::chrono::steady_clock::now();
  const IkSolution failed = solveIk(robot.arm, behind);
  const double failSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - failStart).count();
  std::printf("[ bench    ] IK (example 5-DoF arm, position only): %.1f us per solve over %zu "
              "reachable targets, %.1f iterations on average; all seeds (%s): %.1f us\n",
              1e6 * seconds / static_cast<double>(targets.size()), targets.size(),
              static_cast<double>(iterations) / static_cast<double>(targets.size()),
              failed.converged() ? "converged" : "no solution", 1e6 * failSeconds);
  EXPECT_EQ(converged, static_cast<int>(targets.size()));
}

} // namespace
} // namespace rcl::verifier::test
