"""Field declarations: fields(cls) lists every declared field with its unit, range and default;
the properties, keyword constructors and reprs come from the same list; a saved run restores
every field SimulationResult declares (so a field added in C++ and not saved fails here)."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import hyperspring as hs
from hyperspring import _core, runs, saved
from hyperspring.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SETTINGS = [_core.Workspace, _core.ObjectSpec, _core.DifferentialDriveSpec, _core.RobotSpec, _core.LaserSettings,
            _core.LocalizationSettings, _core.ControllerSettings, _core.SimulationSettings, _core.PotentialParams,
            _core.OptimizerSettings, _core.AdaptiveSettings, _core.AdaptiveCandidate, _core.FaultSpec,
            _core.SafetySettings, _core.Se2System, _core.Se2PlannerSettings, _core.CertificateSettings,
            _core.PlannerSettings]


@pytest.mark.parametrize("cls", SETTINGS)
def test_fields_list_every_property_with_its_default(cls):
    rows = _core.fields(cls)
    names = [r["name"] for r in rows]
    properties = [n for n, v in vars(cls).items() if isinstance(v, property)]
    assert sorted(names) == sorted(properties), "every property is a declared field and back"
    default = cls()
    for r in rows:
        assert set(r) >= {"name", "type", "unit", "range", "lo", "hi", "rule", "default", "doc", "key"}
        assert r["doc"], f"{cls.__name__}.{r['name']} has no doc"
        value = getattr(default, r["name"])
        if isinstance(value, np.ndarray):
            np.testing.assert_array_equal(r["default"], value)
        elif not type(value).__module__.endswith("_core") or hasattr(type(value), "__members__"):
            assert r["default"] == value
        assert r["lo"] <= r["hi"]
    assert repr(default).startswith(cls.__name__ + "(" + names[0] + "=")
    assert all(f"{n}=" in repr(default) for n in names)


def test_units_ranges_and_choices_are_listed():
    rows = {r["name"]: r for r in _core.fields(_core.ControllerSettings)}
    assert rows["control_rate"]["unit"] == "Hz" and rows["control_rate"]["range"] == "> 0"
    assert rows["control_rate"]["lo"] == 0.0 and math.isinf(rows["control_rate"]["hi"])
    assert rows["replan_rate"]["rule"] == "<= control_rate"
    assert rows["formation"]["type"] == "FormationControl"
    assert rows["formation"]["choices"] == ["automatic", "independent", "relative"]
    laser = {r["name"]: r for r in _core.fields(_core.LaserSettings)}
    assert laser["dropout_probability"]["range"] == "in [0, 1)"
    assert laser["beams"]["type"] == "int" and laser["beams"]["lo"] == 1
    robot = {r["name"]: r for r in _core.fields(_core.RobotSpec)}
    assert robot["drive"]["choices"] == ["omni", "differential_offset"]
    assert robot["differential"]["type"] == "DifferentialDriveSpec"
    assert {r["name"]: r["key"] for r in _core.fields(_core.ObjectSpec)}["s1"] == "supports.s1"
    assert "range: > 0" not in _core.ControllerSettings.kp.__doc__ and "[1/s], > 0" in _core.ControllerSettings.kp.__doc__


def test_keyword_constructor_sets_declared_fields_and_rejects_others():
    c = _core.ControllerSettings(kp=3.5, formation=_core.FormationControl.relative)
    assert c.kp == 3.5 and c.formation == _core.FormationControl.relative
    with pytest.raises(TypeError, match="ControllerSettings\\(\\) got an unexpected keyword argument 'kpp'"):
        _core.ControllerSettings(kpp=1.0)
    w = _core.Workspace(lower=[-2, -3])
    np.testing.assert_array_equal(w.lower, [-2.0, -3.0])
    with pytest.raises(ValueError, match="lower must be \\(x, y\\)"):
        _core.Workspace(lower=[1, 2, 3])


def test_fields_of_an_undeclared_class_is_a_type_error():
    with pytest.raises(TypeError, match="Simulator declares no fields"):
        _core.fields(_core.Simulator)
    assert _core.SimulationResult in _core.declared_classes()


def _assert_same(a, b, type_name, where):
    """Every declared field of b (loaded) equals a's (the core result), recursively."""
    for f in _core.fields(getattr(_core, type_name)):
        name, t = f["name"], f["type"]
        x, y, k = getattr(a, name), getattr(b, name), saved.kind(t)
        if k in ("rows", "vector"):
            np.testing.assert_array_equal(np.asarray(y), np.asarray(x), err_msg=f"{where}.{name}")
        elif k == "list":
            assert len(y) == len(x), f"{where}.{name}"
            for i, (xi, yi) in enumerate(zip(x, y)):
                _assert_same(xi, yi, t[5:-1], f"{where}.{name}[{i}]")
        elif k == "record":
            _assert_same(x, y, t, f"{where}.{name}")
        else:
            assert y == x or (isinstance(x, float) and math.isnan(x) and math.isnan(y)), f"{where}.{name}: {y!r} != {x!r}"


@pytest.mark.skipif(not hasattr(hs, "Simulator"), reason="no closed-loop simulator in this build")
def test_save_load_restores_every_declared_result_field(tmp_path):
    sc = load_scenario(ROOT / "scenarios" / "doorway.yaml")
    scene = sc.scene("hyperelliptic")
    scene.localization.drift_xy = 0.01  # localisation series and counters are non-trivial
    fault = _core.FaultSpec()  # a safety log entry
    fault.kind = _core.FaultKind.laser_blackout
    fault.start, fault.duration = 1.0, 0.5
    scene.faults = [fault]
    scene.simulation.timeout = 4.0
    core = hs.Simulator(scene).run()
    assert len(core.safety_log) > 0 and len(core.events) > 0 and len(core.replans_log) > 0
    assert core.localization_error.shape[1] == 2
    loaded = runs.load_result(runs.save_result(tmp_path / "r.npz", runs.from_simulation(core, sc, "hyperelliptic")))
    _assert_same(core, loaded, "SimulationResult", "result")
    declared = {f["name"] for f in _core.fields(_core.SimulationResult)}
    bound = {n for n, v in vars(_core.SimulationResult).items() if isinstance(v, property)}
    assert bound - declared == {"replan_paths", "replan_times", "replan_wall_times"}, "every bound field is declared"


def test_optimizer_result_round_trips_every_declared_field(tmp_path):
    pot = hs.HyperellipticPotential(2.0, 0.5, robot_distance=1.5)
    P = np.array([[0.0, 0.0], [1.0, 0.1], [2.0, 0.0], [3.0, 0.0]])
    settings = hs.OptimizerSettings(model="adaptive")
    settings.adaptive.robot_radius = 0.2
    res = hs.SpringPathOptimizer(pot, settings).optimize(P, np.zeros(4), np.array([[1.5, 0.4], [2.5, -0.3]]))
    assert len(res.attempts) > 0
    loaded = saved.load_record(saved.save_record(tmp_path / "opt.npz", res, "OptimizerResult"), "OptimizerResult")
    _assert_same(res, loaded, "OptimizerResult", "optimizer")
    declared = {f["name"] for f in _core.fields(_core.OptimizerResult)}
    assert declared == {n for n, v in vars(_core.OptimizerResult).items() if isinstance(v, property)}
    with pytest.raises(ValueError, match="not a saved SimulationResult"):
        saved.load_record(tmp_path / "opt.npz", "SimulationResult")


@pytest.mark.skipif(not hasattr(hs, "Simulator"), reason="no closed-loop simulator in this build")
def test_a_file_without_newer_fields_loads_them_as_declared_defaults(tmp_path):
    """A result written before some fields were saved (no localisation series, safety log, event values)."""
    sc = load_scenario(ROOT / "scenarios" / "doorway.yaml")
    scene = sc.scene("none")
    scene.simulation.timeout = 2.0
    core = hs.Simulator(scene).run()
    path = runs.save_result(tmp_path / "new.npz", runs.from_simulation(core, sc, "none"))
    with np.load(path, allow_pickle=False) as z:
        data = {k: z[k] for k in z.files if not k.startswith(("series_localization", "safety_", "event_value"))}
    summary = json.loads(str(data["summary_json"]))
    del summary["aborted"], summary["localization_model"]
    data["summary_json"] = np.array(json.dumps(summary))
    np.savez(tmp_path / "old.npz", **data)
    old = runs.load_result(tmp_path / "old.npz")
    assert old.localization_error.shape == (0, 2) and old.safety_log == [] and old.aborted is False
    assert old.localization_model == "" and old.replans == core.replans
    assert len(old.events) == len(core.events) > 0 and all(e.value == 0.0 for e in old.events)
