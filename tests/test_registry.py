"""The registries of the extension points as Python sees them: every Python list of methods,
models, localisers and planners comes from the C++ tables, and a scene family added from the
test tree is selected by name from a family string."""
from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml

import hyperspring as hs
from hyperspring import _core, correction, plotting, scenario
from hyperspring.evaluation import FamilyError, SceneKind, parse_family, register_kind, scene_kinds
from hyperspring.evaluation import harness
from hyperspring.evaluation.generators import GeneratedScene
from hyperspring.evaluation.params import ParamSpec
from hyperspring.tuning import spaces, study

ROOT = Path(__file__).resolve().parents[1]


def _names(kind):
    return [e["name"] for e in hs.io.registered(kind)]


def test_registered_lists_each_extension_point_with_docs():
    models = hs.io.registered("obstacle_model")
    assert [m["name"] for m in models] == list(hs.method.obstacle_model_names())
    assert all(m["doc"] and m["builtin"] for m in models)
    assert _names("robot_model")[0] == "omni" and "differential_offset" in _names("robot_model")
    assert set(_names("localizer")) == {"map_correction", "open_loop_drift", "ekf"}
    se2 = next(f for f in _core.fields(_core.Se2PlannerSettings) if f["name"] == "planner")
    assert _names("se2_planner") == se2["choices"]
    with pytest.raises(ValueError, match="kind must be one of obstacle_model"):
        hs.io.registered("teleporter")


def test_methods_name_their_model_and_sections_and_python_derives_its_lists():
    methods = hs.io.registered("method")
    by_name = {m["name"]: m for m in methods}
    assert by_name["baseline"]["model"] == "compression_spring"
    assert "baseline" in by_name["baseline"]["sections"]
    assert [m["name"] for m in methods if m["replans"]] == ["se2_replan"]
    assert scenario.METHODS == tuple(by_name)
    assert set(correction.CORRECTION_METHODS) == set(by_name) - {"se2_replan"}
    assert correction.CORRECTION_METHODS["baseline"] == "compression_spring"
    assert set(harness.METHODS + harness.OPTIONAL_METHODS) == set(by_name)
    assert harness.CLOSED_LOOP_ONLY == ("se2_replan",)
    assert set(plotting.METHOD_STYLE) == set(by_name)
    assert set(study.COEFF_SECTIONS) == {s for m in methods for s in m["sections"]}
    assert set(spaces.SEARCH_SPACES) <= set(by_name)
    norm = next(f for f in _core.fields(_core.PotentialParams) if f["name"] == "normalization")
    hyper = {p.name: p for p in spaces.SEARCH_SPACES["hyperelliptic"].params}
    assert list(hyper["normalization"].choices) == norm["choices"]


def test_every_method_builds_the_optimizer_settings_of_its_model():
    sc = scenario.load_scenario(ROOT / "scenarios" / "paper.yaml")
    for m in hs.io.registered("method"):
        assert sc.optimizer_settings(m["name"]).model == m["model"], m["name"]


def test_a_scenario_selects_an_obstacle_model_by_name_and_rejects_an_unknown_one():
    text = (ROOT / "scenarios" / "paper.yaml").read_text()
    assert "optimizer: {k: 3.0," in text
    sc = hs.io.parse_scenario_text(text.replace("default: hyperelliptic", "default: none"))
    assert sc.method == "none" and sc.scene.optimizer.model == "none"
    # The former key of the model's selector still loads: the method whose model it names.
    old = hs.io.parse_scenario_text(text.replace("optimizer: {k: 3.0,", "optimizer: {model_name: compression_spring, k: 3.0,"))
    assert old.method == "baseline" and old.scene.optimizer.model == "compression_spring"
    with pytest.raises(ValueError, match="model_name.*hyperelliptic, compression_spring"):
        hs.io.parse_scenario_text(text.replace("optimizer: {k: 3.0,", "optimizer: {model_name: nope, k: 3.0,"))


def test_a_scenario_rejects_an_unregistered_robot_model_listing_the_registered_ones():
    text = (ROOT / "scenarios" / "paper.yaml").read_text()
    with pytest.raises(ValueError, match="robots.drive.*omni, differential_offset"):
        hs.io.parse_scenario_text(text.replace("max_acceleration: 1.0}", "max_acceleration: 1.0, drive: tank}"))


class ToyBox(SceneKind):
    """A toy scene kind: the paper scene with one box at a sampled height on the diagonal."""

    PARAMS = {"box_shift": ParamSpec({"uniform": [-0.2, 0.2]}, -1.0, 1.0, what="the box's offset [m]")}

    @classmethod
    def build(cls, fam, index, params, rng, seed):
        raw = yaml.safe_load((ROOT / "scenarios" / "paper.yaml").read_text())
        raw.update(name=f"{fam.name}-{index}", seed=seed, prior_map={})
        raw["obstacles"] = {"boxes": [{"center": [3.0, 3.0 + params["box_shift"]], "size": [0.3, 0.3], "theta": 0.0}]}
        return GeneratedScene(family=fam.name, index=index, seed=seed, params=params, raw=fam.merged(raw),
                              source=f"{fam.source}#{index}", base_dir=ROOT / "scenarios")


@pytest.fixture(scope="module")
def toy_kind():
    if "toy_box" not in scene_kinds():
        register_kind("toy_box", ToyBox)
    return "toy_box"


def test_a_scene_kind_from_the_test_tree_is_selected_by_name_from_a_family_string(toy_kind):
    assert list(scene_kinds())[-1] == toy_kind and list(scene_kinds())[0] == "doorway"
    text = "format: hyperspring-family/1\nname: toys\nkind: toy_box\nseed: 3\n" \
           "parameters: {box_shift: {uniform: [0.1, 0.2]}}\n"
    fam = parse_family(yaml.safe_load(text), "toys.yaml", ROOT / "scenarios")
    gs = fam.scene(0)
    shift = gs.params["box_shift"]
    assert 0.1 <= shift <= 0.2
    sc = gs.scenario()
    assert sc.obstacles.boxes[0]["center"] == pytest.approx([3.0, 3.0 + shift])
    with pytest.raises(FamilyError, match="toy_box"):
        parse_family(yaml.safe_load(text.replace("kind: toy_box", "kind: toy_bx")), "toys.yaml")


def test_register_kind_rejects_a_taken_name_and_a_class_that_is_no_kind(toy_kind):
    with pytest.raises(ValueError, match="already registered"):
        register_kind(toy_kind, ToyBox)
    with pytest.raises(ValueError, match="scene kind class"):
        register_kind("not_a_kind", dict)
    assert "not_a_kind" not in scene_kinds()
    copy.deepcopy(scene_kinds())  # the listing is a copy: mutating it changes nothing
    scene_kinds().pop(toy_kind)
    assert toy_kind in scene_kinds()
