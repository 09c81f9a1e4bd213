"""hyperspring.optimize: the optimiser-only driver behind `hyperspring optimize` and scripts/results_table.py."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hyperspring import optimize
from hyperspring.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]


def test_points_within_range():
    pts = np.array([[0.0, 0.0], [1.0, 0.0], [5.0, 5.0], [9.9, 0.0]])
    robots = np.array([[0.0, 0.0], [10.0, 0.0]])
    np.testing.assert_array_equal(optimize.points_within_range(pts, robots, 1.0), pts[[0, 1, 3]])
    assert optimize.points_within_range(np.zeros((0, 2)), robots, 1.0).shape == (0, 2)


def test_given_points_are_used_and_certified():
    sc = load_scenario(ROOT / "scenarios" / "doorway.yaml")
    sampled = optimize.optimize_scenario(sc, "hyperelliptic")
    assert sampled.points.shape[1] == 2 and len(sampled.points) > 100
    again = optimize.optimize_scenario(sc, "hyperelliptic", points=sampled.points)
    np.testing.assert_array_equal(again.optimized, sampled.optimized)  # deterministic, same input
    # the certificate agrees with the per-pose clearances of the same path
    clr = optimize.pose_clearances(sc, again.optimized)
    assert clr.shape == (len(again.optimized),)
    assert clr.min() >= again.certificate.min_clearance - 1e-12
    assert again.certificate.collision_free and clr.min() > 0


def test_read_points_errors(tmp_path):
    with pytest.raises(FileNotFoundError, match="does not exist"):
        optimize.read_points(tmp_path / "missing.csv")
    np.save(tmp_path / "bad.npy", np.zeros((4, 3)))
    with pytest.raises(ValueError, match=r"expected M×2 finite obstacle points .* \(4, 3\)"):
        optimize.read_points(tmp_path / "bad.npy")
    (tmp_path / "nan.csv").write_text("# x,y\n1,2\nnan,3\n")
    with pytest.raises(ValueError, match="finite"):
        optimize.read_points(tmp_path / "nan.csv")


def test_certificate_dict_is_plain():
    sc = load_scenario(ROOT / "scenarios" / "doorway.yaml")
    d = optimize.certificate_dict(optimize.optimize_scenario(sc, "none").certificate)
    assert d["collision_free"] is False and isinstance(d["min_clearance"], float) and len(d["worst_pose"]) == 3
