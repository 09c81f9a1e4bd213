"""Movers from Python (docs/movers.md): the bindings, the mover families, the saved result
fields and the GIF. The C++ side (motion models, monitoring, attribution) is
cpp_tests/sim/test_movers.cpp."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import hyperspring as hs
from hyperspring.evaluation import load_family
from hyperspring.evaluation.harness import evaluate_scene
from hyperspring.scenario import ScenarioError, parse_scenario

ROOT = Path(__file__).resolve().parents[1]
FAMILIES = ("aisle_people", "doorway_crossing", "warehouse_traffic")

RAW = {"format": "hyperspring-scenario/1", "name": "movers", "seed": 3,
       "workspace": {"lower": [-2, -3], "upper": [8, 3]},
       "obstacles": {"movers": [{"kind": "person", "model": "social_force", "start": [4, -2.5],
                                 "waypoints": [[4, 2.5]], "speed": 1.0}]},
       "start": [0, 0, 0], "goal": [5, 0, 0], "sensor": {"laser": {"beams": 360, "angle_increment": "1deg"}}}


def test_motion_models_are_registered_by_name():
    names = [e["name"] for e in hs.io.registered("motion_model")]
    assert names == ["waypoints", "constant_velocity", "social_force"]
    assert "motion_model" in str(pytest.raises(ValueError, hs.io.registered, "motion_models").value)


def test_a_scenario_with_a_person_runs_and_reports_the_mover_fields():
    scene = parse_scenario(RAW).scene("none")
    assert len(scene.movers) == 1 and scene.movers[0].kind == hs.sim.MoverKind.person
    r = hs.Simulator(scene).run()
    T = len(r.t)
    assert np.asarray(r.movers).shape == (T, 3)
    assert np.isfinite(r.min_person_distance) and r.min_person_distance == r.min_mover_distance
    # The person walks across the path at x = 4 m: the formation gives way to it.
    assert r.gave_way >= 1
    assert r.mover_hits == 0
    assert r.reached_goal and r.time_to_goal <= r.time


def test_without_movers_the_fields_say_so():
    raw = dict(RAW, obstacles={})
    r = hs.Simulator(parse_scenario(raw).scene("none")).run()
    assert np.asarray(r.movers).shape == (0, 3)
    assert r.min_mover_distance == float("inf") and r.gave_way == 0 and r.protective_stops == 0


def test_a_bad_mover_is_named_by_its_key_path():
    bad = dict(RAW, obstacles={"movers": [{"kind": "robot", "start": [4, 0], "waypoints": [[4, 1]]}]})
    with pytest.raises(ScenarioError, match=r"obstacles\.movers\[0\]\.kind"):
        parse_scenario(bad)
    bad = dict(RAW, separation={"warning_distance": 0.1})
    with pytest.raises(ScenarioError, match="separation.warning_distance"):
        parse_scenario(bad)


@pytest.mark.parametrize("name", FAMILIES)
def test_mover_families_build_scenes_with_movers(name):
    fam = load_family(ROOT / "scenarios" / "families" / f"{name}.yaml")
    gs = fam.scene(2)
    scene = gs.scenario().scene("adaptive")
    assert len(scene.movers) >= 1
    assert len(scene.prior_map.boxes) == len(scene.obstacles.boxes)  # movers are not on the prior map


def test_a_family_row_carries_the_mover_metrics():
    fam = load_family(ROOT / "scenarios" / "families" / "doorway_crossing.yaml")
    (row,) = evaluate_scene(fam, 0, ["none"], "closed_loop", fam.seed, witness=False)
    assert row["error"] == ""
    for key in ("mover_hits", "mover_walk_ins", "min_person_distance", "time_stopped", "time_to_goal", "gave_way"):
        assert key in row
    assert row["min_person_distance"] < 10.0


def test_the_gif_shows_the_movers(tmp_path):
    pytest.importorskip("matplotlib")
    from hyperspring.plotting import animate_run

    sc = parse_scenario(RAW)
    r = hs.Simulator(sc.scene("none")).run()
    out = animate_run(tmp_path / "run.gif", sc, r, method="none", max_frames=5, size=200)
    assert out.stat().st_size > 0
