"""Planning: occupancy grids, the grid A* preplanner, the SE(2) planner of the carried system and the
rasterisation of obstacle sets for them (C++ ``hyperspring/planning``)."""
from __future__ import annotations

from typing import Any, Dict, Union

from . import _core
from ._core import (NoPathError, OccupancyGrid, PlannerResult, PlannerSettings, Se2PlannerSettings, Se2PlanResult,
                    Se2System, merge_occupied_boxes, merge_occupied_cells, occupied_boundary_points, plan_path,
                    plan_se2, rasterize_obstacles, se2_path_clearance, se2_planner_available, se2_system_clearance)
from .scenario import ObstacleSpec, _workspace, to_obstacle_set

__all__ = ["NoPathError", "OccupancyGrid", "PlannerResult", "PlannerSettings", "Se2PlannerSettings", "Se2PlanResult",
           "Se2System", "merge_occupied_boxes", "merge_occupied_cells", "occupied_boundary_points", "plan_path",
           "plan_se2", "rasterize", "rasterize_obstacles", "se2_path_clearance", "se2_planner_available",
           "se2_system_clearance"]


def rasterize(obstacles: Union[_core.ObstacleSet, ObstacleSpec], workspace: Union[_core.Workspace, Dict[str, Any]],
              resolution: float) -> OccupancyGrid:
    """The occupancy grid of an obstacle set for the global planner: its first map with every other
    obstacle burnt in, or a free grid over the workspace at ``resolution`` [m]. A cell is occupied
    when an obstacle comes within half a cell diagonal of its centre; ``grid_unknown_is_occupied``
    marks unknown cells occupied.

    ``obstacles`` is an ``ObstacleSet`` or a scenario's obstacle spec (``Scenario.prior_map``,
    ``Scenario.true_map``); ``workspace`` a ``Workspace`` or a scenario's ``workspace`` mapping.
    """
    shapes = to_obstacle_set(obstacles) if isinstance(obstacles, ObstacleSpec) else obstacles
    box = workspace if isinstance(workspace, _core.Workspace) else _workspace(workspace)
    return _core.rasterize(shapes, box, resolution)
