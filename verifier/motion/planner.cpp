#include "motion/planner.h"

#include "motion/footprint_geometry.h"
#include "motion/grid_frame.h"
#include "motion/grid_search.h"
#include "motion/lattice.h"
#include "motion/map_cache.h"
#include "motion/ompl_stage.h"
#include "motion/plan_memo.h"
#include "support/enum_names.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rcl::verifier {
namespace {

using motion::Belief;
using motion::Lattice;
using motion::LatticeEnd;
using motion::LatticeNode;
using motion::MapFields;
using motion::Regions;

// A link swept with the search's own belief: free is all it needs to be.
bool acceptable(const SweepResult& link) {
  return link.verdict == SweepResult::Verdict::Free;
}

Point2 centreOf(const OccupancyGrid& map, Cell cell) {
  return map.cellCenter(cell);
}

// One planning problem: the map, the footprint, the two real poses and the cached fields.
class Planner {
public:
  Planner(const OccupancyGrid& map, const Footprint& footprint, Pose2D start, Pose2D goal)
      : map_(map), footprint_(footprint), start_(start), goal_(goal),
        fields_(motion::mapFields(map, motion::anyYawRadius(footprint),
                                  motion::inscribedRadius(footprint))),
        startCell_(map.worldToCellUnbounded({start.x, start.y})),
        goalCell_(map.worldToCellUnbounded({goal.x, goal.y})) {}

  const MapFields& fields() const { return *fields_; }

  // Lattice ends for the start: translate at the start yaw to a nearby cell centre, then (on
  // a cell that is not any-yaw) turn to a neighbouring bin.
  std::vector<LatticeEnd> startEnds(const Lattice& lattice, Belief belief) const {
    return endsAround(lattice, belief, start_, startCell_, Way::Leave);
  }

  // Lattice ends for the goal: from a nearby cell centre, turn to the goal yaw and translate.
  std::vector<LatticeEnd> goalEnds(const Lattice& lattice, Belief belief) const {
    return endsAround(lattice, belief, goal_, goalCell_, Way::Arrive);
  }

  static bool connected(const Regions& regions, const OccupancyGrid& map,
                        const std::vector<LatticeEnd>& a, const std::vector<LatticeEnd>& b) {
    for (const LatticeEnd& x : a) {
      const auto lx = regions.label(map.index(x.node.cell));
      for (const LatticeEnd& y : b) {
        if (lx >= 0 && lx == regions.label(map.index(y.node.cell))) {
          return true;
        }
      }
    }
    return false;
  }

  // Poses of a lattice path: a turn at a node, then a straight move at the edge's yaw.
  std::vector<Pose2D> poses(const Lattice& lattice, const std::vector<LatticeNode>& nodes) const {
    std::vector<Pose2D> out{start_};
    const auto push = [&](Pose2D p) {
      const Pose2D& last = out.back();
      if (std::abs(last.x - p.x) > 1e-12 || std::abs(last.y - p.y) > 1e-12 ||
          std::abs(motion::wrapAngle(last.yaw - p.yaw)) > 1e-12) {
        out.push_back(p);
      }
    };
    const auto at = [&](const LatticeNode& n, double yaw) {
      const Point2 c = centreOf(map_, n.cell);
      return Pose2D{c.x, c.y, yaw};
    };
    const int any = lattice.anyYawBin();
    push(at(nodes.front(), start_.yaw));
    if (nodes.front().bin != any) {
      push(at(nodes.front(), mapYaw(lattice, nodes.front().bin)));
    }
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
      const LatticeNode& a = nodes[i];
      const LatticeNode& b = nodes[i + 1];
      if (a.cell == b.cell) {
        push(at(b, mapYaw(lattice, b.bin)));
        continue;
      }
      const int bin = lattice.edgeBin(a, b);
      const Point2 pa = centreOf(map_, a.cell);
      const Point2 pb = centreOf(map_, b.cell);
      const double yaw = bin == any ? std::atan2(pb.y - pa.y, pb.x - pa.x) : mapYaw(lattice, bin);
      // Merge straight runs: replace the last pose when it was reached by the same move.
      if (out.size() >= 2) {
        const Pose2D& p = out[out.size() - 2];
        const Pose2D& q = out.back();
        const bool sameYaw = std::abs(motion::wrapAngle(q.yaw - yaw)) < 1e-9 &&
                             std::abs(motion::wrapAngle(p.yaw - yaw)) < 1e-9;
        const double cross = (q.x - p.x) * (pb.y - q.y) - (q.y - p.y) * (pb.x - q.x);
        const double dot = (q.x - p.x) * (pb.x - q.x) + (q.y - p.y) * (pb.y - q.y);
        if (sameYaw && std::abs(cross) < 1e-12 && dot > 0 && nodes[i].bin == any) {
          out.back() = at(b, yaw);
          continue;
        }
      }
      push(at(a, yaw));
      push(at(b, yaw));
    }
    push(at(nodes.back(), goal_.yaw));
    push(goal_);
    return out;
  }

  // The exploration step: walk an optimistic path while it stays valid on the pessimistic
  // lattice; the last valid node is I*.
  Pose2D exploreTarget(const std::vector<LatticeNode>& optimisticNodes) const {
    const Lattice pessimistic(map_, footprint_, *fields_, Belief::Pessimistic);
    const Lattice optimistic(map_, footprint_, *fields_, Belief::Optimistic);
    const auto starts = startEnds(pessimistic, Belief::Pessimistic);
    const auto translate = [&](const LatticeNode& n) {
      // An any-yaw node of the optimistic lattice is one pessimistically only if the cell is.
      return LatticeNode{n.cell, n.bin == optimistic.anyYawBin() ? pessimistic.anyYawBin() : n.bin};
    };
    const LatticeNode first = translate(optimisticNodes.front());
    bool startOk = false;
    for (const LatticeEnd& e : starts) {
      startOk = startOk || e.node == first;
    }
    if (!startOk) {
      return start_;
    }
    std::size_t last = 0;
    for (std::size_t i = 0; i + 1 < optimisticNodes.size(); ++i) {
      const LatticeNode next = translate(optimisticNodes[i + 1]);
      if (!pessimistic.poseFree(next.cell, next.bin) ||
          pessimistic.edgeBin(translate(optimisticNodes[i]), next) < 0) {
        break;
      }
      last = i + 1;
    }
    const LatticeNode n = translate(optimisticNodes[last]);
    const Point2 c = centreOf(map_, n.cell);
    double yaw = 0;
    if (n.bin != pessimistic.anyYawBin()) {
      yaw = mapYaw(pessimistic, n.bin);
    } else {
      // Face the way the path goes on, toward the unknown.
      const Point2 towards = last + 1 < optimisticNodes.size()
                                 ? centreOf(map_, optimisticNodes[last + 1].cell)
                                 : Point2{goal_.x, goal_.y};
      yaw = std::atan2(towards.y - c.y, towards.x - c.x);
      if (towards.x == c.x && towards.y == c.y) {
        yaw = goal_.yaw;
      }
    }
    return {c.x, c.y, yaw};
  }

  // The reachable any-yaw cell nearest the goal, facing it; the start when none is.
  Pose2D nearestReachable(const std::vector<LatticeEnd>& starts,
                          const std::optional<LatticeNode>& latticeClosest,
                          const Lattice& lattice) const {
    std::vector<std::int32_t> labels;
    for (const LatticeEnd& s : starts) {
      const auto l = fields_->anyYaw.label(map_.index(s.node.cell));
      if (l >= 0) {
        labels.push_back(l);
      }
    }
    const Point2 g = map_.worldToGrid({goal_.x, goal_.y});
    double best = std::numeric_limits<double>::infinity();
    std::optional<Cell> bestCell;
    if (!labels.empty()) {
      // Row-major over the runs, and the smallest x among a run's nearest cells: the first
      // nearest cell of a scan over every cell, so ties break as they always have.
      const Regions& regions = fields_->anyYaw;
      for (int y = 0; y < regions.height; ++y) {
        for (auto k = regions.rowStart[y]; k < regions.rowStart[y + 1]; ++k) {
          const Regions::Run& run = regions.runs[k];
          if (std::find(labels.begin(), labels.end(), run.label) == labels.end()) {
            continue;
          }
          const double wanted = std::isfinite(g.x) ? std::ceil(g.x - 1.0) : run.x0;
          const double nearestX =
              std::clamp(wanted, static_cast<double>(run.x0), static_cast<double>(run.x1 - 1));
          const Cell c{static_cast<int>(nearestX), y};
          const double d = std::hypot(c.x + 0.5 - g.x, c.y + 0.5 - g.y);
          if (d < best) {
            best = d;
            bestCell = c;
          }
        }
      }
    }
    std::optional<double> fixedYaw;
    if (latticeClosest) {
      const Cell c = latticeClosest->cell;
      const double d = std::hypot(c.x + 0.5 - g.x, c.y + 0.5 - g.y);
      if (d < best) {
        best = d;
        bestCell = c;
        if (latticeClosest->bin != lattice.anyYawBin()) {
          fixedYaw = mapYaw(lattice, latticeClosest->bin);
        }
      }
    }
    if (!bestCell) {
      return start_;
    }
    const Point2 c = centreOf(map_, *bestCell);
    const double facing =
        (c.x == goal_.x && c.y == goal_.y) ? goal_.yaw : std::atan2(goal_.y - c.y, goal_.x - c.x);
    return {c.x, c.y, fixedYaw.value_or(facing)};
  }

  double mapYaw(const Lattice& lattice, int bin) const {
    return motion::wrapAngle(lattice.yawOf(bin) + map_.origin().yaw);
  }

private:
  // Whether the real pose is left (the start) or arrived at (the goal): the same motions, in
  // the opposite order and direction.
  enum class Way { Leave, Arrive };

  // The lattice ends of `pose` (in `cell`): the straight move between it and a nearby cell
  // centre at its yaw, and on a cell that is not any-yaw the turn at that centre between its
  // yaw and a neighbouring bin; leaving moves then turns, arriving turns then moves.
  std::vector<LatticeEnd> endsAround(const Lattice& lattice, Belief belief, Pose2D pose, Cell cell,
                                     Way way) const {
    const bool leave = way == Way::Leave;
    std::vector<LatticeEnd> ends;
    for (const Cell c : around(cell)) {
      if (!lattice.passable(c)) {
        continue;
      }
      const Point2 centre = centreOf(map_, c);
      const SweepResult link = leave
                                   ? sweepSegment(map_, footprint_, pose, centre, belief)
                                   : sweepSegment(map_, footprint_, {centre.x, centre.y, pose.yaw},
                                                  {pose.x, pose.y}, belief);
      if (!acceptable(link)) {
        continue;
      }
      const double cost = link.safeAmount / map_.resolution();
      if (lattice.anyYaw(c)) {
        ends.push_back({{c, lattice.anyYawBin()}, cost});
        continue;
      }
      for (const int bin : binsAround(lattice, pose.yaw)) {
        const double binYaw = mapYaw(lattice, bin);
        const double turn = leave ? turnBetween(pose.yaw, binYaw) : turnBetween(binYaw, pose.yaw);
        const SweepResult rotation = sweepRotation(
            map_, footprint_, {centre.x, centre.y, leave ? pose.yaw : binYaw}, turn, belief);
        if (acceptable(rotation)) {
          ends.push_back({{c, bin}, cost + std::abs(turn) * fields_->outerCells});
        }
      }
    }
    return ends;
  }

  static std::vector<Cell> around(Cell c) {
    std::vector<Cell> cells{c}; // the cell under the pose first: its link is the shortest
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx != 0 || dy != 0) {
          cells.push_back({c.x + dx, c.y + dy});
        }
      }
    }
    return cells;
  }

  std::vector<int> binsAround(const Lattice& lattice, double mapFrameYaw) const {
    const auto [low, high] = lattice.binsAround(mapFrameYaw - map_.origin().yaw);
    return low == high ? std::vector<int>{low} : std::vector<int>{low, high};
  }

  const OccupancyGrid& map_;
  const Footprint& footprint_;
  Pose2D start_;
  Pose2D goal_;
  std::shared_ptr<const MapFields> fields_;
  Cell startCell_;
  Cell goalCell_;
};

std::vector<LatticeNode> asNodes(const std::vector<Cell>& cells, int anyBin) {
  std::vector<LatticeNode> nodes;
  nodes.reserve(cells.size());
  for (const Cell c : cells) {
    nodes.push_back({c, anyBin});
  }
  return nodes;
}

std::vector<motion::SearchEnd> anyYawEnds(const std::vector<LatticeEnd>& ends, int anyBin) {
  std::vector<motion::SearchEnd> out;
  for (const LatticeEnd& e : ends) {
    if (e.node.bin == anyBin) {
      out.push_back({e.node.cell, e.cost});
    }
  }
  return out;
}

void requireFinite(Pose2D p, const char* what) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) {
    throw std::invalid_argument(std::string("planPath: ") + what + " pose must be finite");
  }
}

PlanResult undecided(PlanResult& result, const SearchBudget& budget, const char* stage) {
  result.verdict = PlanResult::Verdict::Undecided;
  result.method = stage;
  result.reason = "undecided: search budget exhausted (" + budget.why() + ")";
  return result;
}

} // namespace

PlanResult planPath(const OccupancyGrid& map, const Footprint& footprint, Pose2D start,
                    Pose2D goal) {
  SearchBudget budget;
  return planPath(map, footprint, start, goal, budget);
}

PlanResult planPath(const OccupancyGrid& map, const Footprint& footprint, Pose2D start, Pose2D goal,
                    SearchBudget& budget) {
  motion::PlanMemo memo;
  return motion::planPath(map, footprint, start, goal, budget, memo);
}

PlanResult motion::planPath(const OccupancyGrid& map, const Footprint& footprint, Pose2D start,
                            Pose2D goal, SearchBudget& budget, PlanMemo& memo) {
  requireFinite(start, "start");
  requireFinite(goal, "goal");
  PlanResult result;
  result.method = "goal check";
  if (map.empty() || !map.worldToCell({goal.x, goal.y})) {
    result.verdict = PlanResult::Verdict::GoalOutsideMap;
    result.reason = "the goal lies outside the map";
    return result;
  }
  const SweepResult atGoal = checkPose(map, footprint, goal);
  if (atGoal.verdict == SweepResult::Verdict::OutOfMap) {
    result.verdict = PlanResult::Verdict::GoalOutsideMap;
    result.goalPointOnMap = true;
    result.blockedAt = atGoal.contact;
    result.reason = "the footprint at the goal reaches outside the map";
    return result;
  }
  const SweepResult atStart = checkPose(map, footprint, start);
  if (atStart.verdict != SweepResult::Verdict::Free) {
    result.verdict = PlanResult::Verdict::Unreachable;
    result.method = "start check";
    result.reason = std::string("the start pose is not known free (") +
                    std::string(toString(atStart.verdict)) + ")";
    return result;
  }

  const Planner planner(map, footprint, start, goal);
  const MapFields& fields = planner.fields();
  const Lattice pessimistic(map, footprint, fields, Belief::Pessimistic);
  const auto starts = planner.startEnds(pessimistic, Belief::Pessimistic);
  const int any = pessimistic.anyYawBin();
  std::optional<LatticeNode> latticeClosest;

  if (atGoal.verdict == SweepResult::Verdict::Collision) {
    result.verdict = PlanResult::Verdict::GoalBlocked;
    result.blockedAt = atGoal.contact;
    result.reason = "the footprint at the goal overlaps an occupied cell";
    if (memo.wantHints) {
      result.nearestReachable = planner.nearestReachable(starts, std::nullopt, pessimistic);
    }
    return result;
  }

  if (atGoal.verdict == SweepResult::Verdict::Free) {
    const auto goals = planner.goalEnds(pessimistic, Belief::Pessimistic);
    // 2. any yaw
    if (Planner::connected(fields.anyYaw, map, starts, goals)) {
      const auto cells = motion::anyYawPath(fields.anyYawCells, anyYawEnds(starts, any),
                                            anyYawEnds(goals, any), budget);
      if (!cells) {
        return undecided(result, budget, "A*");
      }
      if (!cells->empty()) {
        result.verdict = PlanResult::Verdict::Reachable;
        result.method = "A*";
        result.path = planner.poses(pessimistic, asNodes(*cells, any));
        result.reason = "a path clear of the footprint's circumscribed circle";
        return result;
      }
    }
    // 3 and 4: the inscribed regions, then OMPL (fast, proves only "Reachable"), then the
    // lattice (complete).
    if (Planner::connected(fields.inscribed, map, starts, goals)) {
      // OMPL only where the lattice has not already proved there is no path from this start.
      const bool provedNone =
          memo.pessimistic && std::none_of(goals.begin(), goals.end(), [&](const LatticeEnd& g) {
            return memo.pessimistic->states.count(pessimistic.id(g.node)) > 0;
          });
      std::optional<std::vector<Pose2D>> path;
      if (!provedNone && budget.omplCall()) {
        path = motion::omplSe2Path(map, footprint,
                                   {fields.pessimistic, fields.outerCells, fields.innerCells},
                                   start, goal, budget.limits().omplIterations, budget.stopToken());
      }
      if (path) {
        result.verdict = PlanResult::Verdict::Reachable;
        result.method = "OMPL SE2 (RRT-Connect), every leg re-checked by the sweeps";
        result.path = std::move(*path);
        result.reason = "a path that needs the right yaw (narrower than the circumscribed "
                        "circle)";
        return result;
      }
      const auto found = pessimistic.search(starts, goals, budget, memo.pessimistic.get());
      if (found.undecided) {
        return undecided(result, budget, "lattice (x, y, yaw)");
      }
      if (found.reach) {
        memo.pessimistic = found.reach;
      }
      latticeClosest = found.closest;
      if (found.provedBefore && memo.wantHints) {
        latticeClosest = pessimistic.closestTo(*memo.pessimistic, goals);
      }
      if (!found.nodes.empty()) {
        result.verdict = PlanResult::Verdict::Reachable;
        result.method = "lattice (x, y, yaw)";
        result.path = planner.poses(pessimistic, found.nodes);
        result.reason = "a path that needs the right yaw (narrower than the circumscribed "
                        "circle)";
        return result;
      }
    }
  }

  if (memo.knownSpaceOnly || !fields.hasUnknown()) {
    result.verdict = PlanResult::Verdict::Unreachable;
    result.method = memo.knownSpaceOnly ? "known space only" : "A* and lattice (x, y, yaw)";
    result.reason = memo.knownSpaceOnly ? "no collision-free path through known free space"
                                        : "no collision-free path for the footprint";
    if (!memo.knownSpaceOnly && memo.wantHints) {
      result.nearestReachable = planner.nearestReachable(starts, latticeClosest, pessimistic);
    }
    return result;
  }
  // Through unknown space: the same search with unknown counted as free.
  const auto& side = fields.optimistic();
  const Lattice optimistic(map, footprint, fields, Belief::Optimistic);
  const auto optimisticStarts = planner.startEnds(optimistic, Belief::Optimistic);
  const auto optimisticGoals = planner.goalEnds(optimistic, Belief::Optimistic);
  std::vector<LatticeNode> throughUnknown;
  if (Planner::connected(side.anyYaw, map, optimisticStarts, optimisticGoals)) {
    const auto cells = motion::anyYawPath(side.anyYawCells, anyYawEnds(optimisticStarts, any),
                                          anyYawEnds(optimisticGoals, any), budget);
    if (!cells) {
      return undecided(result, budget, "A* through unknown");
    }
    throughUnknown = asNodes(*cells, any);
  }
  if (throughUnknown.empty() &&
      Planner::connected(side.inscribed, map, optimisticStarts, optimisticGoals)) {
    const auto found =
        optimistic.search(optimisticStarts, optimisticGoals, budget, memo.optimistic.get());
    if (found.undecided) {
      return undecided(result, budget, "lattice through unknown");
    }
    if (found.reach) {
      memo.optimistic = found.reach;
    }
    throughUnknown = found.nodes;
  }
  if (!throughUnknown.empty()) {
    result.verdict = PlanResult::Verdict::GoalUnknown;
    result.method = "A* through unknown";
    result.exploreTarget = planner.exploreTarget(throughUnknown);
    result.reason = atGoal.verdict == SweepResult::Verdict::Unknown
                        ? "the goal footprint covers unknown cells"
                        : "the goal is reachable only through unknown cells";
    return result;
  }
  result.verdict = PlanResult::Verdict::Unreachable;
  result.method = "A* and lattice (x, y, yaw)";
  result.reason = "no collision-free path for the footprint, even through unknown cells";
  if (memo.wantHints) {
    result.nearestReachable = planner.nearestReachable(starts, latticeClosest, pessimistic);
  }
  return result;
}

std::string_view toString(PlanResult::Verdict verdict) {
  static constexpr std::string_view kNames[] = {"reachable",    "goal outside the map",
                                                "goal blocked", "goal unknown",
                                                "unreachable",  "undecided"};
  return enumName<PlanResult::Verdict::Undecided>(verdict, kNames);
}

} // namespace rcl::verifier
