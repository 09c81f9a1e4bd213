// Occupancy grids in the world frame, as map_server delivers them once loaded:
// a row-major cell array with row 0 at the lowest y (the PGM's bottom row),
// cell (r, c) covering [x0 + c·res, x0 + (c+1)·res) × [y0 + r·res, y0 + (r+1)·res).
// Cells are free (0), occupied (100) or unknown (−1), as in a ROS OccupancyGrid.
#pragma once

#include <cstdint>
#include <vector>

#include "hyperspring/obstacles.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring {

struct OccupancyGrid {
  static constexpr std::int8_t kFree = 0;
  static constexpr std::int8_t kOccupied = 100;
  static constexpr std::int8_t kUnknown = -1;

  int rows = 0;               ///< cells along y
  int cols = 0;               ///< cells along x
  double resolution = 0.05;   ///< cell size [m] > 0
  Vector2d origin = Vector2d::Zero();  ///< world position of cell (0, 0)'s lower-left corner [m]
  std::vector<std::int8_t> cells;      ///< rows·cols values, row-major, row 0 at the lowest y

  /// Throws std::invalid_argument if the sizes disagree, resolution ≤ 0 or a value is not 0/100/−1.
  void validate() const;
  std::int8_t at(int row, int col) const { return cells[static_cast<std::size_t>(row) * cols + col]; }
  bool in_bounds(int row, int col) const { return row >= 0 && row < rows && col >= 0 && col < cols; }
  /// Cell containing a world point; may be out of bounds.
  Eigen::Vector2i cell_of(const Vector2d& point) const;
  /// World position of a cell's centre [m].
  Vector2d cell_center(int row, int col) const;
  /// True for occupied cells; unknown cells count as occupied when `unknown_is_occupied`.
  bool blocked(int row, int col, bool unknown_is_occupied) const;
};

/// Occupied cells merged into few axis-aligned boxes (greedy: longest runs
/// along x, extended along y), covering exactly the occupied cells.
std::vector<ConvexPolygon> merge_occupied_cells(const OccupancyGrid& grid, bool unknown_is_occupied = false);

/// Centres of the occupied cells that border a non-occupied cell (what a laser could hit) [m].
RowMatrixX2d occupied_boundary_points(const OccupancyGrid& grid, bool unknown_is_occupied = false);

/// The grid with every cell within `radius` [m] (≥ 0) of an occupied cell marked occupied.
OccupancyGrid inflate(const OccupancyGrid& grid, double radius, bool unknown_is_occupied = true);

}  // namespace hyperspring
