"""Simulator.command_supports: external control (the ROS 2 sim node's), no replanner, no tracker."""
from __future__ import annotations

import numpy as np
import pytest

import hyperspring as hs
from hyperspring.scenario import load_scenario
from hyperspring.shipped import resolve


def test_commanded_supports_move_at_the_given_velocity_and_nothing_replans():
    sc = load_scenario(resolve("doorway")).with_overrides(quick=True)
    sim = hs.Simulator(sc.scene())
    start = np.asarray(sim.state().robot1_true, dtype=float)
    sim.command_supports([0.2, 0.0], [0.2, 0.0])
    for _ in range(40):  # 2 s at 20 Hz
        sim.step()
    st = sim.state()
    moved = np.asarray(st.robot1_true, dtype=float)[:2] - start[:2]
    assert 0.3 < moved[0] < 0.41 and abs(moved[1]) < 0.02  # 0.4 m less the acceleration ramp
    assert st.replans == 0 and not st.finished
    sim.command_supports([0.0, 0.0], [0.0, 0.0])
    for _ in range(20):
        sim.step()
    still = np.asarray(sim.state().robot1_true, dtype=float)[:2]
    for _ in range(10):
        sim.step()
    assert np.allclose(np.asarray(sim.state().robot1_true, dtype=float)[:2], still, atol=1e-3)  # stopped
    with pytest.raises(ValueError, match="support velocity"):
        sim.command_supports([np.nan, 0.0], [0.0, 0.0])
    with pytest.raises(ValueError):
        sim.command_supports([0.0], [0.0, 0.0])

