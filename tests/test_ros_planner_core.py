"""The planner node's core without ROS: goals on a map, the remaining path, one correction."""
from __future__ import annotations

import math

import numpy as np
import pytest

from hyperspring import _core
from hyperspring.ros.planner_node import PlannerCore, planner_groups
from hyperspring.scenario import load_scenario
from hyperspring.shipped import resolve


@pytest.fixture()
def core():
    sc = load_scenario(resolve("doorway")).with_overrides(quick=True)
    c = PlannerCore(sc, "hyperelliptic", planner_groups(sc, "hyperelliptic"))
    start = np.asarray(sc.start, dtype=float)
    u = np.array([math.cos(start[2]), math.sin(start[2])])
    c.robot = [np.array([*(start[:2] + s * u), start[2]]) for s in sc.supports]
    return c


def test_goal_on_a_map_goes_around_a_block_and_a_bad_path_is_refused(core):
    cells = np.zeros((80, 160), dtype=np.int8)
    cells[30:50, 70:90] = 100  # a 1 m block on the straight line from (0, 2) to (6, 2)
    grid = _core.OccupancyGrid(cells, 0.05, [-1.0, 0.0])
    core.set_goal(np.array([6.0, 2.0, 0.0]), grid)
    assert np.allclose(core.poses[0, :2], [0.0, 2.0], atol=1e-9) and np.allclose(core.poses[-1, :2], [6.0, 2.0])
    mid = core.poses[np.argmin(np.abs(core.poses[:, 0] - 3.0))]
    assert abs(mid[1] - 2.0) > 0.5  # around the block, not through it
    core.set_goal(np.array([6.0, 2.0, 0.0]))
    assert np.allclose(core.poses[:, 1], 2.0)  # no map: the straight line
    with pytest.raises(ValueError, match="finite"):
        core.set_path(np.array([[0.0, 0.0, 0.0], [math.nan, 1.0, 0.0]]))


def test_a_correction_pushes_the_remaining_path_away_from_the_scan(core):
    core.set_path(core.sc.preplanned().object_poses)
    y = core.sc.start[1]
    core.scans = [np.column_stack([np.full(40, 3.0), np.linspace(y - 0.15, y + 0.1, 40)]), None]  # a post at x = 3
    before = certify(core, core.poses)
    out = core.correct()
    P, _, l0p, l0q = core.remaining()
    assert np.allclose(out["P"][0], core.robot[0][:2])  # starts at robot 1's believed position
    assert out["status"]["scan_points"] > 5 and out["status"]["method"] == "hyperelliptic"
    after = certify(core, out["object"])
    assert after > before and after == pytest.approx(out["status"]["clearance"], abs=1e-6)
    assert len(l0p) == len(P) - 1 and np.all(l0q > 0)


def certify(core, poses):
    pts = np.vstack([p for p in core.scans if p is not None])
    return _core.certify_path(np.ascontiguousarray(poses), core.sc.object["length"], core.sc.object["width"],
                              points=pts).clearance_lower_bound
