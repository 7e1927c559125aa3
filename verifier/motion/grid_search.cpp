#include "motion/grid_search.h"

#include "motion/grid_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>

namespace rcl::verifier::motion {
namespace {

// Per-thread scratch reused across searches: a stamp marks the entries of the current search,
// so a search on a large map touches only the cells it expands instead of clearing 4 M floats.
// Cost and parent are read only where the stamp is current, so they are never zeroed.
struct Scratch {
  PageVector<std::uint32_t> stamp;
  PageVector<float> cost;
  PageVector<std::int32_t> parent;
  PageVector<std::uint32_t> goalStamp;
  std::uint32_t current = 0;

  void prepare(std::size_t cells) {
    if (stamp.size() < cells) {
      stamp.assign(cells, 0);
      goalStamp.assign(cells, 0);
      cost.resize(cells);
      parent.resize(cells);
      current = 0;
    }
    if (++current == 0) { // wrapped: start over
      std::fill(stamp.begin(), stamp.end(), 0);
      std::fill(goalStamp.begin(), goalStamp.end(), 0);
      current = 1;
    }
  }
};

// The planner runs this search only after the regions have shown that a path exists: it is
// there to produce a path, not to decide. Weighting the heuristic (weighted A*) cuts the jump
// points expanded on a large cluttered map, for a path at most this factor longer than the
// shortest.
constexpr double kHeuristicWeight = 1.5;

} // namespace

namespace {

// Jump point search (Harabor & Grastien 2011) in the variant that never cuts a corner: a
// diagonal step needs both side cells passable, the corner rule above. It expands only the
// cells where an optimal path may turn, scanning the straight runs between them, which on a
// map of large open rooms is a small fraction of the cells plain A* pushes through its heap.
class JumpPointSearch {
public:
  JumpPointSearch(const Passable& passable, Scratch& scratch)
      : p_(passable), s_(scratch), w_(passable.width) {}

  // Any cell from -1 to the size: the border reads as blocked, and no scan passes it.
  bool clear(int x, int y) const { return p_.at(x, y); }
  bool isGoal(int x, int y) const {
    return s_.goalStamp[static_cast<std::size_t>(y) * w_ + x] == s_.current;
  }

  // From (x, y), the first cell in direction (dx, dy) worth expanding, or false.
  bool jump(int x, int y, int dx, int dy, int& jx, int& jy) const {
    while (true) {
      const int nx = x + dx;
      const int ny = y + dy;
      if (!clear(nx, ny) || (dx != 0 && dy != 0 && (!clear(nx, y) || !clear(x, ny)))) {
        return false;
      }
      x = nx;
      y = ny;
      if (isGoal(x, y)) {
        break;
      }
      if (dx != 0 && dy != 0) {
        int tx = 0;
        int ty = 0;
        if (jump(x, y, dx, 0, tx, ty) || jump(x, y, 0, dy, tx, ty)) {
          break; // the straight scans recurse one level only
        }
      } else if (dx != 0) {
        if ((clear(x, y - 1) && !clear(x - dx, y - 1)) ||
            (clear(x, y + 1) && !clear(x - dx, y + 1))) {
          break;
        }
      } else if ((clear(x - 1, y) && !clear(x - 1, y - dy)) ||
                 (clear(x + 1, y) && !clear(x + 1, y - dy))) {
        break;
      }
    }
    jx = x;
    jy = y;
    return true;
  }

  // The directions worth scanning from a cell reached in direction (dx, dy) (pruning rules
  // for the no-corner-cutting variant); every direction from a start.
  int directions(int x, int y, int dx, int dy, int (&out)[8][2]) const {
    int n = 0;
    const auto add = [&](int a, int b) {
      out[n][0] = a;
      out[n][1] = b;
      ++n;
    };
    if (dx == 0 && dy == 0) {
      for (int a = -1; a <= 1; ++a) {
        for (int b = -1; b <= 1; ++b) {
          if (a != 0 || b != 0) {
            add(a, b);
          }
        }
      }
    } else if (dx != 0 && dy != 0) {
      add(dx, 0);
      add(0, dy);
      add(dx, dy);
    } else if (dx != 0) {
      add(dx, 0);
      for (const int side : {1, -1}) {
        if (clear(x, y + side)) {
          add(0, side);
          add(dx, side);
        }
      }
    } else {
      add(0, dy);
      for (const int side : {1, -1}) {
        if (clear(x + side, y)) {
          add(side, 0);
          add(side, dy);
        }
      }
    }
    return n;
  }

private:
  const Passable& p_;
  Scratch& s_;
  int w_;
};

int sign(int v) {
  return (v > 0) - (v < 0);
}

} // namespace

std::optional<std::vector<Cell>> anyYawPath(const Passable& passable,
                                            const std::vector<SearchEnd>& starts,
                                            const std::vector<SearchEnd>& goals,
                                            SearchBudget& budget) {
  const int w = passable.width;
  thread_local Scratch s;
  s.prepare(static_cast<std::size_t>(passable.width) * passable.height);
  const JumpPointSearch jps(passable, s);
  const auto inside = [&](Cell c) {
    return c.x >= 0 && c.y >= 0 && c.x < passable.width && c.y < passable.height;
  };
  std::vector<SearchEnd> goalCells;
  for (const SearchEnd& g : goals) {
    if (inside(g.cell) && jps.clear(g.cell.x, g.cell.y)) {
      s.goalStamp[static_cast<std::size_t>(g.cell.y) * w + g.cell.x] = s.current;
      goalCells.push_back(g);
    }
  }
  if (goalCells.empty()) {
    return std::vector<Cell>{};
  }
  const auto heuristic = [&](int x, int y) {
    double best = std::numeric_limits<double>::infinity();
    for (const SearchEnd& g : goalCells) {
      best = std::min(best, octile(x - g.cell.x, y - g.cell.y));
    }
    return kHeuristicWeight * best;
  };
  using Entry = std::pair<double, std::int32_t>; // f, cell index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (const SearchEnd& st : starts) {
    if (!inside(st.cell) || !jps.clear(st.cell.x, st.cell.y)) {
      continue;
    }
    const std::int32_t i = st.cell.y * w + st.cell.x;
    if (s.stamp[i] != s.current || st.cost < s.cost[i]) {
      s.stamp[i] = s.current;
      s.cost[i] = static_cast<float>(st.cost);
      s.parent[i] = -1;
      open.emplace(st.cost + heuristic(st.cell.x, st.cell.y), i);
    }
  }
  while (!open.empty()) {
    const auto [f, i] = open.top();
    open.pop();
    const int x = i % w;
    const int y = i / w;
    const double g = s.cost[i];
    if (f > g + heuristic(x, y) + 1e-6) {
      continue; // a stale entry
    }
    if (!budget.jumpPoint()) {
      return std::nullopt;
    }
    if (s.goalStamp[i] == s.current) {
      // Jump points to cells: the runs between them are straight or exactly diagonal.
      std::vector<Cell> points;
      for (std::int32_t at = i; at != -1; at = s.parent[at]) {
        points.push_back({at % w, at / w});
      }
      std::reverse(points.begin(), points.end());
      std::vector<Cell> path{points.front()};
      for (std::size_t k = 1; k < points.size(); ++k) {
        const int dx = sign(points[k].x - path.back().x);
        const int dy = sign(points[k].y - path.back().y);
        while (!(path.back() == points[k])) {
          path.push_back({path.back().x + dx, path.back().y + dy});
        }
      }
      return path;
    }
    int dx = 0;
    int dy = 0;
    if (s.parent[i] != -1) {
      dx = sign(x - s.parent[i] % w);
      dy = sign(y - s.parent[i] / w);
    }
    int dirs[8][2];
    const int count = jps.directions(x, y, dx, dy, dirs);
    for (int k = 0; k < count; ++k) {
      int jx = 0;
      int jy = 0;
      if (!jps.jump(x, y, dirs[k][0], dirs[k][1], jx, jy)) {
        continue;
      }
      const std::int32_t n = jy * w + jx;
      const float candidate = static_cast<float>(g + octile(jx - x, jy - y));
      if (s.stamp[n] != s.current || candidate < s.cost[n]) {
        s.stamp[n] = s.current;
        s.cost[n] = candidate;
        s.parent[n] = i;
        open.emplace(candidate + heuristic(jx, jy), n);
      }
    }
  }
  return std::vector<Cell>{};
}

} // namespace rcl::verifier::motion
