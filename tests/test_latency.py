"""Correction latency in the closed loop (controller.latency) and the evaluation's sensing settings."""
import json
from pathlib import Path

import numpy as np
import pytest

import hyperspring as hs
from hyperspring import _core
from hyperspring.evaluation import harness
from hyperspring.evaluation.sensing import (GLOBAL_COEFFICIENTS, LATENCY_COEFFICIENTS, apply_latency_coefficients,
                                            apply_sensing, optimize_points)
from hyperspring.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]


def _doorway_scene(latency: str, **coefficients):
    sc = load_scenario(ROOT / "scenarios" / "doorway.yaml").with_overrides(quick=True)
    scene = sc.scene("hyperelliptic")
    c = scene.controller
    c.latency = getattr(_core.LatencyModel, latency)
    for k, v in coefficients.items():
        setattr(c, k, v)
    scene.controller = c
    return scene


def test_charged_latency_switches_later_by_the_cost_and_the_robots_move_meanwhile():
    # 0.3 s per replan: the path corrected at t applies at the first control step at or after t + 0.3 s.
    scene = _doorway_scene("modelled", latency_base=0.3, latency_per_work=0.0, latency_per_attempt=0.0)
    res = hs.Simulator(scene).run()
    free = hs.Simulator(_doorway_scene("none")).run()
    dt = 1.0 / scene.controller.control_rate
    recs = res.replans_log
    assert len(recs) >= 3
    for r in recs[:-1]:
        assert r.cost == pytest.approx(0.3)
        assert r.time + r.cost - 1e-9 <= r.applied_time < r.time + r.cost + dt + 1e-9
    assert all(r.cost == 0.0 and r.applied_time == r.time for r in free.replans_log)
    # While the second correction was computed the robots kept moving on the previous path.
    r = recs[1]
    t = np.asarray(res.t)
    i0, i1 = int(np.searchsorted(t, r.time - 1e-9)), int(np.searchsorted(t, r.applied_time - 1e-9))
    moved = np.linalg.norm(np.asarray(res.robot1_true)[i1, :2] - np.asarray(res.robot1_true)[i0, :2])
    assert moved > 0.05
    # The reference the robots track jumps to the new path only at applied_time: before it, it is still the
    # previous correction's (so the runs differ from latency none).
    assert res.hash() != free.hash()


def test_modelled_cost_is_deterministic_for_a_seed():
    a = hs.Simulator(_doorway_scene("modelled")).run()
    b = hs.Simulator(_doorway_scene("modelled")).run()
    assert [r.cost for r in a.replans_log] == [r.cost for r in b.replans_log]
    assert [r.applied_time for r in a.replans_log] == [r.applied_time for r in b.replans_log]
    assert a.hash() == b.hash()
    c = _doorway_scene("modelled").controller
    r = a.replans_log[0]
    assert r.cost == pytest.approx(c.latency_base + c.latency_per_work * r.work + c.latency_per_attempt * r.attempts)
    assert r.work > 0


def test_latency_none_is_the_default_and_a_bad_coefficient_is_named():
    assert _core.ControllerSettings().latency == _core.LatencyModel.none
    scene = _doorway_scene("modelled", latency_base=-1.0)
    with pytest.raises(ValueError, match="latency_base"):
        hs.Simulator(scene)


def test_calibrated_coefficients_are_the_committed_fit():
    fit = json.loads((ROOT / "benchmarks" / "results" / "correction_cost.json").read_text())["fit"]
    for method in ("hyperelliptic", "baseline", "adaptive", "se2_replan"):
        assert LATENCY_COEFFICIENTS[method] == fit[method], method
    assert GLOBAL_COEFFICIENTS == {k: fit["global"][k] for k in GLOBAL_COEFFICIENTS}
    scene = _doorway_scene("modelled")
    apply_latency_coefficients(scene, "adaptive")
    assert scene.controller.latency_per_attempt == fit["adaptive"]["latency_per_attempt"]


def test_realistic_overlay_fills_only_what_the_scene_does_not_set():
    raw = {"localization": {"drift_xy": 0.0}, "sensor": {"laser": {"beams": 90}}}
    apply_sensing(raw, "realistic")
    assert raw["localization"] == {"drift_xy": 0.0, "drift_theta": 0.015}
    assert raw["sensor"]["laser"] == {"beams": 90, "noise_std": 0.02}
    assert raw["controller"] == {"latency": "modelled"}
    ideal: dict = {}
    apply_sensing(ideal, "ideal")
    assert ideal == {}
    assert (optimize_points("realistic"), optimize_points("ideal")) == ("scans", "truth")
    with pytest.raises(ValueError, match="sensing"):
        apply_sensing({}, "perfect")


def test_ideal_and_realistic_give_different_chunk_settings(tmp_path):
    config = {"family": "f", "family_file_raw": {"name": "f"}, "methods": ["none"], "seed": 1, "mode": "optimize"}
    real = harness.chunk_settings(dict(config, sensing="realistic"))
    ideal = harness.chunk_settings(dict(config, sensing="ideal"))
    assert real["sensing"] == "realistic" and ideal["sensing"] == "ideal"
    rows = [{"family": "f", "mode": "optimize", "scene": 0, "method": "none", "seed": 1, "success": True}]
    harness._write_chunk(tmp_path, [0], rows, ideal)
    with pytest.raises(ValueError, match="other settings: sensing 'ideal'"):
        harness._done_scenes(tmp_path, real)


def test_a_replan_that_keeps_the_path_leaves_the_robots_where_they_are():
    # se2_replan replans only when the way is blocked; its other replans keep the tracked path, and with
    # latency charged that must not pull the carrot back to the path's start (the run still reaches).
    sc = load_scenario(ROOT / "scenarios" / "doorway.yaml").with_overrides(quick=True)
    runs = {}
    for latency in ("modelled", "none"):
        scene = sc.scene("se2_replan")
        c = scene.controller
        c.latency = getattr(_core.LatencyModel, latency)
        scene.controller = c
        runs[latency] = hs.Simulator(scene).run()
    assert runs["none"].outcome == "reached"
    assert runs["modelled"].outcome == "reached"
    assert runs["modelled"].time < runs["none"].time + 5.0
