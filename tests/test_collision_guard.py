"""The collision guard: with correction latency, the path the robots follow is checked against every new
scan at once, and the robots stop short of where it is not clear (docs/simulator.md, "Collision guard")."""
from pathlib import Path

import numpy as np
import pytest

import hyperspring as hs
from hyperspring import _core
from hyperspring.evaluation.families import load_family
from hyperspring.evaluation.sensing import apply_latency_coefficients, apply_sensing
from hyperspring.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]


def _slow_doorway(method: str, latency_base: float = 20.0):
    """The doorway scene (prior map's door 0.4 m low: the preplanned path meets the lower jamb) with every
    correction charged `latency_base` seconds, so the first one applies long after the robots reach the wall."""
    scene = load_scenario(ROOT / "scenarios" / "doorway.yaml").with_overrides(quick=True).scene(method)
    c = scene.controller
    c.latency = _core.LatencyModel.modelled
    c.latency_base = latency_base
    c.latency_per_work = 0.0
    c.latency_global_base = 0.0
    c.latency_per_planner_iteration = 0.0
    scene.controller = c
    sim = scene.simulation
    sim.timeout = 18.0
    scene.simulation = sim
    return scene


def test_without_a_guard_the_slow_correction_lets_the_robots_drive_into_the_jamb():
    # The setting is dangerous: hyperelliptic (the paper's method, no guard) hits the wall while it waits.
    res = hs.Simulator(_slow_doorway("hyperelliptic")).run()
    assert res.collided
    assert not any(e.kind == _core.EventKind.guard_stop for e in res.events)


@pytest.mark.parametrize("method", ["adaptive", "se2_replan"])
def test_the_guard_stops_the_robots_before_the_wall_the_first_scan_shows(method):
    res = hs.Simulator(_slow_doorway(method)).run()
    assert not res.collided
    stops = [e for e in res.events if e.kind == _core.EventKind.guard_stop]
    assert stops and stops[0].time == 0.0
    # They stood short of the wall (x = 2.9 m) all the while: the object's far end stayed before it.
    x = np.asarray(res.object_true)[:, 0]
    assert x.max() + 1.0 < 2.9
    assert res.min_clearance > 0.0
    # The corrections due meanwhile only scanned and guarded: one correction record, still under way.
    assert len(res.replans_log) == 1


@pytest.mark.parametrize("method,index", [("adaptive", 2), ("adaptive", 14), ("se2_replan", 2)])
def test_clutter_aisle_scenes_that_collided_under_latency_no_longer_do(method, index):
    # Development seed 101, realistic sensing: these runs hit a box while a correction that had found the
    # followed path unclear was still being computed.
    fam = load_family(ROOT / "scenarios" / "families" / "clutter_aisle.yaml")
    gs = fam.scene(index, 101)
    apply_sensing(gs.raw, "realistic")
    scene = gs.scenario().scene(method)
    apply_latency_coefficients(scene, method)
    res = hs.Simulator(scene).run()
    assert not res.collided
    assert any(e.kind == _core.EventKind.guard_stop for e in res.events)
    assert res.outcome in ("reached", "blocked", "failed") and (res.outcome == "reached" or res.outcome_reason)


def _corridor_turn_16(margin=None):
    fam = load_family(ROOT / "scenarios" / "families" / "corridor_turn.yaml")
    gs = fam.scene(16, 101)
    if margin is not None:
        gs.raw.setdefault("method", {}).setdefault("adaptive", {})["clearance_margin"] = margin
    apply_sensing(gs.raw, "realistic")
    scene = gs.scenario().scene("adaptive")
    apply_latency_coefficients(scene, "adaptive")
    return scene


def test_realistic_sensing_certifies_adaptive_with_a_margin_that_covers_tracking_error():
    # corridor_turn, development seed 101, scene 16: every correction certified (> 0.02 m on the scan), yet the
    # object's far end swung 5 cm off the certified path in the turn and touched a cabinet. With the realistic
    # setting's 0.04 m margin the same scene is reached without contact; a family file's own margin is kept.
    assert _corridor_turn_16().optimizer.adaptive.clearance_margin == pytest.approx(0.04)
    tight = hs.Simulator(_corridor_turn_16(margin=0.02)).run()
    assert tight.collided and all(not r.uncertified for r in tight.replans_log)
    res = hs.Simulator(_corridor_turn_16()).run()
    assert not res.collided and res.outcome == "reached"
    ideal: dict = {}
    apply_sensing(ideal, "ideal")
    assert "method" not in ideal
