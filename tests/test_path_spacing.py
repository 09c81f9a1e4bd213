"""`path.spacing`: metres between pathway points, beside `path.points` (docs/scenarios.md, "path").

A long A* path through a serpentine maze, spaced 0.3 m apart, keeps every chord of the preplanned
centre path in free space of the prior map; the same path cut into 30 points does not.
"""
import math

import numpy as np
import pytest

from hyperspring.scenario import ScenarioError, load_scenario, parse_scenario

WALLS = [  # (x centre, y low, y high), 0.2 m thick, every 2 m: alternately open at the top and at the bottom
    (x, 0.0, 8.5) if i % 2 == 0 else (x, 1.5, 10.0) for i, x in enumerate([2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0,
                                                                             16.0, 18.0])]


def maze(path):
    boxes = [{"center": [x, (lo + hi) / 2], "size": [0.2, hi - lo]} for x, lo, hi in WALLS]
    return {"format": "hyperspring-scenario/1", "name": "maze",
            "workspace": {"lower": [0.0, 0.0], "upper": [20.0, 10.0], "walls": True},
            "obstacles": {"boxes": boxes}, "object": {"length": 0.8, "width": 0.3},
            "supports": {"robot_distance": 0.5}, "robots": {"radius": 0.1},
            "start": [1.0, 1.0, math.pi / 2], "goal": [19.0, 1.0, -math.pi / 2], "path": path}


def crossing_chords(centres):
    """Indices of chords between consecutive centres [m] that pass through a wall (sampled every 5 mm)."""
    bad = []
    for i, (a, b) in enumerate(zip(centres[:-1], centres[1:])):
        t = np.linspace(0.0, 1.0, max(2, int(np.linalg.norm(b - a) / 0.005) + 1))[:, None]
        p = a + t * (b - a)
        for x, lo, hi in WALLS:
            if np.any((np.abs(p[:, 0] - x) <= 0.1) & (p[:, 1] >= lo) & (p[:, 1] <= hi)):
                bad.append(i)
                break
    return bad


PLANNER = {"type": "astar", "clearance": 0.3}


def test_spacing_keeps_the_chords_of_a_long_astar_path_in_free_space():
    sc = parse_scenario(maze({"spacing": 0.3, "heading_rule": "tangent", "planner": PLANNER}))
    centres = sc.preplanned().object_poses[:, :2]
    chords = np.linalg.norm(np.diff(centres, axis=0), axis=1)
    length = chords.sum()
    assert length > 60.0                                  # the serpentine: a long path
    assert len(centres) >= math.ceil(length / 0.3) + 1    # ≤ 0.3 m apart
    assert chords.max() <= 0.3 + 1e-9
    assert crossing_chords(centres) == []
    assert sc.path["spacing"] == pytest.approx(0.3)
    # the same path cut into the paper's 30 points: 2.3 m chords, many through the walls
    few = parse_scenario(maze({"points": 30, "heading_rule": "tangent", "planner": PLANNER}))
    cut = few.preplanned().object_poses[:, :2]
    assert len(cut) == 30 and crossing_chords(cut)


def test_default_spacing_under_a_planner_is_the_papers_and_points_keep_their_count():
    sc = parse_scenario(maze({"heading_rule": "tangent", "planner": PLANNER}))
    centres = sc.preplanned().object_poses[:, :2]
    assert sc.path["spacing"] == pytest.approx(8.0 / 30.0)
    assert np.linalg.norm(np.diff(centres, axis=0), axis=1).max() <= 8.0 / 30.0 + 1e-9
    assert load_scenario("depot").preplanned().object_poses.shape == (30, 3)    # gives points: 30
    straight = parse_scenario(dict(maze({"heading_rule": "tangent", "waypoints": [[1.0, 9.0]]}), obstacles={}))
    assert straight.preplanned().object_poses.shape == (30, 3)                # waypoints: 30 by default
    assert straight.path["spacing"] == 0.0


def test_spacing_with_waypoints_spaces_the_polyline():
    raw = maze({"spacing": 0.5, "waypoints": [[1.0, 9.0]]})
    raw["obstacles"] = {"boxes": []}
    sc = parse_scenario(raw)
    length = 8.0 + math.hypot(18.0, 8.0)
    assert len(sc.preplanned().object_poses) == math.ceil(length / 0.5) + 1


@pytest.mark.parametrize("path, message", [
    ({"points": 30, "spacing": 0.3, "planner": PLANNER}, "path.spacing: give either path.points or path.spacing"),
    ({"spacing": 0.0, "planner": PLANNER}, "path.spacing"),
    ({"spacing": "far", "planner": PLANNER}, "path.spacing"),
    ({"spacing": 0.3, "planner": {"type": "se2"}}, "path.spacing: applies to waypoints and the astar planner"),
])
def test_bad_spacing_names_the_key(path, message):
    with pytest.raises(ScenarioError, match=message):
        parse_scenario(maze(path)).preplanned()
