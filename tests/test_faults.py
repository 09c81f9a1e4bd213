"""Fault injection from a scenario file (docs/reliability.md "Fault injection"): the
C++ loader reads `faults:` / `safety:`, the run ends safely and its result names the fault and
the reaction (safety_log, events, aborted). The per-fault behaviour is tested in
cpp_tests/sim/test_faults.cpp; this checks the file → Python path end to end."""
from __future__ import annotations

from pathlib import Path

import pytest

import hyperspring as hs

BASE = """format: hyperspring-scenario/1
name: fault test
workspace: {lower: [-3, -3], upper: [9, 3], walls: false}
obstacles: {}
start: [0, 0, 0]
goal: [3, 0, 0]
method: {default: none}
sensor: {laser: {beams: 360, angle_increment: 0.017453292519943295}}
simulation: {timeout: 30}
"""


def run(text: str, tmp_path: Path):
    p = tmp_path / "f.yaml"
    p.write_text(text)
    sc = hs.io.load_scenario_file(str(p))
    return hs.sim.simulate(sc.build_scene("none"))


def test_obstacle_appearing_is_stopped_for_and_reported(tmp_path):
    r = run(BASE + "faults:\n  - {kind: obstacle_appears, start: 2, distance: 0.5}\n", tmp_path)
    assert not r.dropped and not r.collided and r.min_clearance > 0
    assert r.reached_goal or r.aborted
    whats = [(e.what, e.fault) for e in r.safety_log]
    assert ("fault_start", "obstacle_appears") in whats
    assert any(w == "emergency_stop" and "sensed return" in f for w, f in whats)
    assert hs.sim.EventKind.emergency_stop in [e.kind for e in r.events]
    off = run(BASE + "safety: {mode: off}\nfaults:\n  - {kind: obstacle_appears, start: 2, distance: 0.5}\n", tmp_path)
    assert off.object_collided and not off.safety_log[1:]


def test_kidnapped_robot_aborts_with_the_object_held(tmp_path):
    r = run(BASE + "faults:\n  - {kind: localization_jump, robot: 1, start: 2, offset: [0.5, 0.3, 0]}\n", tmp_path)
    assert r.aborted and not r.dropped and not r.collided
    assert r.safety_log[-1].what == "aborted" and "localization jump" in r.safety_log[-1].fault
    assert r.events[-1].kind == hs.sim.EventKind.aborted


def test_no_faults_no_log(tmp_path):
    r = run(BASE, tmp_path)
    assert r.reached_goal and not r.aborted and list(r.safety_log) == []


def test_bad_fault_names_file_and_key(tmp_path):
    with pytest.raises(hs.ScenarioError, match=r"f.yaml: faults\[0\].duration: expected a positive number"):
        run(BASE + "faults:\n  - {kind: wheel_stall, start: 1, duration: -2}\n", tmp_path)
    with pytest.raises(hs.ScenarioError, match=r"f.yaml: faults\[0\].start must be <= simulation.timeout"):
        run(BASE + "faults:\n  - {kind: wheel_stall, start: 100}\n", tmp_path)


def test_scene_faults_from_python():
    s = hs.io.load_scenario_file(str(Path(__file__).resolve().parent.parent / "scenarios" / "paper.yaml")).build_scene("none")
    f = hs.sim.FaultSpec()
    f.kind = hs.sim.FaultKind.wheel_slowdown
    f.fraction = 1.5
    s.faults = [f]
    with pytest.raises(ValueError, match=r"faults\[0\].fraction must be in \[0, 1\)"):
        s.validate()
