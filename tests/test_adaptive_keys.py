"""The ``adaptive:`` section (AdaptiveSettings) in scenario files and profiles, from Python.

The C++ loader reads it (docs/scenarios.md, "method"); these tests check what the Python wrapper
shows and builds from it (``Scenario.adaptive``, ``optimizer_settings``, ``scene``), the errors it
raises (unknown key, wrong type, out of range, each naming ``method.adaptive.<key>``), and that a
profile's ``coefficients.adaptive`` round-trips into a scenario and a correction.
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import yaml

import hyperspring as hs
from hyperspring.profile import apply_profile, parse_profile, profile_dict, write_profile
from hyperspring.scenario import ScenarioError, load_scenario

ROOT = Path(__file__).resolve().parents[1]
SECTION = {"max_attempts": 5, "time_budget": 1.5, "B_max": 0.1, "lattice": False, "bending_k": 0.5,
           "iterations_max": 150, "proximity_weighting": False}


def _doorway(tmp_path, method, name="s.yaml"):
    doc = yaml.safe_load((ROOT / "scenarios" / "doorway.yaml").read_text())
    doc["method"] = method
    p = tmp_path / name
    p.write_text(yaml.safe_dump(doc, sort_keys=False))
    return p


def _profile(coefficients, method="adaptive"):
    return profile_dict(method=method, coefficients=coefficients,
                        tuned_on={"family": "doorway", "mode": "optimize", "seed": 1, "train": {"first": 0, "count": 4},
                                  "test": {"first": 1000000, "count": 2}},
                        success={"train": {"n": 4, "successes": 2, "rate": 0.5, "ci95": [0.15, 0.85]},
                                 "test": {"n": 2, "successes": 1, "rate": 0.5, "ci95": [0.09, 0.91]}})


def test_scenario_section_reaches_settings_and_scene(tmp_path):
    sc = load_scenario(_doorway(tmp_path, {"default": "adaptive", "adaptive": SECTION}))
    assert sc.method == "adaptive"
    for k, v in SECTION.items():
        assert sc.adaptive[k] == v and type(sc.adaptive[k]) is type(v), k
    assert "robot_radius" not in sc.adaptive
    assert sc.adaptive["B_min"] == hs.AdaptiveSettings().B_min          # not given: the C++ default
    s = sc.optimizer_settings()
    assert s.model == "adaptive"
    assert (s.adaptive.max_attempts, s.adaptive.B_max, s.adaptive.lattice) == (5, 0.1, False)
    assert s.adaptive.robot_radius == sc.robots["radius"]
    scene = sc.with_overrides(quick=True).scene()
    assert scene.optimizer.adaptive.iterations_max == 150 and scene.optimizer.adaptive.bending_k == 0.5
    assert scene.optimizer.adaptive.robot_radius == sc.robots["radius"]


@pytest.mark.parametrize("section, message", [
    ({"B_maxx": 0.1}, "s.yaml: method.adaptive.B_maxx: unknown key (did you mean 'B_max'?); allowed keys: "),
    ({"robot_radius": 0.3}, "s.yaml: method.adaptive.robot_radius: unknown key"),
    ({"max_attempts": 2.5}, "s.yaml: method.adaptive.max_attempts: expected an integer, got 2.5"),
    ({"lattice": "yes"}, "s.yaml: method.adaptive.lattice: expected true or false, got 'yes'"),
    ({"time_budget": -1}, "s.yaml: method.adaptive.time_budget must be finite and > 0, got -1"),
    ({"proximity_power": 9}, "s.yaml: method.adaptive.proximity_power must be in [0, 8], got 9"),
    ({"lattice_step": 0.001}, "s.yaml: method.adaptive.lattice_offset / method.adaptive.lattice_step gives 1201"),
])
def test_scenario_section_errors_name_the_key(tmp_path, section, message):
    with pytest.raises(ScenarioError, match="^" + re.escape(message)):
        load_scenario(_doorway(tmp_path, {"default": "adaptive", "adaptive": section}))


def test_profile_section_round_trips_into_a_scenario_and_a_correction(tmp_path):
    tuned = {"B_max": 0.11, "intrusion_scale": 0.2, "iterations_max": 80, "proximity_power": 1.5, "bending_k": 0.6,
             "shift_step": 0.3}
    p = write_profile(_profile({"adaptive": tuned}), tmp_path / "p.yaml")
    assert p.coefficients == {"adaptive": tuned}
    assert p.method_section() == {"adaptive": tuned}
    base = load_scenario(_doorway(tmp_path, {"default": "hyperelliptic", "adaptive": {"lattice": False}}))
    sc = apply_profile(base, p)
    assert sc.method == "adaptive" and sc.profile_file == p.file
    assert {k: sc.adaptive[k] for k in tuned} == tuned
    assert sc.adaptive["lattice"] is False                               # the scenario's own key stays
    named = load_scenario(_doorway(tmp_path, {"profile": "p.yaml", "adaptive": {"lattice": False}}, "n.yaml"))
    assert named.adaptive == sc.adaptive                                 # method.profile: the same settings
    s = sc.optimizer_settings()
    assert (s.adaptive.B_max, s.adaptive.iterations_max) == (0.11, 80)
    pre = sc.preplanned()
    pts = hs.scenario.obstacle_boundary_points(sc.obstacles, sc.workspace)
    res = hs.correct_path(sc.potential_object(), pre.P, pre.theta, pts, method="adaptive", settings=s)
    assert res.object_poses.shape == pre.object_poses.shape and np.isfinite(res.object_poses).all()
    assert len(res.attempts) >= 1
    with pytest.raises(ScenarioError, match=re.escape("n2.yaml: method.adaptive.B_max: is also set by the profile "
                                                      "p.yaml; give it in one place")):
        load_scenario(_doorway(tmp_path, {"profile": "p.yaml", "adaptive": {"B_max": 0.2}}, "n2.yaml"))


@pytest.mark.parametrize("coefficients, method, message", [
    ({"adaptive": {"B_max": 0.1}}, "hyperelliptic", "p.yaml: coefficients.adaptive: is not a coefficient of method "
                                                    "hyperelliptic"),
    ({"adaptive": {"bend": True}}, "adaptive", "p.yaml: coefficients.adaptive.bend: unknown key (did you mean "
                                               "'bending'?)"),
    ({"adaptive": {"bending_k": 11}}, "adaptive", "p.yaml: coefficients.adaptive.bending_k must be in [0, 10], got 11"),
    ({"adaptive": {"iterations_max": "many"}}, "adaptive", "p.yaml: coefficients.adaptive.iterations_max: expected an "
                                                           "integer, got 'many'"),
])
def test_profile_section_errors_name_the_key(coefficients, method, message):
    with pytest.raises(ScenarioError, match="^" + re.escape(message)):
        parse_profile(_profile(coefficients, method), "p.yaml")


def test_every_adaptive_setting_has_a_scenario_key(tmp_path):
    """Every declared AdaptiveSettings field that is a key of `adaptive:` is read from a file."""
    s = hs.AdaptiveSettings()
    fields = [f["name"] for f in hs._core.fields(hs.AdaptiveSettings) if not f["key"]]
    assert "lattice" in fields and "uncertified_stop_distance" in fields and "robot_radius" not in fields
    assert set(re.findall(r"(\w+)=", repr(s))) == {f["name"] for f in hs._core.fields(hs.AdaptiveSettings)}
    section = {f: getattr(s, f) for f in fields}
    sc = load_scenario(_doorway(tmp_path, {"default": "adaptive", "adaptive": section}))
    got = sc.optimizer_settings("adaptive").adaptive
    for f, v in section.items():
        assert getattr(got, f) == v, f


def test_adaptive_profiles_become_candidates_tried_after_the_lattice(tmp_path):
    prof = ROOT / "scenarios" / "profiles" / "doorway-hyperelliptic.yaml"
    sc = load_scenario(_doorway(tmp_path, {"default": "adaptive", "adaptive": {"profiles": [str(prof)]}}))
    assert sc.adaptive_profiles == ["doorway-hyperelliptic"] and "candidates" not in sc.adaptive
    c = sc.optimizer_settings().adaptive.candidates
    coeff = yaml.safe_load(prof.read_text())["coefficients"]
    assert len(c) == 1 and c[0].name == "doorway-hyperelliptic"
    assert (c[0].n, c[0].B, c[0].d_max, c[0].d_min) == tuple(coeff["potential"][k] for k in ("n", "B", "d_max", "d_min"))
    assert (c[0].k, c[0].iterations) == (coeff["optimizer"]["k"], coeff["optimizer"]["iterations"])
    # From Python directly: a weak rule, a strong candidate; the candidate's attempt certifies.
    P = np.column_stack([np.linspace(-0.75, 7.25, 30), np.zeros(30)])
    xs = np.arange(3.5, 4.3 + 1e-9, 0.02)
    pts = np.vstack([np.column_stack([xs, np.full_like(xs, 0.1)]), np.column_stack([xs, np.full_like(xs, 0.9)])])
    pot = hs.HyperellipticPotential(2.0, 0.4, robot_distance=1.5, B=0.001)
    s = hs.OptimizerSettings(adaptive=hs.AdaptiveSettings(time_budget=10.0, adapt_coefficients=False, B_min=0.001,
                                                          B_max=0.001, lattice=False))
    s.adaptive.candidates = [hs.method.AdaptiveCandidate(name="strong", B=0.08, iterations=120)]
    r = hs.correct_path(pot, P, np.zeros(30), pts, method="adaptive", settings=s)
    assert [a.kind for a in r.attempts][:4] == ["unchanged", "rule", "escalated", "profile"]
    assert r.attempts[3].profile == "strong" and r.certified_attempt == 3
    with pytest.raises(ScenarioError, match=r"method\.adaptive\.profiles\[0\]: .* is a baseline profile"):
        load_scenario(_doorway(tmp_path, {"default": "adaptive", "adaptive": {
            "profiles": [str(ROOT / "scenarios" / "profiles" / "doorway-baseline.yaml")]}}))
    with pytest.raises(ValueError, match=r"adaptive\.candidates\[0\] \(bad\)\.iterations must be in \[1, 100000\]"):
        hs.OptimizerSettings(adaptive=hs.AdaptiveSettings(candidates=[hs.method.AdaptiveCandidate(name="bad", iterations=0)]))
