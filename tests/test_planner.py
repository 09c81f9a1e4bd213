"""Global planner: free space, a wall with a gap, no path, bad input, headings, and paths on the
real depot and turtlebot3 maps checked point by point and segment by segment."""
from pathlib import Path

import numpy as np
import pytest

import hyperspring as hs
from hyperspring.maps import grid_from_array, load_ros_map

MAPS = Path(__file__).resolve().parent.parent / "scenarios" / "maps"


def wall_with_gap():
    occ = np.zeros((40, 60), bool)
    occ[:, 30] = True
    occ[25:35, 30] = False  # gap: y in [0.5, 1.5) with origin (-1, -2), res 0.1
    return grid_from_array(occ, 0.1, (-1.0, -2.0))


def plan(grid, start, goal, **kw):
    heading = {k: kw.pop(k) for k in ("start_heading", "goal_heading") if k in kw}
    settings = hs.PlannerSettings(**kw)
    return hs.plan_path(grid, start, goal, settings, **heading), settings


def check(grid, res, settings):
    inflated = res.inflated
    assert res.path_clear
    for p in res.path:
        assert not inflated.blocked(*inflated.cell_of(p), settings.unknown_is_occupied), p
    for a, b in zip(res.path[:-1], res.path[1:]):
        assert hs.geometry.segment_free(inflated, a, b, settings.unknown_is_occupied), (a, b)
    np.testing.assert_array_equal(
        inflated.cells, hs.geometry.inflate(grid, settings.clearance, settings.unknown_is_occupied).cells)
    h = res.headings
    assert h.shape == (settings.points,) and np.isfinite(h).all()
    assert (np.abs(np.diff(h)) <= np.pi).all()


def test_straight_line_in_an_empty_map():
    g = grid_from_array(np.zeros((40, 60), bool), 0.1, (-1.0, -2.0))
    start, goal = np.array([-0.43, 0.017]), np.array([4.31, 0.017])
    res, settings = plan(g, start, goal, clearance=0.2, points=11)
    assert res.path.shape == (11, 2) and res.path.dtype == np.float64
    np.testing.assert_array_equal(res.path[0], start)
    np.testing.assert_array_equal(res.path[-1], goal)
    np.testing.assert_allclose(res.path[:, 1], 0.017, atol=1e-12)
    np.testing.assert_allclose(res.path[:, 0], np.linspace(start[0], goal[0], 11), atol=1e-12)
    np.testing.assert_allclose(res.headings, 0.0, atol=1e-12)
    assert res.length == pytest.approx(goal[0] - start[0])
    assert res.shortcut.shape == (2, 2)
    check(g, res, settings)
    with pytest.raises(AttributeError):
        res.length = 3.0


def test_wall_with_a_gap_forces_the_path_through_the_gap():
    g = wall_with_gap()
    for diagonal in (True, False):
        res, settings = plan(g, (0.0, -1.5), (4.0, -1.5), clearance=0.15, points=60, diagonal=diagonal)
        check(g, res, settings)
        # Where the shortcut crosses the wall's centre line x = 2.05, it is inside the gap.
        s = res.shortcut
        crossings = [s[i, 1] + (2.05 - s[i, 0]) / (s[i + 1, 0] - s[i, 0]) * (s[i + 1, 1] - s[i, 1])
                     for i in range(len(s) - 1) if (s[i, 0] - 2.05) * (s[i + 1, 0] - 2.05) < 0]
        assert len(crossings) == 1 and 0.65 < crossings[0] < 1.35
        assert res.length > 4.5


def test_enclosed_goal_raises_no_path_error():
    occ = np.zeros((40, 60), bool)
    occ[10:21, 10] = occ[10:21, 20] = occ[10, 10:21] = occ[20, 10:21] = True
    g = grid_from_array(occ, 0.1, (-1.0, -2.0))
    assert issubclass(hs.planning.NoPathError, RuntimeError)
    with pytest.raises(hs.planning.NoPathError, match="no path from start"):
        hs.plan_path(g, (3.0, 1.0), g.cell_center(15, 15), hs.PlannerSettings(clearance=0.0))


def test_bad_input_is_named():
    g = wall_with_gap()
    s = hs.PlannerSettings(clearance=0.15)
    with pytest.raises(ValueError, match=r"start \(2\.0\d*, -1\.95\) lies in cell \(0, 30\), which is blocked"):
        hs.plan_path(g, (2.05, -1.95), (4.0, 0.0), s)
    with pytest.raises(ValueError, match="goal .* blocked after inflating"):
        hs.plan_path(g, (0.0, 0.0), (1.95, -1.0), s)  # free in the map, within clearance of the wall
    with pytest.raises(ValueError, match="start .* is outside the grid"):
        hs.plan_path(g, (-5.0, 0.0), (4.0, 0.0), s)
    with pytest.raises(ValueError, match="start must be finite"):
        hs.plan_path(g, (np.nan, 0.0), (4.0, 0.0), s)
    with pytest.raises(ValueError, match=r"start must be \(x, y\)"):
        hs.plan_path(g, (0.0, 0.0, 0.0), (4.0, 0.0), s)
    with pytest.raises(ValueError, match="goal must differ from start"):
        hs.plan_path(g, (0.0, 0.0), (0.0, 0.0), s)
    with pytest.raises(ValueError, match="start_heading must be finite"):
        hs.plan_path(g, (0.0, 0.0), (4.0, 0.0), s, start_heading=np.inf)
    with pytest.raises(ValueError, match="points must be >= 2, got 1"):
        hs.PlannerSettings(points=1)
    with pytest.raises(ValueError, match="points must be >= 2, got 0"):
        s.points = 0
    with pytest.raises(ValueError, match="clearance"):
        hs.PlannerSettings(clearance=-0.1)
    with pytest.raises(ValueError, match="clearance"):
        s.clearance = np.nan
    with pytest.raises(ValueError, match="goal_heading"):
        hs.plan_path(g, (0.0, 0.0), (4.0, 0.0), hs.PlannerSettings(heading_rule=hs.geometry.HeadingRule.interpolate),
                     start_heading=0.0)
    with pytest.raises(TypeError):
        hs.PlannerSettings(0.3)  # keyword-only


def test_settings_round_trip_fields():
    s = hs.PlannerSettings(clearance=0.4, unknown_is_occupied=False, diagonal=False, shortcut=False, points=7,
                           heading_rule=hs.geometry.HeadingRule.interpolate)
    assert (s.clearance, s.unknown_is_occupied, s.diagonal, s.shortcut, s.points) == (0.4, False, False, False, 7)
    assert s.heading_rule == hs.geometry.HeadingRule.interpolate
    s.points = 12
    assert s.points == 12
    d = hs.PlannerSettings()
    assert (d.clearance, d.points, d.diagonal, d.shortcut, d.unknown_is_occupied) == (0.3, 30, True, True, True)


def test_headings_honour_the_ends_and_interpolate():
    g = wall_with_gap()
    res, _ = plan(g, (0.0, -1.5), (4.0, -1.5), clearance=0.15, points=40,
                  start_heading=2 * np.pi + 0.1, goal_heading=-0.2)
    assert res.headings[0] == 2 * np.pi + 0.1
    assert np.remainder(res.headings[-1] + 0.2 + np.pi, 2 * np.pi) - np.pi == pytest.approx(0.0, abs=1e-12)
    assert (np.abs(np.diff(res.headings)) <= np.pi).all()
    res, _ = plan(g, (0.0, -1.5), (4.0, -1.5), clearance=0.15, points=40, heading_rule=hs.geometry.HeadingRule.interpolate,
                  start_heading=0.5, goal_heading=2.5)
    s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(res.path, axis=0), axis=1))]
    np.testing.assert_allclose(res.headings, 0.5 + 2.0 * s / s[-1], atol=1e-12)


def test_deterministic():
    g = wall_with_gap()
    a = hs.plan_path(g, (0.0, -1.5), (4.0, -1.5), hs.PlannerSettings(clearance=0.15))
    b = hs.plan_path(g, (0.0, -1.5), (4.0, -1.5), hs.PlannerSettings(clearance=0.15))
    np.testing.assert_array_equal(a.grid_path, b.grid_path)
    np.testing.assert_array_equal(a.path, b.path)
    assert a.expanded == b.expanded


# Free points chosen on the maps (see test_maps for how the maps were inspected): on the depot,
# (2, 2) and (28, 13) are opposite corners of the warehouse floor and (1, 14) -> (29, 1) crosses
# it diagonally; on turtlebot3_world the pairs cross the arena between the pillars.
@pytest.mark.parametrize("name, start, goal, clearance", [
    ("depot", (2.0, 2.0), (28.0, 13.0), 0.3),
    ("depot", (1.0, 14.0), (29.0, 1.0), 0.5),
    ("turtlebot3_world", (-1.8, -0.5), (1.8, 0.5), 0.2),
    ("turtlebot3_world", (-0.5, -1.7), (0.5, 1.7), 0.15),
])
def test_real_map_paths_stay_clear_of_the_inflated_obstacles(name, start, goal, clearance):
    g = load_ros_map(MAPS / name / "map.yaml")
    res, settings = plan(g, start, goal, clearance=clearance, points=30)
    np.testing.assert_array_equal(res.path[0], start)
    np.testing.assert_array_equal(res.path[-1], goal)
    check(g, res, settings)
    for a, b in zip(res.shortcut[:-1], res.shortcut[1:]):
        assert hs.geometry.segment_free(res.inflated, a, b)
    # Every path point keeps the clearance from every occupied cell (as a square).
    occ = hs.planning.occupied_boundary_points(g, True)
    gap = np.maximum(np.abs(res.path[:, None, :] - occ[None, :, :]) - g.resolution / 2, 0.0)
    assert np.hypot(gap[..., 0], gap[..., 1]).min() >= clearance - 1e-9
    # Equal spacing: arc length along the shortcut of point k is k L / (N - 1) (chords are
    # never longer than that spacing).
    spacing = np.sum(np.linalg.norm(np.diff(res.shortcut, axis=0), axis=1)) / 29
    assert np.linalg.norm(np.diff(res.path, axis=0), axis=1).max() <= spacing + 1e-9
