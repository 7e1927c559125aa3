#include "motion/clearance.h"

#include <algorithm>
#include <limits>

namespace rcl::verifier::motion {
namespace {

std::uint32_t squareTerm(int k) { // (2|k| - 1)+^2
  const std::int64_t a = 2 * static_cast<std::int64_t>(std::abs(k)) - 1;
  return a <= 0 ? 0u : static_cast<std::uint32_t>(a * a);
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
  out.value.assign(static_cast<std::size_t>(w) * h, out.cap);
  if (w == 0 || h == 0) {
    return out;
  }

  // Vertical pass: rows to the nearest blocked cell in the column (rows -1 and h are outside,
  // hence blocked), capped at window + 1.
  const int capRows = window + 1;
  std::vector<std::uint16_t> column(static_cast<std::size_t>(w) * h);
  std::vector<char> blocked(static_cast<std::size_t>(w) * h);
  for (std::size_t i = 0; i < blocked.size(); ++i) {
    blocked[i] = isBlocked(classifyValue(cells[i]), belief);
  }
  for (int x = 0; x < w; ++x) {
    int run = 0; // row -1 is blocked
    for (int y = 0; y < h; ++y) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      run = blocked[i] ? 0 : std::min(run + 1, capRows);
      column[i] = static_cast<std::uint16_t>(run);
    }
    run = 0; // row h is blocked
    for (int y = h - 1; y >= 0; --y) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      run = blocked[i] ? 0 : std::min(run + 1, capRows);
      column[i] = std::min<std::uint16_t>(column[i], static_cast<std::uint16_t>(run));
    }
  }

  // Horizontal pass: best over the columns within the window, nearest first, stopping once
  // the column offset alone costs more than the best found.
  for (int y = 0; y < h; ++y) {
    const std::uint16_t* row = column.data() + static_cast<std::size_t>(y) * w;
    std::uint32_t* result = out.value.data() + static_cast<std::size_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      std::uint32_t best = term[row[x]];
      for (int k = 1; k <= window + 1 && term[k] < best; ++k) {
        const int left = x - k;
        const int right = x + k;
        const std::uint32_t l = left < 0 ? 0u : term[row[left]];
        const std::uint32_t r = right >= w ? 0u : term[row[right]];
        best = std::min(best, term[k] + std::min(l, r));
      }
      result[x] = std::min(best, out.cap);
    }
  }
  return out;
}

Passable passableCells(const Clearance& clearance, double radiusCells) {
  Passable out;
  out.width = clearance.width;
  out.height = clearance.height;
  out.cells.assign(static_cast<std::size_t>(out.width + 2) * (out.height + 2), 0);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      out.cells[static_cast<std::size_t>(y + 1) * (out.width + 2) + (x + 1)] =
          clearance.clear(static_cast<std::size_t>(y) * out.width + x, radiusCells);
    }
  }
  return out;
}

Regions labelRegions(const Clearance& clearance, double radiusCells, bool eightConnected) {
  const int w = clearance.width;
  const int h = clearance.height;
  Regions regions;
  regions.label.assign(clearance.value.size(), -1);
  std::vector<std::int32_t> queue;
  std::int32_t next = 0;
  for (std::size_t seed = 0; seed < clearance.value.size(); ++seed) {
    if (regions.label[seed] != -1 || !clearance.clear(seed, radiusCells)) {
      continue;
    }
    regions.label[seed] = next;
    queue.assign(1, static_cast<std::int32_t>(seed));
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int i = queue[head];
      const int x = i % w;
      const int y = i / w;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || (!eightConnected && dx != 0 && dy != 0)) {
            continue;
          }
          const int nx = x + dx;
          const int ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) {
            continue;
          }
          const std::size_t n = static_cast<std::size_t>(ny) * w + nx;
          if (regions.label[n] == -1 && clearance.clear(n, radiusCells)) {
            regions.label[n] = next;
            queue.push_back(static_cast<std::int32_t>(n));
          }
        }
      }
    }
    ++next;
  }
  return regions;
}

} // namespace rcl::verifier::motion
