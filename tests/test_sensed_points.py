"""Obstacle points from simulated laser scans along the preplanned path (optimize mode's sensed points)."""
import numpy as np
import pytest

from hyperspring import _core
from hyperspring.optimize import optimize_scenario, sensed_points
from hyperspring.scenario import obstacle_boundary_points, parse_scenario


def _scenario(noise=0.0):
    # A wall right of the path (x = 2) and, behind it as seen from the path, a box at x in [3, 3.4].
    return parse_scenario({
        "format": "hyperspring-scenario/1", "name": "occlusion", "seed": 5,
        "workspace": {"lower": [-2.0, -2.0], "upper": [6.0, 4.0], "walls": True},
        "obstacles": {"boxes": [{"center": [2.0, 1.0], "size": [0.2, 8.0]},
                                {"center": [3.2, 1.0], "size": [0.4, 0.4]}]},
        "object": {"length": 1.2, "width": 0.3}, "supports": {"robot_distance": 0.8}, "robots": {"radius": 0.15},
        "start": [0.0, -1.0, "90deg"], "goal": [0.0, 3.0, "90deg"],
        "path": {"points": 10, "waypoints": []},
        "sensor": {"laser": {"beams": 360, "angle_increment": "1deg", "range_max": 4.0, "noise_std": noise}},
    })


def _truth_distance(sc, pts):
    truth = obstacle_boundary_points(sc.obstacles, sc.workspace, 0.005)
    return np.min(np.linalg.norm(pts[:, None, :] - truth[None, :, :], axis=2), axis=1)


def test_sensed_points_lie_on_the_truth_and_never_behind_a_wall():
    sc = _scenario()
    pts = sensed_points(sc, sc.preplanned())
    assert len(pts) > 100
    assert np.max(_truth_distance(sc, pts)) < 0.01           # every return is on a true boundary
    assert not np.any(pts[:, 0] > 2.1 + 1e-6)                 # nothing beyond the wall's far face (the box is hidden)
    # The truth's boundary points (what optimize mode gives without scans) include the hidden box.
    truth = optimize_scenario(sc, "hyperelliptic").points
    assert np.any((truth[:, 0] > 2.9) & (truth[:, 0] < 3.5) & (np.abs(truth[:, 1] - 1.0) < 0.3))
    scanned = optimize_scenario(sc, "hyperelliptic", sensing="scans")
    assert np.array_equal(scanned.points, pts)


def test_sensed_points_are_deterministic_for_a_seed_and_noisy_with_noise():
    sc = _scenario(noise=0.02)
    a, b = sensed_points(sc, sc.preplanned(), seed=3), sensed_points(sc, sc.preplanned(), seed=3)
    c = sensed_points(sc, sc.preplanned(), seed=4)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)
    d = _truth_distance(sc, a)
    assert 0.005 < np.median(d) < 0.04                        # about the 2 cm range noise


def test_sensed_points_bad_input_is_named():
    sc = _scenario()
    with pytest.raises(ValueError, match="object_poses"):
        _core.sensed_points_along(sc.scene(), np.zeros((2, 2)), 0, 0.02)
    with pytest.raises(ValueError, match="spacing"):
        _core.sensed_points_along(sc.scene(), np.zeros((2, 3)), 0, -1.0)
    with pytest.raises(ValueError, match="sensing"):
        optimize_scenario(sc, "hyperelliptic", sensing="lidar")


def test_optimize_command_with_scanned_points(tmp_path, capsys):
    import json
    from pathlib import Path

    from hyperspring import cli

    scenario = str(Path(__file__).resolve().parents[1] / "scenarios" / "doorway.yaml")
    rc = cli.main(["optimize", scenario, "--sensing", "scans", "--scan-seed", "7", "--out", str(tmp_path / "s")])
    assert rc in (0, 1)  # 1: the optimised path collides (the exit code of `optimize`)
    rep = json.loads((tmp_path / "s" / "certificate.json").read_text())
    assert rep["sensing"] == "scans" and rep["obstacle_points"] > 0
    import subprocess
    import sys

    for bad in (["--sensing", "lidar"], ["--scan-seed", "-1"]):
        p = subprocess.run([sys.executable, "-m", "hyperspring", "optimize", scenario, *bad, "--out", str(tmp_path / "x")],
                           capture_output=True, text=True)
        assert p.returncode == 2 and bad[0] in p.stderr and "Traceback" not in p.stderr
