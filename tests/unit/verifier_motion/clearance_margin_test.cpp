// Clearance margins (motion/clearance_margin.h) on hand-built maps whose distances follow from
// the geometry, and on seeded random maps against a sampled reference.
#include "motion/clearance_margin.h"
#include "motion/planner.h"
#include "motion/sweep.h"
#include "test_maps.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

namespace rcl::verifier::test {
namespace {

const double kReach = std::hypot(0.275, 0.225); // its circumscribed radius

double radians(double degrees) {
  return degrees * std::numbers::pi / 180;
}

// A 6 x 4 m room with a wall whose south face is y = 3.0 (cells up to y = 3.1).
OccupancyGrid wallNorth() {
  OccupancyGrid map = room(6, 4, kRes);
  fill(map, 0, 3.0, 6, 3.1, OccupancyGrid::kOccupied);
  return map;
}

TEST(ClearanceMargin, ForwardAlongAWallKeepsItsSideDistance) {
  // The footprint's left side is at y = 2.225 all the way: 0.775 m from the wall.
  const auto m = straightMargin(wallNorth(), kRobot, {1, 2, 0}, 2.0);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->distance, 0.775, 1e-9);
  EXPECT_NEAR(m->obstacle.y, 3.0, 1e-9);
  EXPECT_GE(m->obstacle.x, 1 - 0.275 - 1e-9);
  EXPECT_LE(m->obstacle.x, 3 + 0.275 + 1e-9);
  EXPECT_DOUBLE_EQ(roundedDownToMillimetre(m->distance), 0.775);
}

TEST(ClearanceMargin, ForwardTowardAWallEndsAtTheFrontDistance) {
  OccupancyGrid map = room(6, 4, kRes);
  fill(map, 3.0, 0, 3.1, 4, OccupancyGrid::kOccupied); // west face x = 3.0
  const auto forward = straightMargin(map, kRobot, {1, 2, 0}, 1.0);
  ASSERT_TRUE(forward);
  EXPECT_NEAR(forward->distance, 3.0 - 2.275, 1e-9); // the front at x = 2.275 at the end
  EXPECT_NEAR(forward->obstacle.x, 3.0, 1e-9);
  const auto backward = straightMargin(map, kRobot, {2, 2, 0}, -1.0);
  ASSERT_TRUE(backward);
  EXPECT_NEAR(backward->distance, 3.0 - 2.275, 1e-9); // nearest at the start
}

TEST(ClearanceMargin, TurnInPlaceSwingsTheCornersTowardTheWall) {
  OccupancyGrid map = room(6, 4, kRes);
  fill(map, 3.0, 0, 3.1, 4, OccupancyGrid::kOccupied); // west face x = 3.0
  // At (2.5, 2) facing the wall the front is 0.225 m from it; a quarter turn swings a corner
  // through the heading, where it reaches the full circumscribed radius.
  const auto quarter = rotationMargin(map, kRobot, {2.5, 2, 0}, radians(90));
  ASSERT_TRUE(quarter);
  EXPECT_NEAR(quarter->distance, 0.5 - kReach, 1e-9);
  // A 10 degree turn to the left stops short of that: the right front corner, at
  // -atan(0.225/0.275), turns to 10 degrees less.
  const double corner = std::atan2(0.225, 0.275);
  const auto small = rotationMargin(map, kRobot, {2.5, 2, 0}, radians(10));
  ASSERT_TRUE(small);
  EXPECT_NEAR(small->distance, 0.5 - kReach * std::cos(corner - radians(10)), 1e-9);
  // Turning right by 10 degrees swings the other front corner the same way.
  const auto right = rotationMargin(map, kRobot, {2.5, 2, 0}, radians(-10));
  ASSERT_TRUE(right);
  EXPECT_NEAR(right->distance, small->distance, 1e-9);
  // More than a full turn measures the full turn.
  const auto many = rotationMargin(map, kRobot, {2.5, 2, 0}, radians(720));
  ASSERT_TRUE(many);
  EXPECT_NEAR(many->distance, 0.5 - kReach, 1e-9);
}

TEST(ClearanceMargin, TurnPastOneCellMeetsItsCornerWithAnEdge) {
  // One occupied cell [2.0, 2.05] x [2.35, 2.4] above the robot at (2, 2): at the start the
  // top edge (y = 2.225) is 0.125 m below the cell. Turning right, the top edge's left half
  // tilts up under the cell's lower-left corner (2.0, 2.35), which in the robot's frame turns
  // counter-clockwise on a circle of radius 0.35: its distance to the edge line is
  // 0.35 cos(a) - 0.225 after a turn by a, and the edge still spans it while
  // 0.35 sin(a) <= 0.275. The other corners and vertices stay farther.
  OccupancyGrid map = room(4, 4, kRes);
  fill(map, 2.0, 2.35, 2.05, 2.4, OccupancyGrid::kOccupied);
  const auto m = rotationMargin(map, kRobot, {2, 2, 0}, radians(-30));
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->distance, 0.35 * std::cos(radians(30)) - 0.225, 1e-9);
  EXPECT_NEAR(m->obstacle.x, 2.0, 1e-9);
  EXPECT_NEAR(m->obstacle.y, 2.35, 1e-9);
}

TEST(ClearanceMargin, PathTakesTheSmallestOverItsLegsAndTurns) {
  // A corridor 1 m wide (walls' faces at y = 1.5 and 2.5): driving along its middle keeps
  // 0.275 m from the walls, the quarter turn at the end only 0.5 m - the reach.
  OccupancyGrid map = room(6, 4, kRes);
  fill(map, 0, 1.4, 6, 1.5, OccupancyGrid::kOccupied);
  fill(map, 0, 2.5, 6, 2.6, OccupancyGrid::kOccupied);
  const std::vector<Pose2D> straight{{1, 2, 0}, {4, 2, 0}};
  const auto legs = pathMargin(map, kRobot, straight);
  ASSERT_TRUE(legs);
  EXPECT_NEAR(legs->distance, 0.275, 1e-9);
  const std::vector<Pose2D> turning{{1, 2, 0}, {4, 2, 0}, {4, 2, radians(90)}};
  const auto turned = pathMargin(map, kRobot, turning);
  ASSERT_TRUE(turned);
  EXPECT_NEAR(turned->distance, 0.5 - kReach, 1e-9);
  EXPECT_NEAR(turned->obstacle.x, 4.0, 0.3);
}

TEST(ClearanceMargin, GotoPathThroughTheCorridorIsMeasured) {
  OccupancyGrid map = room(6, 4, kRes);
  fill(map, 0, 1.4, 6, 1.5, OccupancyGrid::kOccupied);
  fill(map, 0, 2.5, 6, 2.6, OccupancyGrid::kOccupied);
  const PlanResult plan = planPath(map, kRobot, {1, 2, 0}, {4, 2, 0});
  ASSERT_EQ(plan.verdict, PlanResult::Verdict::Reachable) << plan.method;
  const auto m = pathMargin(map, kRobot, plan.path);
  ASSERT_TRUE(m);
  // The path is free, so the margin is positive, and no path in the corridor keeps more than
  // the centre line's 0.275 m.
  EXPECT_GT(m->distance, 0);
  EXPECT_LE(m->distance, 0.275 + 1e-9);
}

TEST(ClearanceMargin, NoObstacleInRangeIsNone) {
  OccupancyGrid open = room(6, 4, kRes);
  EXPECT_FALSE(straightMargin(open, kRobot, {1, 2, 0}, 2.0));
  EXPECT_FALSE(rotationMargin(open, kRobot, {1, 2, 0}, radians(180)));
  // Unknown cells and the map's edge are not known obstacles.
  fill(open, 0, 3.0, 6, 4, OccupancyGrid::kUnknown);
  EXPECT_FALSE(straightMargin(open, kRobot, {1, 2, 0}, 2.0));
  // A wall farther than the range.
  OccupancyGrid far = room(6, 4, kRes);
  fill(far, 0, 3.5, 6, 4, OccupancyGrid::kOccupied);
  EXPECT_FALSE(straightMargin(far, kRobot, {1, 2, 0}, 2.0)); // 1.275 m from the side
  fill(far, 0, 3.2, 6, 3.3, OccupancyGrid::kOccupied);
  const auto near = straightMargin(far, kRobot, {1, 2, 0}, 2.0);
  ASSERT_TRUE(near);
  EXPECT_NEAR(near->distance, 0.975, 1e-9);
}

TEST(ClearanceMargin, RotatedMapOriginGivesTheSameDistance) {
  OccupancyGrid map = room(6, 4, kRes, OccupancyGrid::kFree, {-1, 0.5, radians(30)});
  // The wall in grid terms 3 m up from the grid's corner; the robot 2 m up, facing along it.
  fill(map, -100, -100, 100, 100, OccupancyGrid::kFree);
  for (int x = 0; x < map.width(); ++x) {
    for (int y = 60; y < 62; ++y) {
      map.set({x, y}, OccupancyGrid::kOccupied);
    }
  }
  const Point2 start = map.gridToWorld({20, 40}); // grid (1 m, 2 m)
  const auto m = straightMargin(map, kRobot, {start.x, start.y, radians(30)}, 2.0);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->distance, 0.775, 1e-9);
}

// The distance between two disjoint convex polygons: nearest at a vertex of one against an
// edge of the other. A plain reference, independent of the library's arcs and hulls.
double polygonDistance(const std::vector<Eigen::Vector2d>& a,
                       const std::vector<Eigen::Vector2d>& b) {
  const auto pointSegment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& s,
                               const Eigen::Vector2d& e) {
    const Eigen::Vector2d d = e - s;
    const double t = std::clamp((p - s).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (p - (s + t * d)).norm();
  };
  double best = INFINITY;
  for (int pass = 0; pass < 2; ++pass) {
    const auto& p = pass == 0 ? a : b;
    const auto& q = pass == 0 ? b : a;
    for (const auto& v : p) {
      for (std::size_t i = 0; i < q.size(); ++i) {
        best = std::min(best, pointSegment(v, q[i], q[(i + 1) % q.size()]));
      }
    }
  }
  return best;
}

// Random free motions on random maps: the margin is never more than the distance at any of
// 400 sampled poses along the motion, and no less than the smallest of those less the farthest
// any footprint point moves between two samples.
TEST(ClearanceMargin, NeverAboveTheSampledDistanceOnRandomMaps) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(0, 1);
  int measured = 0;
  for (int trial = 0; trial < 120; ++trial) {
    OccupancyGrid map = room(4, 4, kRes);
    for (int k = 0; k < 30; ++k) {
      const double x = 4 * u(rng);
      const double y = 4 * u(rng);
      fill(map, x, y, x + 0.3 * u(rng), y + 0.3 * u(rng), OccupancyGrid::kOccupied);
    }
    const Pose2D start{1 + 2 * u(rng), 1 + 2 * u(rng), 2 * std::numbers::pi * u(rng)};
    const bool turn = trial % 2 == 1;
    const double amount = turn ? radians(360 * u(rng) - 180) : 2 * u(rng) - 1;
    const SweepResult sweep = turn ? sweepRotation(map, kRobot, start, amount)
                                   : sweepStraight(map, kRobot, start, amount);
    if (sweep.verdict != SweepResult::Verdict::Free) {
      continue;
    }
    const auto m = turn ? rotationMargin(map, kRobot, start, amount)
                        : straightMargin(map, kRobot, start, amount);
    constexpr int kSamples = 400;
    double sampled = INFINITY;
    for (int i = 0; i <= kSamples; ++i) {
      const double t = static_cast<double>(i) / kSamples;
      const Pose2D pose = turn ? Pose2D{start.x, start.y, start.yaw + t * amount}
                               : Pose2D{start.x + t * amount * std::cos(start.yaw),
                                        start.y + t * amount * std::sin(start.yaw), start.yaw};
      std::vector<Eigen::Vector2d> placed;
      for (const auto& v : kRobot.polygons().front().vertices) {
        placed.emplace_back(pose.x + std::cos(pose.yaw) * v.x() - std::sin(pose.yaw) * v.y(),
                            pose.y + std::sin(pose.yaw) * v.x() + std::cos(pose.yaw) * v.y());
      }
      for (int y = 0; y < map.height(); ++y) {
        for (int x = 0; x < map.width(); ++x) {
          if (map[{x, y}] != OccupancyGrid::kOccupied) {
            continue;
          }
          const double x0 = x * kRes, y0 = y * kRes;
          if (std::hypot(x0 - start.x, y0 - start.y) > 3.0) {
            continue; // farther than any motion here (1 m), the reach and the range together
          }
          sampled = std::min(
              sampled,
              polygonDistance(
                  placed, {{x0, y0}, {x0 + kRes, y0}, {x0 + kRes, y0 + kRes}, {x0, y0 + kRes}}));
        }
      }
    }
    const double travel = (turn ? kReach * std::abs(amount) : std::abs(amount)) / kSamples;
    if (sampled > kMarginRange + travel) {
      EXPECT_FALSE(m) << "trial " << trial;
      continue;
    }
    if (sampled < kMarginRange - travel) {
      ASSERT_TRUE(m) << "trial " << trial;
    }
    if (m) {
      ++measured;
      EXPECT_LE(m->distance, sampled + 1e-9) << "trial " << trial;
      EXPECT_GE(m->distance, sampled - travel - 1e-9) << "trial " << trial;
    }
  }
  EXPECT_GT(measured, 30);
}

} // namespace
} // namespace rcl::verifier::test
