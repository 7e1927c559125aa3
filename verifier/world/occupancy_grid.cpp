#include "world/occupancy_grid.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rcl::verifier {
namespace {

void validate(int width, int height, double resolution, const Pose2D& origin) {
  if (width < 0 || height < 0) {
    throw std::invalid_argument("OccupancyGrid: negative size " + std::to_string(width) + " x " +
                                std::to_string(height));
  }
  if (!(resolution > 0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("OccupancyGrid: resolution must be a positive number");
  }
  if (!std::isfinite(origin.x) || !std::isfinite(origin.y) || !std::isfinite(origin.yaw)) {
    throw std::invalid_argument("OccupancyGrid: origin must be finite");
  }
}

int clampToInt(double value) {
  constexpr double kLimit = 1 << 30;
  if (std::isnan(value)) {
    return static_cast<int>(kLimit);
  }
  return static_cast<int>(std::fmax(-kLimit, std::fmin(kLimit, value)));
}

} // namespace

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, Pose2D origin,
                             std::int8_t fill)
    : OccupancyGrid(
          width, height, resolution, origin,
          std::vector<std::int8_t>(
              width > 0 && height > 0 ? static_cast<std::size_t>(width) * height : 0, fill)) {}

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, Pose2D origin,
                             std::vector<std::int8_t> cells)
    : width_(width), height_(height), resolution_(resolution), origin_(origin) {
  validate(width, height, resolution, origin);
  if (cells.size() != size()) {
    throw std::invalid_argument("OccupancyGrid: " + std::to_string(cells.size()) +
                                " cells given for a " + std::to_string(width) + " x " +
                                std::to_string(height) + " grid");
  }
  cosYaw_ = std::cos(origin.yaw);
  sinYaw_ = std::sin(origin.yaw);
  cells_ = std::make_shared<std::vector<std::int8_t>>(std::move(cells));
}

std::int8_t OccupancyGrid::at(Cell cell) const {
  if (!contains(cell)) {
    throw std::out_of_range("OccupancyGrid: cell (" + std::to_string(cell.x) + ", " +
                            std::to_string(cell.y) + ") is outside the " + std::to_string(width_) +
                            " x " + std::to_string(height_) + " grid");
  }
  return (*this)[cell];
}

std::span<const std::int8_t> OccupancyGrid::cells() const {
  if (cells_ == nullptr) {
    return {};
  }
  return {cells_->data(), cells_->size()};
}

void OccupancyGrid::detach() {
  if (cells_ != nullptr && cells_.use_count() > 1) {
    cells_ = std::make_shared<std::vector<std::int8_t>>(*cells_);
  }
}

void OccupancyGrid::set(Cell cell, std::int8_t value) {
  if (!contains(cell)) {
    throw std::out_of_range("OccupancyGrid: cell (" + std::to_string(cell.x) + ", " +
                            std::to_string(cell.y) + ") is outside the " + std::to_string(width_) +
                            " x " + std::to_string(height_) + " grid");
  }
  detach();
  (*cells_)[index(cell)] = value;
}

std::span<std::int8_t> OccupancyGrid::mutableCells() {
  if (cells_ == nullptr) {
    return {};
  }
  detach();
  return {cells_->data(), cells_->size()};
}

Point2 OccupancyGrid::worldToGrid(Point2 world) const {
  const double dx = world.x - origin_.x;
  const double dy = world.y - origin_.y;
  return {(cosYaw_ * dx + sinYaw_ * dy) / resolution_,
          (-sinYaw_ * dx + cosYaw_ * dy) / resolution_};
}

Point2 OccupancyGrid::gridToWorld(Point2 grid) const {
  const double lx = grid.x * resolution_;
  const double ly = grid.y * resolution_;
  return {origin_.x + cosYaw_ * lx - sinYaw_ * ly, origin_.y + sinYaw_ * lx + cosYaw_ * ly};
}

std::optional<Cell> OccupancyGrid::worldToCell(Point2 world) const {
  const Point2 grid = worldToGrid(world);
  // Compare as doubles first: the point may be far outside int range (or NaN).
  if (!(grid.x >= 0 && grid.y >= 0 && grid.x < width_ && grid.y < height_)) {
    return std::nullopt;
  }
  const Cell cell{static_cast<int>(grid.x), static_cast<int>(grid.y)};
  // Rounding can put a point a hair below width onto width itself.
  return contains(cell) ? std::optional<Cell>(cell) : std::nullopt;
}

Cell OccupancyGrid::worldToCellUnbounded(Point2 world) const {
  const Point2 grid = worldToGrid(world);
  return {clampToInt(std::floor(grid.x)), clampToInt(std::floor(grid.y))};
}

CellCounts OccupancyGrid::countCells() const {
  CellCounts counts;
  for (const std::int8_t value : cells()) {
    switch (value) {
    case kFree:
      ++counts.free;
      break;
    case kOccupied:
      ++counts.occupied;
      break;
    case kUnknown:
      ++counts.unknown;
      break;
    default:
      ++counts.other;
      break;
    }
  }
  return counts;
}

} // namespace rcl::verifier
