#include "picture/map_layer.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

namespace rcl::verifier {

namespace {

enum class Shade : std::uint8_t { Unknown, Free, Occupied };

/// The same reading as the motion checks (motion/cell_class.h): only 0 is free, 100 or more
/// occupied, everything else (-1, scale-mode 1..99) unknown.
Shade shadeOf(std::int8_t value) {
  if (value == OccupancyGrid::kFree) {
    return Shade::Free;
  }
  return value >= OccupancyGrid::kOccupied ? Shade::Occupied : Shade::Unknown;
}

/// The shade of every block of `block` x `block` cells, row-major from the bottom.
std::vector<Shade> blockShades(const OccupancyGrid& map, int block, int columns, int rows) {
  std::vector<std::uint32_t> freeCount(static_cast<std::size_t>(columns) * rows, 0);
  std::vector<std::uint32_t> cellCount(freeCount.size(), 0);
  std::vector<Shade> shades(freeCount.size(), Shade::Unknown);
  const auto cells = map.cells();
  for (int y = 0; y < map.height(); ++y) {
    const std::size_t rowBase = static_cast<std::size_t>(y / block) * columns;
    for (int x = 0; x < map.width(); ++x) {
      const std::size_t b = rowBase + static_cast<std::size_t>(x / block);
      const Shade s = shadeOf(cells[static_cast<std::size_t>(y) * map.width() + x]);
      ++cellCount[b];
      if (s == Shade::Occupied) {
        shades[b] = Shade::Occupied;
      } else if (s == Shade::Free) {
        ++freeCount[b];
      }
    }
  }
  for (std::size_t b = 0; b < shades.size(); ++b) {
    if (shades[b] != Shade::Occupied && 2 * freeCount[b] >= cellCount[b] && freeCount[b] > 0) {
      shades[b] = Shade::Free;
    }
  }
  return shades;
}

struct Rect {
  int x0, x1, y0, y1; // blocks, half-open
  Shade shade;
};

/// Runs of equal shade along each row, merged with the identical run of the row below.
std::vector<Rect> mergeRuns(const std::vector<Shade>& shades, int columns, int rows,
                            std::size_t limit) {
  std::vector<Rect> done;
  // Open rectangles by (x0, x1, shade): the ones the previous row could extend.
  std::map<std::tuple<int, int, Shade>, Rect> open;
  for (int y = 0; y < rows; ++y) {
    std::map<std::tuple<int, int, Shade>, Rect> next;
    for (int x = 0; x < columns;) {
      const Shade s = shades[static_cast<std::size_t>(y) * columns + x];
      int end = x + 1;
      while (end < columns && shades[static_cast<std::size_t>(y) * columns + end] == s) {
        ++end;
      }
      if (s != Shade::Unknown) {
        const auto key = std::make_tuple(x, end, s);
        auto it = open.find(key);
        if (it != open.end()) {
          Rect r = it->second;
          r.y1 = y + 1;
          next.emplace(key, r);
          open.erase(it);
        } else {
          next.emplace(key, Rect{x, end, y, y + 1, s});
        }
      }
      x = end;
    }
    for (auto& [key, rect] : open) {
      done.push_back(rect);
    }
    if (done.size() + next.size() > limit) {
      return {}; // too many: the caller tries bigger blocks
    }
    open = std::move(next);
  }
  for (auto& [key, rect] : open) {
    done.push_back(rect);
  }
  // Deterministic order whatever the map iteration did: bottom to top, left to right.
  std::sort(done.begin(), done.end(), [](const Rect& a, const Rect& b) {
    return std::tie(a.y0, a.x0) < std::tie(b.y0, b.x0);
  });
  return done;
}

} // namespace

MapLayer buildMapLayer(const OccupancyGrid& map, std::size_t maxRects) {
  MapLayer layer;
  if (map.empty()) {
    return layer;
  }
  const int longest = std::max(map.width(), map.height());
  for (int block = 1;; block *= 2) {
    const int columns = (map.width() + block - 1) / block;
    const int rows = (map.height() + block - 1) / block;
    const std::vector<Shade> shades = blockShades(map, block, columns, rows);
    // A single block always fits, so the loop ends.
    std::vector<Rect> rects =
        mergeRuns(shades, columns, rows, block >= longest ? SIZE_MAX : maxRects);
    if (rects.empty() &&
        std::any_of(shades.begin(), shades.end(), [](Shade s) { return s != Shade::Unknown; })) {
      continue;
    }
    layer.block = block;
    layer.rects = rects.size();
    for (const Rect& r : rects) {
      // Cell units; the last block of a row or column stops at the map's edge.
      const int x0 = r.x0 * block;
      const int y0 = r.y0 * block;
      const int w = std::min(r.x1 * block, map.width()) - x0;
      const int h = std::min(r.y1 * block, map.height()) - y0;
      std::string& d = r.shade == Shade::Free ? layer.freePath : layer.occupiedPath;
      d += "M" + std::to_string(x0) + " " + std::to_string(y0) + "h" + std::to_string(w) + "v" +
           std::to_string(h) + "h-" + std::to_string(w) + "z";
    }
    return layer;
  }
}

} // namespace rcl::verifier
