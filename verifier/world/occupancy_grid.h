#pragma once
// A 2-D occupancy grid in the ROS nav_msgs/OccupancyGrid convention: the SLAM map the verifier
// checks motions against, and the ground-truth map the simulator reveals.
//
// Cells are int8: 100 occupied, 0 free, -1 unknown (scale-mode maps also hold 1..99). They are
// stored row-major with cell (0,0) the lower-left one: index = x + y * width. The origin is the
// pose of the lower-left corner of cell (0,0) in the map frame; the grid is rotated by the
// origin's yaw (ROS 1 map_server ignores that yaw; we honour it).
//
// Copies are cheap: they share the cells until one of them is written (copy-on-write), so the
// verifier can keep the map it checked against while execution updates another copy.

#include "world/pose2d.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace rcl::verifier {

/// A cell address: column x (0 at the left) and row y (0 at the bottom). It may lie outside a
/// grid; OccupancyGrid::contains says whether it does.
struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

/// A point in the plane (metres in the map frame, or continuous cell coordinates).
struct Point2 {
  double x = 0;
  double y = 0;
};

struct CellCounts {
  std::size_t free = 0;     // value 0
  std::size_t occupied = 0; // value 100
  std::size_t unknown = 0;  // value -1
  std::size_t other = 0;    // anything else (1..99 from scale mode, raw values)
};

class OccupancyGrid {
public:
  static constexpr std::int8_t kFree = 0;
  static constexpr std::int8_t kOccupied = 100;
  static constexpr std::int8_t kUnknown = -1;

  /// An empty 0 x 0 grid.
  OccupancyGrid() = default;
  /// A grid filled with `fill`. Throws std::invalid_argument for a negative size, a resolution
  /// that is not a positive finite number, or a non-finite origin.
  OccupancyGrid(int width, int height, double resolution, Pose2D origin,
                std::int8_t fill = kUnknown);
  /// A grid over given cells (row-major, lower-left first); cells.size() must be width * height.
  OccupancyGrid(int width, int height, double resolution, Pose2D origin,
                std::vector<std::int8_t> cells);

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return static_cast<std::size_t>(width_) * height_; }
  bool empty() const { return size() == 0; }
  double resolution() const { return resolution_; } // metres per cell side
  const Pose2D& origin() const { return origin_; }

  bool contains(Cell cell) const {
    return cell.x >= 0 && cell.y >= 0 && cell.x < width_ && cell.y < height_;
  }
  /// Row-major index of a cell inside the grid (not checked).
  std::size_t index(Cell cell) const {
    return static_cast<std::size_t>(cell.y) * width_ + static_cast<std::size_t>(cell.x);
  }
  Cell cellAt(std::size_t index) const {
    return {static_cast<int>(index % width_), static_cast<int>(index / width_)};
  }

  /// The value of a cell inside the grid (not checked; use contains() or at()).
  std::int8_t operator[](Cell cell) const { return (*cells_)[index(cell)]; }
  /// The value of a cell; throws std::out_of_range outside the grid.
  std::int8_t at(Cell cell) const;
  /// All cells, row-major from the lower-left.
  std::span<const std::int8_t> cells() const;

  /// Writes one cell; throws std::out_of_range outside the grid. Copies the cells first when
  /// another grid shares them.
  void set(Cell cell, std::int8_t value);
  /// Writable cells for bulk updates (copied first when shared). The span is valid until this
  /// grid is next copied, assigned or destroyed; do not copy the grid while writing through it.
  std::span<std::int8_t> mutableCells();
  /// Whether this grid and `other` share storage (no write has separated them yet).
  bool sharesCellsWith(const OccupancyGrid& other) const {
    return cells_ != nullptr && cells_ == other.cells_;
  }

  // --- map frame <-> grid -------------------------------------------------------------------
  /// Continuous cell coordinates of a map-frame point: cell (i, j) covers [i, i+1) x [j, j+1).
  Point2 worldToGrid(Point2 world) const;
  /// The map-frame point of continuous cell coordinates.
  Point2 gridToWorld(Point2 grid) const;
  /// The cell holding a map-frame point, or nullopt when the point is outside the grid.
  std::optional<Cell> worldToCell(Point2 world) const;
  /// The cell holding a point, possibly outside the grid (coordinates clamped to +-2^30).
  Cell worldToCellUnbounded(Point2 world) const;
  /// The map-frame centre of a cell.
  Point2 cellCenter(Cell cell) const { return gridToWorld({cell.x + 0.5, cell.y + 0.5}); }

  CellCounts countCells() const;

private:
  void detach();

  int width_ = 0;
  int height_ = 0;
  double resolution_ = 1.0;
  Pose2D origin_{};
  double cosYaw_ = 1.0;
  double sinYaw_ = 0.0;
  std::shared_ptr<std::vector<std::int8_t>> cells_;
};

} // namespace rcl::verifier
