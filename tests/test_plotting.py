"""Figures render headless and are non-trivial images."""
from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from hyperspring import plotting
from hyperspring.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]


def test_backend_is_agg():
    assert plt.get_backend().lower() == "agg"


def test_fig3_fig4(tmp_path):
    for f in (plotting.plot_hyperellipses(tmp_path / "f3.png"), plotting.plot_repulsion(tmp_path / "f4.png")):
        assert f.stat().st_size > 10_000


def test_trajectory_and_time_series(tmp_path):
    sc = load_scenario(ROOT / "scenarios" / "paper.yaml")
    pre = sc.preplanned()
    fig, ax = plt.subplots()
    clr = np.linspace(-0.1, 0.5, len(pre.object_poses))
    plotting.plot_trajectory(ax, sc, pre.object_poses, method="none", title="t", clearance=clr,
                             collisions=np.array([[3.0, 3.0]]))
    assert plotting._save(fig, tmp_path / "traj.png").stat().st_size > 10_000
    t = np.linspace(0, 10, 50)
    f = plotting.plot_time_series(tmp_path / "ts.png", {"none": {"t": t, "clearance": np.sin(t),
                                                                 "formation_error": 1e-3 * t}}, 0.1)
    assert f.stat().st_size > 10_000


def test_rectangle_corners():
    c = plotting.rectangle_corners((1.0, 2.0, np.pi / 2), 2.0, 0.4)
    np.testing.assert_allclose(c.mean(axis=0), [1.0, 2.0], atol=1e-12)
    np.testing.assert_allclose(np.ptp(c, axis=0), [0.4, 2.0], atol=1e-12)
