// A global planner for the preplanned path: A* over an occupancy grid of the
// prior map for the object's centre, with the map inflated by a clearance,
// then shortcut (line-of-sight), resampled to N points and given headings.
#pragma once

#include <optional>
#include <stdexcept>

#include "hyperspring/occupancy_grid.hpp"
#include "hyperspring/path_utils.hpp"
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
  HeadingRule heading_rule = HeadingRule::tangent;
};

struct PlannerResult {
  RowMatrixX2d grid_path;   ///< cell centres of the A* path, start and goal included [m]
  RowMatrixX2d shortcut;    ///< after shortcutting [m]
  RowMatrixX2d path;        ///< N points equally spaced by arc length [m]
  VectorXd headings;        ///< N headings [rad], start and goal honoured when given
  double length = 0.0;      ///< length of `path` [m]
  Eigen::Index expanded = 0;///< A* node expansions
};

/// Plans from start to goal (world points [m]). Throws std::invalid_argument for
/// bad input (start/goal outside the grid or blocked after inflation are named)
/// and NoPathError when no path exists.
PlannerResult plan_path(const OccupancyGrid& grid, const Vector2d& start, const Vector2d& goal,
                        const PlannerSettings& settings = {}, std::optional<double> start_heading = std::nullopt,
                        std::optional<double> goal_heading = std::nullopt);

}  // namespace hyperspring
