// Properties on seeded random maps:
// - planPath says Reachable exactly when the test's own search finds a path. For a disk
//   footprint the grid abstraction is exact, so the test's search is plain geometry: a cell
//   is passable when its centre is farther than the radius from every blocked cell (brute
//   force), a straight step needs both ends passable, a diagonal step needs the segment
//   farther than the radius from every blocked cell.
// - no motion that sweepStraight / sweepRotation pass as Free covers a cell that is not known
//   free, by the test's own rasterisation at fine steps; a blocked motion is free up to
//   safeAmount and its contact cell has the reported class.
#include "motion/planner.h"
#include "motion/sweep.h"
#include "test_maps.h"

#include <cmath>
#include <deque>
#include <gtest/gtest.h>
#include <random>

namespace rcl::verifier::test {
namespace {

bool blocked(const OccupancyGrid& map, int x, int y) {
  return !map.contains({x, y}) || map[Cell{x, y}] != OccupancyGrid::kFree;
}

double pointToSquare(double px, double py, int bx, int by) { // cell units
  const double dx = std::max({bx - px, 0.0, px - (bx + 1)});
  const double dy = std::max({by - py, 0.0, py - (by + 1)});
  return std::hypot(dx, dy);
}

double pointToSegment(double px, double py, double ax, double ay, double bx, double by) {
  const double vx = bx - ax;
  const double vy = by - ay;
  const double t = std::clamp(((px - ax) * vx + (py - ay) * vy) / (vx * vx + vy * vy), 0.0, 1.0);
  return std::hypot(ax + t * vx - px, ay + t * vy - py);
}

// The reference: BFS over cell centres, everything in cell units.
bool referenceReachable(const OccupancyGrid& map, double radius, Cell start, Cell goal) {
  const int w = map.width();
  const int h = map.height();
  const int reach = static_cast<int>(std::ceil(radius)) + 2;
  std::vector<std::pair<int, int>> blockedCells;
  for (int y = -1; y <= h; ++y) {
    for (int x = -1; x <= w; ++x) {
      if (blocked(map, x, y)) {
        blockedCells.emplace_back(x, y);
      }
    }
  }
  const auto clearPoint = [&](int x, int y) {
    for (const auto& [bx, by] : blockedCells) {
      if (std::abs(bx - x) <= reach && std::abs(by - y) <= reach &&
          pointToSquare(x + 0.5, y + 0.5, bx, by) <= radius) {
        return false;
      }
    }
    return true;
  };
  const auto clearDiagonal = [&](int x, int y, int nx, int ny) {
    const double ax = x + 0.5, ay = y + 0.5, bx = nx + 0.5, by = ny + 0.5;
    for (const auto& [cx, cy] : blockedCells) {
      if (std::abs(cx - x) > reach + 1 || std::abs(cy - y) > reach + 1) {
        continue;
      }
      double d = std::min(pointToSquare(ax, ay, cx, cy), pointToSquare(bx, by, cx, cy));
      for (const auto& [qx, qy] :
           {std::pair{cx, cy}, {cx + 1, cy}, {cx, cy + 1}, {cx + 1, cy + 1}}) {
        d = std::min(d, pointToSegment(qx, qy, ax, ay, bx, by));
      }
      if (d <= radius) {
        return false;
      }
    }
    return true;
  };
  std::vector<char> passable(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      passable[static_cast<std::size_t>(y) * w + x] = clearPoint(x, y);
    }
  }
  const auto ok = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && passable[static_cast<std::size_t>(y) * w + x];
  };
  if (!ok(start.x, start.y) || !ok(goal.x, goal.y)) {
    return false;
  }
  std::vector<char> seen(passable.size(), 0);
  std::deque<Cell> queue{start};
  seen[static_cast<std::size_t>(start.y) * w + start.x] = 1;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    if (c == goal) {
      return true;
    }
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = c.x + dx;
        const int ny = c.y + dy;
        if ((dx == 0 && dy == 0) || !ok(nx, ny) || seen[static_cast<std::size_t>(ny) * w + nx]) {
          continue;
        }
        if (dx != 0 && dy != 0 && !clearDiagonal(c.x, c.y, nx, ny)) {
          continue;
        }
        seen[static_cast<std::size_t>(ny) * w + nx] = 1;
        queue.push_back({nx, ny});
      }
    }
  }
  return false;
}

// Rectangles of obstacles and of unknown on a free map.
OccupancyGrid randomMap(std::mt19937& rng, int side, double resolution, int obstacles,
                        int unknowns) {
  OccupancyGrid map(side, side, resolution, {}, OccupancyGrid::kFree);
  std::uniform_int_distribution<int> where(0, side - 1);
  std::uniform_int_distribution<int> size(1, side / 4);
  for (int i = 0; i < obstacles + unknowns; ++i) {
    const int x0 = where(rng);
    const int y0 = where(rng);
    const int w = size(rng);
    const int h =
        std::uniform_int_distribution<int>(1, 3)(rng) == 1 ? size(rng) : 1 + size(rng) / 3;
    for (int y = y0; y < std::min(side, y0 + h); ++y) {
      for (int x = x0; x < std::min(side, x0 + w); ++x) {
        map.set({x, y}, i < obstacles ? OccupancyGrid::kOccupied : OccupancyGrid::kUnknown);
      }
    }
  }
  return map;
}

TEST(Property, PlanPathAgreesWithAnIndependentSearchForADisk) {
  // 3.1 cells: no cell-centre-to-square or diagonal-to-corner distance lies within an eighth
  // of a cell above it, so the sweeps' conservative growth never changes an answer.
  constexpr double kRes = 0.1;
  constexpr double kRadiusCells = 3.1;
  const Footprint robot = disk(kRadiusCells * kRes);
  std::mt19937 rng(20261214);
  int reachable = 0;
  int unreachable = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const OccupancyGrid map = randomMap(rng, 32, kRes, 6, trial % 3 == 0 ? 2 : 0);
    std::uniform_int_distribution<int> where(0, 31);
    const Cell s{where(rng), where(rng)};
    const Cell g{where(rng), where(rng)};
    const Point2 sp = map.cellCenter(s);
    const Point2 gp = map.cellCenter(g);
    const Pose2D start{sp.x, sp.y, 0};
    const Pose2D goal{gp.x, gp.y, std::uniform_real_distribution<double>(-3, 3)(rng)};
    if (checkPose(map, robot, start).verdict != SweepResult::Verdict::Free) {
      continue;
    }
    const PlanResult plan = planPath(map, robot, start, goal);
    const bool reference = referenceReachable(map, kRadiusCells, s, g);
    ASSERT_EQ(plan.verdict == V::Reachable, reference)
        << "trial " << trial << ": planner says " << toString(plan.verdict) << " (" << plan.method
        << ": " << plan.reason << ")";
    if (reference) {
      ++reachable;
      EXPECT_EQ(pathProblem(map, robot, plan.path), "") << "trial " << trial;
    } else {
      ++unreachable;
    }
  }
  // Both answers occur often enough to mean something.
  EXPECT_GT(reachable, 25);
  EXPECT_GT(unreachable, 25);
}

TEST(Property, RectangleVerdictsBracketTheGridBounds) {
  // For a rectangle: Reachable whenever the reference finds a path for the circumscribed disk
  // (sufficient), never Reachable when it finds none for the inscribed disk (necessary).
  constexpr double kRes = 0.05;
  const Footprint robot = rectangle(0.55, 0.35); // inscribed 0.175, circumscribed 0.326
  std::mt19937 rng(99);
  int decidedByLattice = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const OccupancyGrid map = randomMap(rng, 40, kRes, 7, 0);
    std::uniform_int_distribution<int> where(0, 39);
    const Cell s{where(rng), where(rng)};
    const Cell g{where(rng), where(rng)};
    const Point2 sp = map.cellCenter(s);
    const Point2 gp = map.cellCenter(g);
    const Pose2D start{sp.x, sp.y, 0};
    const Pose2D goal{gp.x, gp.y, 0};
    if (checkPose(map, robot, start).verdict != SweepResult::Verdict::Free ||
        checkPose(map, robot, goal).verdict != SweepResult::Verdict::Free) {
      continue;
    }
    const PlanResult plan = planPath(map, robot, start, goal);
    // The grid bounds are decided with a small slack (the sweep's growth) on either side.
    if (referenceReachable(map, 0.326 / kRes + 0.2, s, g)) {
      EXPECT_EQ(plan.verdict, V::Reachable) << "trial " << trial;
    }
    if (!referenceReachable(map, 0.175 / kRes - 0.01, s, g)) {
      EXPECT_NE(plan.verdict, V::Reachable) << "trial " << trial;
    }
    if (plan.verdict == V::Reachable) {
      EXPECT_EQ(pathProblem(map, robot, plan.path), "") << "trial " << trial;
      decidedByLattice += isNarrowPassageStage(plan.method);
    }
  }
  EXPECT_GT(decidedByLattice, 0); // the narrow-passage stage was exercised
}

TEST(Property, NothingASweepPassesCoversABlockedCell) {
  constexpr double kRes = 0.05;
  const Footprint robot = rectangle(0.55, 0.45);
  std::mt19937 rng(5);
  int free = 0;
  int stopped = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const OccupancyGrid map = randomMap(rng, 60, kRes, 5, 2);
    std::uniform_real_distribution<double> coordinate(0.3, 2.7);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    const Pose2D start{coordinate(rng), coordinate(rng), angle(rng)};
    if (checkPose(map, robot, start).verdict != SweepResult::Verdict::Free) {
      continue;
    }
    for (int motion = 0; motion < 4; ++motion) {
      const bool straight = motion % 2 == 0;
      const double amount =
          straight ? std::uniform_real_distribution<double>(-2, 2)(rng) : angle(rng);
      const SweepResult r = straight ? sweepStraight(map, robot, start, amount)
                                     : sweepRotation(map, robot, start, amount);
      const Pose2D stop = r.verdict == SweepResult::Verdict::Free ? r.end : r.lastFree;
      ASSERT_FALSE(rasterMotionBlocked(map, robot, start, stop, kRes / 10))
          << "trial " << trial << " motion " << motion << " amount " << amount << ": "
          << toString(r.verdict) << " safe " << r.safeAmount;
      if (r.verdict == SweepResult::Verdict::Free) {
        ++free;
        continue;
      }
      ++stopped;
      const auto cell = map.worldToCell(r.contact);
      if (r.verdict == SweepResult::Verdict::Collision) {
        ASSERT_TRUE(cell && map[*cell] == OccupancyGrid::kOccupied);
      } else if (r.verdict == SweepResult::Verdict::Unknown) {
        ASSERT_TRUE(cell && map[*cell] == OccupancyGrid::kUnknown);
      } else {
        ASSERT_FALSE(cell.has_value());
      }
      // The motion is blocked for real: the first blocked sample lies under half a cell past
      // safeAmount, and there the footprint grown by the sweep's eighth of a cell meets a
      // non-free cell.
      const double past = r.safeAmount + (straight ? kRes / 2 : kRes / 2 / robot.boundingRadius());
      const double sign = amount < 0 ? -1 : 1;
      const Pose2D beyond = straight
                                ? Pose2D{start.x + std::cos(start.yaw) * sign * past,
                                         start.y + std::sin(start.yaw) * sign * past, start.yaw}
                                : Pose2D{start.x, start.y, start.yaw + sign * past};
      EXPECT_TRUE(rasterMotionBlocked(map, robot.inflated(0.15 * kRes), start, beyond, kRes / 10))
          << "trial " << trial << " motion " << motion;
    }
  }
  EXPECT_GT(free, 50);
  EXPECT_GT(stopped, 50);
}

} // namespace
} // namespace rcl::verifier::test
