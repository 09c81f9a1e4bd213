"""Reliability: sizes bounded with clear errors, adaptive's time budget honoured inside an
attempt, Simulator.run's callback stopping on any false value. docs/reliability.md."""
from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import hyperspring as hs
from hyperspring.optimize import MAX_OBSTACLE_POINTS, read_points
from hyperspring.scenario import ScenarioError, parse_scenario

ROOT = Path(__file__).resolve().parents[1]
DOORWAY = (ROOT / "scenarios" / "doorway.yaml").read_text()


def test_path_points_are_bounded_before_any_work(tmp_path):
    text = DOORWAY.replace("{points: 30,", "{points: 100000000,")
    with pytest.raises(ScenarioError, match=r"path\.points must be <= 100000 \(poses of the path\), got 100000000"):
        parse_scenario(text, "huge.yaml", ROOT / "scenarios")
    (tmp_path / "huge.yaml").write_text(text)
    t0 = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "hyperspring", "optimize", str(tmp_path / "huge.yaml"),
                           "--out", str(tmp_path / "o")], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2, done.stderr  # a usage error, not 1 ("not collision-free") after a MemoryError
    assert "huge.yaml" in done.stderr and "path.points" in done.stderr and "Traceback" not in done.stderr
    assert time.perf_counter() - t0 < 60


def test_beams_are_bounded():
    with pytest.raises(ScenarioError, match=r"sensor\.laser\.beams must be <= 100000"):
        parse_scenario(DOORWAY.replace("{beams: 1000,", "{beams: 10000000,"), "b.yaml", ROOT / "scenarios")


def test_points_files_are_bounded(tmp_path, monkeypatch):
    import hyperspring.optimize as opt

    monkeypatch.setattr(opt, "MAX_OBSTACLE_POINTS", 10)
    np.save(tmp_path / "p.npy", np.zeros((11, 2)))
    with pytest.raises(ValueError, match="11 obstacle points, over the limit of 10"):
        read_points(tmp_path / "p.npy")
    assert MAX_OBSTACLE_POINTS == 2_000_000
    with pytest.raises(ValueError, match=r"not a regular file \(a device\)"):
        read_points("/dev/zero")


def test_adaptive_time_budget_ends_an_attempt_mid_sweeps():
    L, H, C = 2.0, 0.4, 1.5
    n = 3000
    P = np.column_stack([np.linspace(0.0, 30.0, n), np.zeros(n)])
    theta = np.zeros(n)
    xs = np.arange(0.0, 30.0, 0.01)
    pts = np.column_stack([xs, np.full_like(xs, 0.1)])  # inside the object band all along: no early certificate
    s = hs.OptimizerSettings(iterations=20000, tolerance=0.0,
                             adaptive=hs.AdaptiveSettings(time_budget=0.5, max_attempts=50))
    pot = hs.HyperellipticPotential(L, H, robot_distance=C)
    t0 = time.perf_counter()
    r = hs.correct_path(pot, P, theta, pts, method="adaptive", settings=s)
    took = time.perf_counter() - t0
    kinds = [a.kind for a in r.attempts]
    assert kinds[:2] == ["unchanged", "rule"], kinds
    rule = r.attempts[1]
    assert rule.sweeps < rule.iterations, (rule.sweeps, rule.iterations)  # ended by the clock, not the sweeps
    assert took < 0.5 + 10.0, took  # one sweep and the certificate checks past the budget (a loaded machine)


def test_simulator_callback_stops_on_any_false_value():
    sc = parse_scenario(DOORWAY, "doorway.yaml", ROOT / "scenarios")
    for stop in (False, np.False_, 0, 0.0, ""):
        calls = []

        def cb(state, stop=stop, calls=calls):
            calls.append(state.time)
            return None if len(calls) < 4 else stop  # None: go on (a callback without a return value)

        hs.Simulator(sc.scene("none")).run(cb)
        assert len(calls) == 4, (stop, len(calls))
