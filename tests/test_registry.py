"""The extension points by name: the Python views of the C++ registries (no Python list
repeats a C++ table) and the Python registries, proven by toy plug-ins registered here."""
import math

import pytest

import hyperspring as hs
from hyperspring import _core, plotting, registry
from hyperspring.correction import CORRECTION_METHODS
from hyperspring.evaluation import harness
from hyperspring.evaluation.families import FamilyError, ParamSpec, parse_family
from hyperspring.evaluation.generators import SCENE_FAMILIES, SceneKind, _base_raw, _scene
from hyperspring.scenario import METHODS, load_scenario
from hyperspring.tuning.study import COEFF_SECTIONS


def test_the_cpp_registries_are_listed_with_their_parameters():
    models = _core.registered("obstacle_model")
    assert [e["name"] for e in models] == list(hs.obstacle_model_names())
    base = next(e for e in models if e["name"] == "compression_spring")
    assert base["method"] == "baseline" and base["sections"] == ["baseline", "optimizer"] and base["builtin"]
    assert [e["name"] for e in _core.registered("robot_model")][:2] == ["omni", "differential_offset"]
    assert {e["name"] for e in _core.registered("localizer")} >= {"open_loop_drift", "map_correction"}
    for kind in registry.CPP_KINDS:
        for e in _core.registered(kind):
            assert e["doc"] and isinstance(e["parameters"], list)
    with pytest.raises(ValueError, match="kind must be one of obstacle_model, robot_model, localizer, got 'planner'"):
        _core.registered("planner")


def test_every_python_method_list_comes_from_the_registry():
    methods = registry.methods()
    assert methods[:4] == ["hyperelliptic", "baseline", "none", "adaptive"]
    assert METHODS == tuple(methods)
    assert CORRECTION_METHODS == {m: registry.method_model(m) for m in methods}
    assert set(harness.METHODS) | set(harness.OPTIONAL_METHODS) == set(registry.evaluation_methods())
    assert harness.METHODS[:3] == ("none", "baseline", "hyperelliptic")   # the evaluation's row order, as before
    assert "adaptive" in harness.OPTIONAL_METHODS
    assert COEFF_SECTIONS == ("potential", "optimizer", "baseline", "adaptive")
    for m in registry.evaluation_methods():   # no method without a plot style
        assert plotting.method_style(m)["label"]
    with pytest.raises(ValueError, match="method: expected one of hyperelliptic, baseline, none, adaptive"):
        registry.method_model("potential")


def test_one_model_selector_by_enum_or_by_name():
    s = hs.OptimizerSettings(model_name="none")
    assert s.model == hs.ObstacleModel.none and s.model_name == "none"
    s.model = "compression_spring"
    assert s.model == hs.ObstacleModel.compression_spring and s.model_name == "compression_spring"
    s.model = hs.ObstacleModel.adaptive
    assert s.model_name == "adaptive"
    with pytest.raises(ValueError, match="model must be one of hyperelliptic, compression_spring, none, adaptive"):
        s.model = "potential"
    assert "model_name" not in repr(s) and "model=" in repr(s)
    scene = load_scenario(_paper()).scene("baseline")
    assert scene.method == hs.ObstacleModel.compression_spring and scene.optimizer.model_name == "compression_spring"
    loc = hs.LocalizationSettings()
    assert loc.model == hs.LocalizationModel.map_correction
    loc.model = "open_loop_drift"
    assert loc.model == hs.LocalizationModel.open_loop_drift
    with pytest.raises(ValueError, match="localization.model must be one of open_loop_drift, map_correction"):
        loc.model = "kalman"


def _paper():
    from pathlib import Path
    return str(Path(__file__).resolve().parents[1] / "scenarios" / "paper.yaml")


class ToyLane(SceneKind):
    """A toy scene family: a straight lane with one box beside the path, ``offset`` from it."""

    PARAMS = {"offset": ParamSpec({"uniform": [1.0, 1.5]}, 0.8, 3.0, what="box centre from the path [m]"),
              "length": ParamSpec(2.0, 1.0, 4.0, what="object length L [m]"),
              "width": ParamSpec(0.4, 0.2, 1.0, what="object width H [m]"),
              "support_fraction": ParamSpec(0.75, 0.3, 0.9, what="C / L")}

    @classmethod
    def build(cls, fam, index, params, rng, seed):
        raw = _base_raw(fam, index, seed, params, workspace={"lower": [-3.0, -3.0], "upper": [11.0, 3.0]},
                        start=[0.0, 0.0, 0.0], goal=[8.0, 0.0, 0.0],
                        obstacles={"boxes": [{"center": [4.0, params["offset"]], "size": [0.6, 0.6]}]},
                        path={"waypoints": [[0.0, 0.0], [8.0, 0.0]]})
        return _scene(fam, index, seed, params, raw)


@pytest.fixture
def toy_lane():
    SCENE_FAMILIES.register("toy_lane", ToyLane)
    yield
    SCENE_FAMILIES.unregister("toy_lane")


def test_a_toy_scene_family_is_selected_by_name_from_a_family_file(toy_lane):
    doc = {"format": "hyperspring-family/1", "name": "toys", "kind": "toy_lane", "seed": 3,
           "scenario": {"method": "hyperelliptic"}}
    fam = parse_family(doc, source="toys.yaml")
    gs = fam.scene(0, 3)
    assert 1.0 <= gs.params["offset"] <= 1.5
    sc = gs.scenario()
    assert sc.obstacles.boxes[0]["center"][1] == pytest.approx(gs.params["offset"])
    assert sc.method == "hyperelliptic"
    rows = harness.evaluate_scene(fam, 0, ["none", "hyperelliptic"], "optimize", 3, witness=False)
    assert [r["method"] for r in rows] == ["none", "hyperelliptic"]
    assert all(r["error"] == "" and isinstance(r["success"], bool) for r in rows)
    with pytest.raises(ValueError, match="scene family kind 'toy_lane' is already registered"):
        SCENE_FAMILIES.register("toy_lane", ToyLane)


def test_an_unregistered_kind_is_named_in_the_error():
    doc = {"format": "hyperspring-family/1", "name": "toys", "kind": "toy_lane"}
    with pytest.raises(FamilyError, match="kind: expected one of doorway, corridor_turn"):
        parse_family(doc, source="toys.yaml")


def test_a_toy_evaluation_method_is_selected_by_name(toy_lane):
    calls = []

    def stiff(scene):
        calls.append(scene.optimizer.k)
        scene.optimizer.k = 2.0 * scene.optimizer.k

    registry.EVALUATION_METHODS.register(
        "stiff_hyperelliptic", registry.EvaluationMethod("hyperelliptic", stiff, default=False, doc="k doubled"))
    try:
        fam = parse_family({"format": "hyperspring-family/1", "name": "toys", "kind": "toy_lane", "seed": 1},
                           source="toys.yaml")
        rows = harness.evaluate_scene(fam, 0, ["stiff_hyperelliptic"], "optimize", 1, witness=False)
        assert rows[0]["method"] == "stiff_hyperelliptic" and rows[0]["error"] == ""
        assert len(calls) == 1 and math.isfinite(calls[0])
        rows = harness.evaluate_scene(fam, 0, ["stiff_hyperelliptic"], "closed_loop", 1, witness=False)
        assert rows[0]["error"] == "" and len(calls) == 2
        assert plotting.method_style("stiff_hyperelliptic")["label"] == "stiff_hyperelliptic (k doubled)"
        assert "stiff_hyperelliptic" not in registry.default_evaluation_methods()
    finally:
        registry.EVALUATION_METHODS.unregister("stiff_hyperelliptic")
    with pytest.raises(FamilyError, match="--methods: expected names from .*got 'stiff_hyperelliptic'"):
        harness.evaluate(fam, methods=["stiff_hyperelliptic"], n=1, out="unused")
