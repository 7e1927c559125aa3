#include "motion/lattice.h"

#include "motion/footprint_geometry.h"
#include "motion/grid_frame.h"
#include "motion/swept_footprint.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <list>
#include <mutex>
#include <numbers>
#include <queue>
#include <unordered_map>

namespace rcl::verifier::motion {
namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

int directionOf(int dx, int dy) {
  for (int k = 0; k < 8; ++k) {
    if (kDx[k] == dx && kDy[k] == dy) {
      return k;
    }
  }
  return -1;
}

constexpr double kSqrt2 = 1.4142135623730951;

// The search's records: open addressing with linear probing over the state ids, which are
// dense integers; several times faster than std::unordered_map for the millions of states a
// large search meets, and one allocation per doubling.
class StateTable {
public:
  static constexpr std::uint64_t kNone = std::numeric_limits<std::uint64_t>::max();
  struct Record {
    double cost = 0;
    std::uint64_t parent = kNone;
    bool closed = false;
  };

  StateTable() { rehash(1024); }

  Record* find(std::uint64_t key) {
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (keys_[i] == key) {
        return &records_[i];
      }
      if (keys_[i] == kNone) {
        return nullptr;
      }
    }
  }

  Record& findOrInsert(std::uint64_t key, bool& inserted) {
    if (2 * (size_ + 1) > keys_.size()) {
      rehash(keys_.size() * 2);
    }
    std::size_t i = slot(key);
    for (; keys_[i] != kNone; i = (i + 1) & mask_) {
      if (keys_[i] == key) {
        inserted = false;
        return records_[i];
      }
    }
    keys_[i] = key;
    records_[i] = Record{};
    ++size_;
    inserted = true;
    return records_[i];
  }

private:
  std::size_t slot(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  void rehash(std::size_t capacity) {
    std::vector<std::uint64_t> keys(capacity, kNone);
    std::vector<Record> records(capacity);
    mask_ = capacity - 1;
    shift_ = 64 - static_cast<int>(std::countr_zero(capacity));
    for (std::size_t k = 0; k < keys_.size(); ++k) {
      if (keys_[k] != kNone) {
        std::size_t i = slot(keys_[k]);
        while (keys[i] != kNone) {
          i = (i + 1) & mask_;
        }
        keys[i] = keys_[k];
        records[i] = records_[k];
      }
    }
    keys_ = std::move(keys);
    records_ = std::move(records);
  }

  std::vector<std::uint64_t> keys_;
  std::vector<Record> records_;
  std::size_t size_ = 0;
  std::size_t mask_ = 0;
  int shift_ = 64;
};

} // namespace

struct Lattice::Stencils {
  std::mutex mutex; // guards filling a slot; a filled slot never changes
  std::vector<std::optional<Stencil>> pose;
  std::vector<std::optional<Stencil>> step;
  std::vector<std::optional<Stencil>> turn;
};

namespace {

// Stencil sets by footprint geometry, cell size and bins; the few most recent are kept.
std::shared_ptr<Lattice::Stencils> sharedStencils(const Footprint& footprint, double res,
                                                  int bins) {
  std::vector<double> key{res, static_cast<double>(bins)};
  for (const Circle2D& c : footprint.circles()) {
    key.insert(key.end(), {1.0, c.center.x(), c.center.y(), c.radius});
  }
  for (const ConvexPolygon2D& p : footprint.polygons()) {
    key.push_back(2.0 + static_cast<double>(p.vertices.size()));
    for (const auto& v : p.vertices) {
      key.insert(key.end(), {v.x(), v.y()});
    }
  }
  static std::mutex mutex;
  static std::list<std::pair<std::vector<double>, std::shared_ptr<Lattice::Stencils>>> sets;
  std::lock_guard lock(mutex);
  for (auto it = sets.begin(); it != sets.end(); ++it) {
    if (it->first == key) {
      sets.splice(sets.begin(), sets, it);
      return sets.front().second;
    }
  }
  auto set = std::make_shared<Lattice::Stencils>();
  set->pose.resize(bins);
  set->step.resize(static_cast<std::size_t>(bins) * 8);
  set->turn.resize(bins);
  sets.emplace_front(std::move(key), set);
  if (sets.size() > 8) {
    sets.pop_back();
  }
  return set;
}

} // namespace

Lattice::Lattice(const OccupancyGrid& map, const Footprint& footprint, const MapFields& fields,
                 Belief belief)
    : map_(map), footprint_(footprint), fields_(fields),
      clearance_(belief == Belief::Pessimistic ? fields.pessimistic
                                               : fields.optimistic().clearance),
      belief_(belief) {
  // One yaw step moves no footprint point more than one cell; a multiple of 8 keeps the
  // compass directions on the lattice.
  const double perTurn = 2 * std::numbers::pi * std::max(fields.outerCells, 1.0);
  bins_ = 8 * static_cast<int>(std::ceil(perTurn / 8));
  window_ = static_cast<int>(std::ceil(fields.outerCells + 2));
  // Clearance::clear with integers: a value v clears radius r iff v > 4 r^2, iff v > floor.
  innerBound_ = static_cast<std::int64_t>(std::floor(4 * fields.innerCells * fields.innerCells));
  outerBound_ = static_cast<std::int64_t>(std::floor(4 * fields.outerCells * fields.outerCells));
  stencils_ = sharedStencils(footprint, map.resolution(), bins_);
  linear_.resize(static_cast<std::size_t>(bins_) * 10);
}

double Lattice::yawOf(int bin) const {
  return 2 * std::numbers::pi * bin / bins_;
}

std::pair<int, int> Lattice::binsAround(double gridYaw) const {
  double turns = gridYaw / (2 * std::numbers::pi);
  turns -= std::floor(turns);
  const double at = turns * bins_;
  const int low = static_cast<int>(std::floor(at)) % bins_;
  const int high = static_cast<int>(std::ceil(at)) % bins_;
  return {low, high};
}

bool Lattice::anyYaw(Cell cell) const {
  return map_.contains(cell) &&
         static_cast<std::int64_t>(clearance_.value[map_.index(cell)]) > outerBound_;
}

bool Lattice::passable(Cell cell) const {
  return map_.contains(cell) &&
         static_cast<std::int64_t>(clearance_.value[map_.index(cell)]) > innerBound_;
}

Lattice::Stencil Lattice::stencilOf(const Motion& motion, int dx1, int dy1) const {
  // Relative to cell (0, 0), whose centre the motion starts from; the proofs' tolerance, so
  // that an edge whose stencil is free is free for the sweeps with room for any rounding.
  // The motion starts at cell (0, 0) and ends at cell (dx1, dy1), and every edge is tested
  // only between passable cells, whose centres have no blocked cell within the inscribed
  // radius: squares that near either end are free whatever the map, so they are left out
  // (most of the footprint's own area, and most of the cost of an edge test).
  const double res = map_.resolution();
  const SweptFootprint swept(footprint_, motion, kProofMargin);
  const double clear = fields_.innerCells - 1e-9; // cells; a hair inside, on the safe side
  const auto near = [&](int x, int y, int cx, int cy) {
    const double gx = std::max({cx + 0.5 - (x + 1), 0.0, x - (cx + 0.5)});
    const double gy = std::max({cy + 0.5 - (y + 1), 0.0, y - (cy + 0.5)});
    return gx * gx + gy * gy <= clear * clear;
  };
  Stencil stencil;
  for (int dy = -window_; dy <= window_; ++dy) {
    for (int dx = -window_; dx <= window_; ++dx) {
      if (clear > 0 && (near(dx, dy, 0, 0) || near(dx, dy, dx1, dy1))) {
        continue;
      }
      if (swept.firstContact(dx * res, dy * res, res)) {
        stencil.push_back({dx, dy});
      }
    }
  }
  return stencil;
}

Pose2D Lattice::centrePose(int bin) const {
  const double half = map_.resolution() / 2;
  return {half, half, yawOf(bin)};
}

const Lattice::Stencil& Lattice::sharedPose(int bin, int /*unused*/) const {
  std::lock_guard lock(stencils_->mutex);
  auto& slot = stencils_->pose[bin];
  if (!slot) {
    slot = stencilOf(Motion::stay(centrePose(bin)), 0, 0);
  }
  return *slot;
}

const Lattice::Stencil& Lattice::sharedStep(int bin, int direction) const {
  std::lock_guard lock(stencils_->mutex);
  auto& slot = stencils_->step[static_cast<std::size_t>(bin) * 8 + direction];
  if (!slot) {
    const double res = map_.resolution();
    slot =
        stencilOf(Motion::translation(centrePose(bin), kDx[direction] * res, kDy[direction] * res),
                  kDx[direction], kDy[direction]);
  }
  return *slot;
}

const Lattice::Stencil& Lattice::sharedTurn(int bin, int /*unused*/) const {
  std::lock_guard lock(stencils_->mutex);
  auto& slot = stencils_->turn[bin];
  if (!slot) {
    slot = stencilOf(Motion::rotation(centrePose(bin), 2 * std::numbers::pi / bins_), 0, 0);
  }
  return *slot;
}

const Lattice::Linear& Lattice::linear(std::size_t slot,
                                       const Stencil& (Lattice::*shared)(int, int) const, int bin,
                                       int direction) const {
  auto& entry = linear_[slot];
  if (!entry) {
    Linear l;
    l.cells = &(this->*shared)(bin, direction); // filled slots never change: safe to keep
    const auto w = static_cast<std::ptrdiff_t>(map_.width());
    for (const Cell c : *l.cells) {
      l.offsets.push_back(c.y * w + c.x);
      l.minX = std::min(l.minX, c.x);
      l.maxX = std::max(l.maxX, c.x);
      l.minY = std::min(l.minY, c.y);
      l.maxY = std::max(l.maxY, c.y);
    }
    entry = std::move(l);
  }
  return *entry;
}

const Lattice::Linear& Lattice::poseStencil(int bin) const {
  return linear(static_cast<std::size_t>(bin), &Lattice::sharedPose, bin, 0);
}

const Lattice::Linear& Lattice::stepStencil(int bin, int direction) const {
  return linear(static_cast<std::size_t>(bins_) + static_cast<std::size_t>(bin) * 8 + direction,
                &Lattice::sharedStep, bin, direction);
}

const Lattice::Linear& Lattice::turnStencil(int bin) const {
  return linear(static_cast<std::size_t>(bins_) * 9 + static_cast<std::size_t>(bin),
                &Lattice::sharedTurn, bin, 0);
}

bool Lattice::stencilFree(const Linear& stencil, Cell at) const {
  if (at.x + stencil.minX >= 0 && at.y + stencil.minY >= 0 && at.x + stencil.maxX < map_.width() &&
      at.y + stencil.maxY < map_.height()) {
    // Wholly inside the map: the cell values alone (cell_class.h's reading, in one compare).
    const std::int8_t* base = map_.cells().data() + map_.index(at);
    if (belief_ == Belief::Pessimistic) {
      return std::none_of(stencil.offsets.begin(), stencil.offsets.end(),
                          [&](std::ptrdiff_t o) { return base[o] != OccupancyGrid::kFree; });
    }
    return std::none_of(stencil.offsets.begin(), stencil.offsets.end(),
                        [&](std::ptrdiff_t o) { return base[o] >= OccupancyGrid::kOccupied; });
  }
  return std::none_of(stencil.cells->begin(), stencil.cells->end(), [&](Cell offset) {
    return isBlocked(classifyCell(map_, {at.x + offset.x, at.y + offset.y}), belief_);
  });
}

bool Lattice::poseFree(Cell cell, int bin) const {
  if (bin == anyYawBin()) {
    return anyYaw(cell);
  }
  return passable(cell) && stencilFree(poseStencil(bin), cell);
}

int Lattice::edgeBin(const LatticeNode& from, const LatticeNode& to) const {
  constexpr int kBlocked = -1;
  const int any = anyYawBin();
  if (from.cell == to.cell) { // a turn in place
    if (from.bin == any || to.bin == any) {
      return anyYaw(from.cell) ? any : kBlocked;
    }
    if (to.bin == (from.bin + 1) % bins_) {
      return stencilFree(turnStencil(from.bin), from.cell) ? to.bin : kBlocked;
    }
    if (from.bin == (to.bin + 1) % bins_) {
      return stencilFree(turnStencil(to.bin), from.cell) ? to.bin : kBlocked;
    }
    return kBlocked;
  }
  const int direction = directionOf(to.cell.x - from.cell.x, to.cell.y - from.cell.y);
  if (direction < 0 || !passable(to.cell) || (from.bin == any && !anyYaw(from.cell)) ||
      (to.bin == any && !anyYaw(to.cell))) {
    return kBlocked;
  }
  if (from.bin == any && to.bin == any) {
    // The disk argument (grid_search.h), with the corner rule for a diagonal.
    if (direction < 4 || (anyYaw({to.cell.x, from.cell.y}) && anyYaw({from.cell.x, to.cell.y}))) {
      return any;
    }
    // Past a corner the disk rule is too strict: a fixed yaw may still pass (the robot turns
    // to it first, which is free on an any-yaw cell).
    for (int b = 0; b < bins_; ++b) {
      if (stencilFree(stepStencil(b, direction), from.cell)) {
        return b;
      }
    }
    return kBlocked;
  }
  if (from.bin != any && to.bin != any && from.bin != to.bin) {
    return kBlocked;
  }
  // A step at a fixed yaw: the bin of whichever end has one.
  const int bin = from.bin != any ? from.bin : to.bin;
  return stencilFree(stepStencil(bin, direction), from.cell) ? bin : kBlocked;
}

void Lattice::neighbours(const LatticeNode& node, std::vector<LatticeNode>& out) const {
  out.clear();
  const int any = anyYawBin();
  for (int k = 0; k < 8; ++k) {
    const Cell next{node.cell.x + kDx[k], node.cell.y + kDy[k]};
    if (!passable(next)) {
      continue;
    }
    if (anyYaw(next)) {
      if (edgeBin(node, {next, any}) >= 0) {
        out.push_back({next, any});
      }
    } else if (node.bin == any) {
      for (int b = 0; b < bins_; ++b) {
        if (edgeBin(node, {next, b}) >= 0) {
          out.push_back({next, b});
        }
      }
    } else if (edgeBin(node, {next, node.bin}) >= 0) {
      out.push_back({next, node.bin});
    }
  }
  if (node.bin != any) {
    for (const int b : {(node.bin + 1) % bins_, (node.bin + bins_ - 1) % bins_}) {
      if (edgeBin(node, {node.cell, b}) >= 0) {
        out.push_back({node.cell, b});
      }
    }
  }
}

std::optional<LatticeNode> Lattice::closestTo(const LatticeReach& reach,
                                              const std::vector<LatticeEnd>& goals) const {
  std::vector<Cell> cells;
  for (const LatticeEnd& g : goals) {
    if (std::find(cells.begin(), cells.end(), g.node.cell) == cells.end()) {
      cells.push_back(g.node.cell);
    }
  }
  std::optional<LatticeNode> best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (const LatticeNode& n : reach.nodes) {
    for (const Cell g : cells) {
      const double d = octile(n.cell.x - g.x, n.cell.y - g.y);
      if (d < bestDistance) {
        bestDistance = d;
        best = n;
      }
    }
  }
  return best;
}

std::uint64_t Lattice::id(const LatticeNode& n) const {
  return static_cast<std::uint64_t>(map_.index(n.cell)) * (static_cast<std::uint64_t>(bins_) + 1) +
         static_cast<std::uint64_t>(n.bin);
}

LatticePath Lattice::search(const std::vector<LatticeEnd>& starts,
                            const std::vector<LatticeEnd>& goals, SearchBudget& budget,
                            const LatticeReach* known) const {
  LatticePath result;
  if (starts.empty() || goals.empty()) {
    return result;
  }
  const std::uint64_t stride = static_cast<std::uint64_t>(bins_) + 1;
  const auto nodeOf = [&](std::uint64_t key) {
    return LatticeNode{map_.cellAt(key / stride), static_cast<int>(key % stride)};
  };
  if (known != nullptr && std::none_of(goals.begin(), goals.end(), [&](const LatticeEnd& g) {
        return known->states.count(id(g.node)) > 0;
      })) {
    result.provedBefore = true;
    return result; // no goal is among the states the starts reach: no path, proved before
  }
  std::unordered_map<std::uint64_t, double> goalCost;
  std::vector<Cell> goalCells;
  for (const LatticeEnd& g : goals) {
    const auto key = id(g.node);
    const auto it = goalCost.find(key);
    if (it == goalCost.end() || g.cost < it->second) {
      goalCost[key] = g.cost;
    }
    if (std::find(goalCells.begin(), goalCells.end(), g.node.cell) == goalCells.end()) {
      goalCells.push_back(g.node.cell);
    }
  }
  const auto heuristic = [&](Cell c) {
    double best = std::numeric_limits<double>::infinity();
    for (const Cell g : goalCells) {
      best = std::min(best, octile(c.x - g.x, c.y - g.y));
    }
    // Weighted as in grid_search.cpp: a path sooner, at most 1.5 times the shortest. It does
    // not touch completeness: with no path the search still exhausts every reachable state.
    return 1.5 * best;
  };
  // A turn by one bin moves the far footprint point this far (cells): its cost, so that the
  // search prefers driving to spinning; the heuristic ignores turns and stays admissible.
  const double turnCost = (2 * std::numbers::pi / bins_) * std::max(fields_.outerCells, 1.0);

  StateTable records;
  // Entries carry f and g; a goal is entered as a pseudo-node once its link cost is added.
  struct Entry {
    double f;
    double g;
    std::uint64_t key;
    bool final; // the goal link has been paid: popping it ends the search
    bool operator>(const Entry& o) const { return f > o.f; }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (const LatticeEnd& s : starts) {
    const auto key = id(s.node);
    bool inserted = false;
    StateTable::Record& r = records.findOrInsert(key, inserted);
    if (inserted || s.cost < r.cost) {
      r = {s.cost, StateTable::kNone, false};
      open.push({s.cost + heuristic(s.node.cell), s.cost, key, false});
    }
  }
  double closestDistance = std::numeric_limits<double>::infinity();
  std::vector<LatticeNode> expandedNodes;
  std::vector<LatticeNode> next;
  while (!open.empty()) {
    const Entry top = open.top();
    open.pop();
    if (top.final) {
      for (std::uint64_t at = top.key; at != StateTable::kNone; at = records.find(at)->parent) {
        result.nodes.push_back(nodeOf(at));
      }
      std::reverse(result.nodes.begin(), result.nodes.end());
      return result;
    }
    StateTable::Record& record = *records.find(top.key);
    if (record.closed || top.g > record.cost + 1e-9) {
      continue;
    }
    if (!budget.latticeState()) {
      result.undecided = true;
      return result;
    }
    record.closed = true;
    ++result.expanded;
    const LatticeNode node = nodeOf(top.key);
    expandedNodes.push_back(node);
    const double h = heuristic(node.cell);
    if (h < closestDistance) {
      closestDistance = h;
      result.closest = node;
    }
    if (const auto goal = goalCost.find(top.key); goal != goalCost.end()) {
      open.push({top.g + goal->second, top.g + goal->second, top.key, true});
    }
    neighbours(node, next);
    for (const LatticeNode& n : next) {
      const int dx = n.cell.x - node.cell.x;
      const int dy = n.cell.y - node.cell.y;
      const double step = dx == 0 && dy == 0 ? turnCost : (dx != 0 && dy != 0 ? kSqrt2 : 1.0);
      const double g = top.g + step;
      const auto key = id(n);
      bool inserted = false;
      StateTable::Record& r = records.findOrInsert(key, inserted);
      if (!inserted) {
        if (r.closed || g >= r.cost - 1e-12) {
          continue;
        }
      }
      r = {g, top.key, false};
      open.push({g + heuristic(n.cell), g, key, false});
    }
  }
  // Every state reachable from the starts has been expanded: keep that for the next search.
  auto reach = std::make_shared<LatticeReach>();
  for (const LatticeNode& n : expandedNodes) {
    reach->states.insert(id(n));
  }
  reach->nodes = std::move(expandedNodes);
  result.reach = std::move(reach);
  return result;
}

} // namespace rcl::verifier::motion
