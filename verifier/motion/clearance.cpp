#include "motion/clearance.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace rcl::verifier::motion {
namespace {

std::uint32_t squareTerm(int k) { // (2|k| - 1)+^2
  const std::int64_t a = 2 * static_cast<std::int64_t>(std::abs(k)) - 1;
  return a <= 0 ? 0u : static_cast<std::uint32_t>(a * a);
}

// Clearance::clear for a fixed radius with integer arithmetic: value > 4 r^2 for an integer
// value is value > floor(4 r^2); a radius past every value (or not a number) clears nothing.
struct ClearBound {
  bool none = false;
  std::int64_t threshold = 0;
  bool clear(std::uint32_t value) const {
    return !none && static_cast<std::int64_t>(value) > threshold;
  }
};

ClearBound clearBound(double radiusCells) {
  const double bound = 4 * radiusCells * radiusCells;
  if (!(bound < static_cast<double>(std::numeric_limits<std::uint32_t>::max()))) {
    return {true, 0};
  }
  return {false, static_cast<std::int64_t>(std::floor(bound))};
}

// The transform's row loops are branch-free so that the compiler vectorizes them (this file is
// built at -O3, see CMakeLists.txt); with GCC on x86-64 Linux each is also cloned for AVX2 and
// picked at load time, because they are nearly all of the first goto's cost on a new map.
#if defined(__GNUC__) && defined(__x86_64__) && defined(__linux__) && !defined(__clang__)
#define RCL_ROW_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define RCL_ROW_LOOP
#endif

// One row of the vertical pass: rows since the last blocked cell of each column, capped.
RCL_ROW_LOOP
void countRows(const std::int8_t* cells, std::uint16_t* run, int w, std::uint16_t capRows,
               bool pessimistic) {
  for (int x = 0; x < w; ++x) {
    const bool blocked =
        pessimistic ? cells[x] != OccupancyGrid::kFree : cells[x] >= OccupancyGrid::kOccupied;
    const std::uint16_t next = std::min<std::uint16_t>(run[x] + 1, capRows);
    run[x] = blocked ? 0 : next;
  }
}

// A row's column terms (2 m - 1)+^2, m the nearer of the downward count (held in `result`) and
// the upward one; written to the padded row buffer and to the result.
RCL_ROW_LOOP
void columnTerms(const std::uint16_t* up, std::uint32_t* result, std::uint32_t* rowTerm, int w) {
  for (int x = 0; x < w; ++x) {
    const auto m = static_cast<std::int32_t>(std::min<std::uint32_t>(result[x], up[x]));
    const auto a = static_cast<std::uint32_t>(std::max(2 * m - 1, 0));
    rowTerm[x] = a * a;
    result[x] = a * a;
  }
}

// One row of the horizontal pass: result[x] = min(cap, min over |k| <= pad of term[|k|] +
// rowTerm[x + k]), rowTerm padded by `pad` zeros on both sides.
RCL_ROW_LOOP
void windowMinimum(const std::uint32_t* rowTerm, std::uint32_t* result, int w,
                   const std::uint32_t* term, int pad, std::uint32_t cap) {
  for (int k = 1; k <= pad; ++k) {
    const std::uint32_t offset = term[k];
    const std::uint32_t* left = rowTerm - k;
    const std::uint32_t* right = rowTerm + k;
    for (int x = 0; x < w; ++x) {
      result[x] = std::min(result[x], offset + std::min(left[x], right[x]));
    }
  }
  for (int x = 0; x < w; ++x) {
    result[x] = std::min(result[x], cap);
  }
}

} // namespace

Clearance computeClearance(const OccupancyGrid& map, Belief belief, int window) {
  Clearance out;
  out.width = map.width();
  out.height = map.height();
  out.window = window;
  const int w = map.width();
  const int h = map.height();
  const auto cells = map.cells();
  std::vector<std::uint32_t> term(window + 2);
  for (int k = 0; k < window + 2; ++k) {
    term[k] = squareTerm(k);
  }
  out.cap = term[window + 1] * 2;
  if (w == 0 || h == 0) {
    return out;
  }
  out.value.resize(static_cast<std::size_t>(w) * h);

  // Inside the grid only the two beliefs' own classes occur (Outside never does).
  const bool pessimistic = belief == Belief::Pessimistic;

  // Vertical pass: rows to the nearest blocked cell in the column (rows -1 and h are outside,
  // hence blocked), capped at window + 1. The downward counts go into the result itself; the
  // upward pass then runs bottom row first, fused with the horizontal pass, so row y's counts
  // become its final values while the rows above still hold theirs. No scratch grid: every
  // page the first goto on a new map touches costs a page fault.
  const auto capRows = static_cast<std::uint16_t>(window + 1);
  std::vector<std::uint16_t> run(w, 0); // row -1 is blocked
  for (int y = 0; y < h; ++y) {
    const std::int8_t* src = cells.data() + static_cast<std::size_t>(y) * w;
    std::uint32_t* dst = out.value.data() + static_cast<std::size_t>(y) * w;
    countRows(src, run.data(), w, capRows, pessimistic);
    std::copy(run.begin(), run.end(), dst);
  }

  // Horizontal pass: the best over the columns within the window. The row's column terms sit
  // in a buffer padded with zeros (outside is blocked), so each offset k is one branch-free
  // sweep over the row. No sum overflows: both terms are at most cap / 2.
  const int pad = window + 1;
  std::vector<std::uint32_t> padded(static_cast<std::size_t>(w) + 2 * static_cast<std::size_t>(pad),
                                    0);
  std::uint32_t* rowTerm = padded.data() + pad;
  std::fill(run.begin(), run.end(), 0); // row h is blocked
  for (int y = h - 1; y >= 0; --y) {
    const std::int8_t* src = cells.data() + static_cast<std::size_t>(y) * w;
    std::uint32_t* result = out.value.data() + static_cast<std::size_t>(y) * w;
    countRows(src, run.data(), w, capRows, pessimistic);
    columnTerms(run.data(), result, rowTerm, w);
    windowMinimum(rowTerm, result, w, term.data(), pad, out.cap);
  }
  return out;
}

Passable passableCells(const Clearance& clearance, double radiusCells) {
  Passable out;
  out.width = clearance.width;
  out.height = clearance.height;
  const std::size_t stride = static_cast<std::size_t>(out.width) + 2;
  out.cells.resize(stride * (out.height + 2));
  const ClearBound bound = clearBound(radiusCells);
  std::fill_n(out.cells.begin(), stride, 0);                                     // row -1
  std::fill_n(out.cells.end() - static_cast<std::ptrdiff_t>(stride), stride, 0); // row h
  for (int y = 0; y < out.height; ++y) {
    const std::uint32_t* row = clearance.value.data() + static_cast<std::size_t>(y) * out.width;
    std::uint8_t* dst = out.cells.data() + (y + 1) * stride;
    dst[0] = 0;
    for (int x = 0; x < out.width; ++x) {
      dst[x + 1] = bound.clear(row[x]);
    }
    dst[out.width + 1] = 0;
  }
  return out;
}

std::int32_t Regions::label(std::size_t index) const {
  const auto y = static_cast<std::size_t>(index / static_cast<std::size_t>(width));
  const auto x = static_cast<std::int32_t>(index % static_cast<std::size_t>(width));
  const Run* first = runs.data() + rowStart[y];
  const Run* last = runs.data() + rowStart[y + 1];
  // The last run starting at or before x is the only one that can hold it.
  const Run* after =
      std::upper_bound(first, last, x, [](std::int32_t v, const Run& r) { return v < r.x0; });
  if (after == first) {
    return -1;
  }
  const Run& r = after[-1];
  return x < r.x1 ? r.label : -1;
}

Regions labelRegions(const Clearance& clearance, double radiusCells, bool eightConnected) {
  const int w = clearance.width;
  const int h = clearance.height;
  Regions regions;
  regions.width = w;
  regions.height = h;
  regions.rowStart.assign(static_cast<std::size_t>(h) + 1, 0);
  const ClearBound bound = clearBound(radiusCells);
  const bool none = bound.none;

  // Union-find over the runs; the root of a set is its smallest run index, which is the run
  // met first in row-major order.
  std::vector<std::uint32_t> parent;
  const auto find = [&parent](std::uint32_t i) {
    while (parent[i] != i) {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  };
  const auto unite = [&](std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) {
      parent[std::max(a, b)] = std::min(a, b);
    }
  };
  // Runs of neighbouring rows touch when they overlap (4-connected) or meet at a corner too.
  const std::int32_t reach = eightConnected ? 1 : 0;
  for (int y = 0; y < h && !none; ++y) {
    const std::uint32_t* row = clearance.value.data() + static_cast<std::size_t>(y) * w;
    const auto begin = static_cast<std::uint32_t>(regions.runs.size());
    for (int x = 0; x < w;) {
      if (!bound.clear(row[x])) {
        ++x;
        continue;
      }
      const int x0 = x;
      while (x < w && bound.clear(row[x])) {
        ++x;
      }
      parent.push_back(static_cast<std::uint32_t>(regions.runs.size()));
      regions.runs.push_back({x0, x, 0});
    }
    regions.rowStart[y + 1] = static_cast<std::uint32_t>(regions.runs.size());
    if (y == 0) {
      continue;
    }
    std::uint32_t i = regions.rowStart[y - 1];
    std::uint32_t j = begin;
    const std::uint32_t iEnd = begin;
    const auto jEnd = static_cast<std::uint32_t>(regions.runs.size());
    while (i < iEnd && j < jEnd) {
      const Regions::Run& a = regions.runs[i];
      const Regions::Run& b = regions.runs[j];
      if (a.x0 < b.x1 + reach && b.x0 < a.x1 + reach) {
        unite(i, j);
      }
      // The run ending first can touch nothing further on.
      if (a.x1 < b.x1) {
        ++i;
      } else {
        ++j;
      }
    }
  }
  if (none) {
    std::fill(regions.rowStart.begin(), regions.rowStart.end(), 0);
  }

  std::vector<std::int32_t> labelOfRoot(regions.runs.size(), -1);
  for (std::uint32_t k = 0; k < regions.runs.size(); ++k) {
    const std::uint32_t root = find(k);
    if (labelOfRoot[root] < 0) {
      labelOfRoot[root] = regions.count++;
    }
    regions.runs[k].label = labelOfRoot[root];
  }
  return regions;
}

} // namespace rcl::verifier::motion
