// Occupancy grids in the world frame, as map_server delivers them once loaded:
// a row-major cell array with row 0 at the lowest y (the PGM's bottom row),
// cell (r, c) covering [x0 + c·res, x0 + (c+1)·res) × [y0 + r·res, y0 + (r+1)·res).
// Cells are free (0), occupied (100) or unknown (−1), as in a ROS OccupancyGrid.
// Lengths in metres; cell indices are (row, col) = (along y, along x).
#pragma once

#include <cstdint>
#include <vector>

#include "hyperspring/geometry/obstacles.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring {

/// K×4 row-major boxes, one per row: (x_min, y_min, x_max, y_max) [m].
using BoxMatrix = Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor>;

struct OccupancyGrid {
  static constexpr std::int8_t kFree = 0;
  static constexpr std::int8_t kOccupied = 100;
  static constexpr std::int8_t kUnknown = -1;

  int rows = 0;               ///< cells along y, ≥ 0
  int cols = 0;               ///< cells along x, ≥ 0
  double resolution = 0.05;   ///< cell size [m], finite, > 0
  Vector2d origin = Vector2d::Zero();  ///< world position of cell (0, 0)'s lower-left corner [m], finite
  std::vector<std::int8_t> cells;      ///< rows·cols values, row-major, row 0 at the lowest y

  /// A rows×cols grid [cells] of cell size `resolution` [m] > 0 with every cell set to `value`
  /// (0, 100 or −1); validated.
  static OccupancyGrid filled(int rows, int cols, double resolution, const Vector2d& origin,
                              std::int8_t value = kFree);

  /// Throws std::invalid_argument (naming rows, cols, cells, resolution or origin) if the sizes
  /// disagree, resolution ≤ 0 or non-finite, the origin is non-finite or a value is not 0/100/−1.
  void validate() const;
  /// Value of an in-bounds cell (unchecked: call in_bounds first).
  std::int8_t at(int row, int col) const { return cells[static_cast<std::size_t>(row) * cols + col]; }
  /// Sets an in-bounds cell (unchecked).
  void set(int row, int col, std::int8_t value) { cells[static_cast<std::size_t>(row) * cols + col] = value; }
  bool in_bounds(int row, int col) const { return row >= 0 && row < rows && col >= 0 && col < cols; }
  /// Cell (row, col) containing a world point [m] (half-open cells, floor rule); may be out of
  /// bounds. Coordinates beyond ±2^30 cells are clamped there. Throws std::invalid_argument for a
  /// non-finite point.
  Eigen::Vector2i cell_of(const Vector2d& point) const;
  /// World position of a cell's centre [m] (any row/col, in bounds or not).
  Vector2d cell_center(int row, int col) const;
  /// True for occupied cells and for cells outside the grid; unknown cells count as occupied
  /// when `unknown_is_occupied`.
  bool blocked(int row, int col, bool unknown_is_occupied) const;
  /// Grid width (cols·res) and height (rows·res) [m].
  Vector2d extent() const { return Vector2d(cols * resolution, rows * resolution); }
};

/// Occupied cells merged into few axis-aligned boxes (greedy: longest runs along x, scanning
/// rows from the lowest y, each run extended along +y while the whole run stays occupied and
/// unclaimed). The boxes are disjoint and their union is exactly the set of blocked cells.
/// Returns K×4 (x_min, y_min, x_max, y_max) [m]; the grid is validated first.
BoxMatrix merge_occupied_boxes(const OccupancyGrid& grid, bool unknown_is_occupied = false);

/// merge_occupied_boxes as counter-clockwise ConvexPolygons (4 vertices each, from (x_min, y_min)).
std::vector<ConvexPolygon> merge_occupied_cells(const OccupancyGrid& grid, bool unknown_is_occupied = false);

/// Centres [m] of the blocked cells that have at least one in-bounds non-blocked cell among
/// their 8 neighbours (what a laser in free space could hit), row-major order. M×2.
RowMatrixX2d occupied_boundary_points(const OccupancyGrid& grid, bool unknown_is_occupied = false);

/// The grid dilated by a Euclidean disc: a cell becomes occupied (100) when its square comes
/// strictly closer than `radius` [m] (finite, ≥ 0) to the square of a blocked cell, i.e. the
/// cells that meet the open radius-neighbourhood of the blocked cells. Every point of a cell
/// left non-blocked is therefore at least `radius` from every blocked cell of the input.
/// Blocked source cells (unknown ones too when `unknown_is_occupied`) become 100; other cells
/// keep their value. radius = 0 returns the grid unchanged (up to unknown → 100). Cost
/// O(rows·cols + boundary cells · disc cells), using a precomputed disc offset list.
OccupancyGrid inflate(const OccupancyGrid& grid, double radius, bool unknown_is_occupied = true);

/// True when every cell the segment a→b [m] passes through (supercover: every cell containing
/// a point of the segment, found by walking the columns it crosses, widened by 1e−9 cell to be
/// safe against rounding) is in bounds and not blocked.
bool segment_free(const OccupancyGrid& grid, const Vector2d& a, const Vector2d& b, bool unknown_is_occupied = true);

/// Exact obstacles burnt into an occupancy grid for the global planner. The base grid is
/// `maps[0]` when there is one (its cells kept, unknown cells stay −1), else a free grid over the
/// rectangle [lower, upper] at `resolution` [m] > 0 (ceil((upper − lower)/resolution − 1e−9)
/// cells each way, origin at `lower`). A cell becomes occupied (100) when a polygon or circle
/// of `shapes` comes within half a cell diagonal (resolution·√½) of its centre (signed
/// distance ≤ that margin, so thin obstacles are never lost), or when its centre falls on an
/// occupied cell of a further map (`maps[1..]`; unknown cells too when `unknown_is_occupied`).
/// With `unknown_is_occupied`, every remaining unknown cell becomes occupied as well.
/// `shapes.points` are ignored. Throws std::invalid_argument for a bad grid, polygon or range.
OccupancyGrid rasterize(const Obstacles& shapes, const std::vector<OccupancyGrid>& maps, bool unknown_is_occupied,
                        const Vector2d& lower, const Vector2d& upper, double resolution);

}  // namespace hyperspring
