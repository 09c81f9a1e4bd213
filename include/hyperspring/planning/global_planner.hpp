// A global planner for the preplanned path: A* over an occupancy grid of the
// prior map for the object's centre, with the map inflated by a clearance,
// then shortcut (line-of-sight), resampled to N points and given headings.
// The object is planned as a point: choose `clearance` ≥ the object's half-size
// you need kept from the map (the spring optimiser then handles the rest).
// Guarantee: every point of `grid_path` and `shortcut` lies in a free cell of the
// inflated grid, hence at least `clearance` from every blocked cell of the map;
// `path` (the resampled chords) is checked the same way and reported in
// `path_clear` (see docs/planner.md).
#pragma once

#include <optional>
#include <stdexcept>

#include "hyperspring/planning/occupancy_grid.hpp"
#include "hyperspring/geometry/path_utils.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring {

/// Thrown when start and goal are not connected in the inflated grid (Python: hyperspring.NoPathError, a RuntimeError).
class NoPathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PlannerSettings {
  double clearance = 0.3;          ///< inflation radius around occupied cells [m] ≥ 0
  bool unknown_is_occupied = true; ///< treat unknown cells as obstacles
  bool diagonal = true;            ///< 8-connected (true) or 4-connected search
  bool shortcut = true;            ///< line-of-sight shortcutting of the grid path
  Eigen::Index points = 30;        ///< N, points of the resampled path (≥ 2)
  HeadingRule heading_rule = HeadingRule::tangent;  ///< how `headings` are derived

  /// Throws std::invalid_argument naming the field: clearance finite and ≥ 0, points ≥ 2.
  void validate() const;
};

struct PlannerResult {
  RowMatrixX2d grid_path;   ///< A* cell centres, with the first and last replaced by the exact start and goal [m]
  RowMatrixX2d shortcut;    ///< after line-of-sight shortcutting (= grid_path when shortcut is off) [m]
  RowMatrixX2d path;        ///< N points equally spaced by arc length along `shortcut`, exact ends [m]
  VectorXd headings;        ///< N headings [rad], unwrapped; start and goal honoured when given
  double length = 0.0;      ///< polyline length of `path` [m]
  Eigen::Index expanded = 0;///< A* node expansions, summed over the attempts (see path_clear)
  /// True when every point of `path` and every chord between consecutive points crosses only
  /// free cells of the inflated grid. False only when N is too small for the passage (the chords
  /// cut the corners of `shortcut`): raise `points` or lower `clearance`.
  bool path_clear = false;
  OccupancyGrid inflated;   ///< the grid the search ran on (map inflated by clearance)
};

/// Plans from start to goal (world points [m], finite, distinct). A* runs over the grid inflated
/// by settings.clearance (8-connected without corner cutting, octile heuristic, or 4-connected;
/// ties broken by lower f, then lower h, then lower cell index: deterministic). Headings
/// [rad, finite] replace the first/last tangent headings when given; HeadingRule::interpolate
/// needs both. Throws std::invalid_argument for bad input (start/goal outside the grid or
/// blocked after inflation are named) and NoPathError when no path exists.
PlannerResult plan_path(const OccupancyGrid& grid, const Vector2d& start, const Vector2d& goal,
                        const PlannerSettings& settings = {}, std::optional<double> start_heading = std::nullopt,
                        std::optional<double> goal_heading = std::nullopt);

}  // namespace hyperspring
