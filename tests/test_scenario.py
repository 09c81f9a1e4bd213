"""Scenario files: every shipped file loads; bad files fail naming the file, the key path and what was expected."""
from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

import hyperspring as hs
from hyperspring.planning import rasterize
from hyperspring.scenario import ScenarioError, load_scenario, obstacle_boundary_points

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = sorted((ROOT / "scenarios").glob("*.yaml"))


def test_shipped_scenarios_exist():
    names = {p.stem for p in SCENARIOS}
    assert {"paper", "doorway", "corridor_turn", "slalom", "depot"} <= names


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_shipped_scenario_loads(path):
    sc = load_scenario(path)
    assert sc.name == path.stem
    assert set(sc.expected) == {"none", "baseline", "hyperelliptic"}
    pre = sc.preplanned()
    assert pre.object_poses.shape == (sc.path["points"], 3)
    np.testing.assert_allclose(pre.object_poses[0], sc.start, atol=1e-9)
    np.testing.assert_allclose(pre.object_poses[-1, :2], sc.goal[:2], atol=1e-9)
    # |P − Q| = C at every point (Eq. 8)
    np.testing.assert_allclose(np.linalg.norm(pre.Q - pre.P, axis=1), sc.robot_distance, atol=1e-12)


def test_packaged_paper_is_the_shipped_one():
    from hyperspring.cli import packaged_scenario

    assert packaged_scenario("paper").read_text() == (ROOT / "scenarios" / "paper.yaml").read_text()


def test_paper_matches_section_iv():
    sc = load_scenario(ROOT / "scenarios" / "paper.yaml")
    assert sc.workspace["upper"][0] - sc.workspace["lower"][0] == pytest.approx(9.0)
    assert sc.workspace["upper"][1] - sc.workspace["lower"][1] == pytest.approx(9.0)
    assert sc.start[:2] == (0.0, 0.0) and sc.goal[:2] == (6.0, 6.0)
    assert sc.laser["beams"] == 1000 and sc.laser["range_max"] == 4.0
    assert sc.laser["angle_increment"] == pytest.approx(math.radians(0.36))
    assert sc.path["points"] == 30 and sc.optimizer["iterations"] == 30
    p = sc.potential
    assert (p["n"], p["B"], p["d_max"], p["d_min"]) == (10, 0.020, 1.0, 1.25)
    assert sc.optimizer["k"] == 3.0


def test_degree_angles_and_prior_differences():
    sc = load_scenario(ROOT / "scenarios" / "paper.yaml")
    assert sc.start[2] == pytest.approx(math.pi / 4)
    moved = np.subtract(sc.prior_map.boxes[1]["center"], sc.obstacles.boxes[1]["center"])
    np.testing.assert_allclose(moved, [0.4950, -0.4950])
    assert sc.prior_map.boxes[0] == sc.obstacles.boxes[0]


# --------------------------------------------------------------------------- bad files
def _write(tmp_path, doc, name="bad.yaml"):
    p = tmp_path / name
    p.write_text(yaml.safe_dump(doc, sort_keys=False))
    return p


def _base():
    return yaml.safe_load((ROOT / "scenarios" / "paper.yaml").read_text())


def test_typo_key_is_named(tmp_path):
    doc = _base()
    doc["obstacles"]["boxes"][0]["sizee"] = doc["obstacles"]["boxes"][0].pop("size")
    with pytest.raises(ScenarioError, match=re.escape("bad.yaml: obstacles.boxes[0].sizee: unknown key "
                                                      "(did you mean 'size'?)")):
        load_scenario(_write(tmp_path, doc))


def test_unknown_top_level_key(tmp_path):
    doc = _base()
    doc["controler"] = {}
    with pytest.raises(ScenarioError, match=r"bad\.yaml: controler: unknown key \(did you mean 'controller'\?\)"):
        load_scenario(_write(tmp_path, doc))


def test_wrong_size_message(tmp_path):
    doc = _base()
    doc["obstacles"]["boxes"][2]["size"] = [1, -2]
    with pytest.raises(ScenarioError, match=re.escape(
            "bad.yaml: obstacles.boxes[2].size must be finite and >= 0.005 m in x and y, got [1, -2]")):
        load_scenario(_write(tmp_path, doc))


@pytest.mark.parametrize("edit, message", [
    (lambda d: d["method"]["potential"].update(n="ten"), r"bad\.yaml: method\.potential\.n: expected a number, got 'ten'"),
    (lambda d: d["method"]["potential"].update(d_max=2.0), r"bad\.yaml: method\.potential\.d_max must be <= d_min .*got d_max = 2, d_min = 1\.25"),
    (lambda d: d["method"].update(default="magic"), r"method\.default: expected one of hyperelliptic, baseline, none"),
    (lambda d: d["sensor"]["laser"].update(beams=10.5), r"bad\.yaml: sensor\.laser\.beams: expected an integer, got 10\.5"),
    (lambda d: d.update(start=[0, 0, "45 degrees"]), r"start\[2\]: expected an angle in radians or a string like"),
    (lambda d: d["object"].update(width=0), r"bad\.yaml: object\.width must be finite and > 0, got 0"),
    (lambda d: d["controller"].update(cruise_speed=2.0), r"bad\.yaml: controller\.cruise_speed must be <= robots\.max_speed, got 2 > 0\.5"),
    (lambda d: d["prior_map"]["moved"]["boxes"][0].update(index=9), r"prior_map\.moved\.boxes\[0\]\.index: expected an index"),
    (lambda d: d["workspace"].update(walls="yes"), r"workspace\.walls: expected true or false, got 'yes'"),
    (lambda d: d.update(format="hyperspring-scenario/2"), r"format: expected 'hyperspring-scenario/1'"),
    (lambda d: d["expected"]["none"].update(collided="maybe"), r"expected\.none\.collided: expected true or false"),
    (lambda d: d["obstacles"]["polygons"] if False else d["obstacles"].update(
        polygons=[{"vertices": [[0, 0], [0, 1], [1, 0]]}]),
     r"bad\.yaml: obstacles\.polygons\[0\]\.vertices must be convex and counter-clockwise"),
    (lambda d: d.pop("goal"), r"bad\.yaml: goal: missing required key"),
    (lambda d: d["sensor"]["laser"].update(beams=0), r"bad\.yaml: sensor\.laser\.beams must be >= 1, got 0"),
    (lambda d: d["method"]["optimizer"].update(k=0), r"bad\.yaml: method\.optimizer\.k must be finite and > 0, got 0"),
    (lambda d: d["method"]["baseline"].update(radius=-0.6),
     r"bad\.yaml: method\.baseline\.radius must be finite and > 0, got -0\.6"),
    (lambda d: d["robots"].update(radius=-0.2), r"bad\.yaml: robots\.radius must be finite and > 0, got -0\.2"),
    (lambda d: d["quick"]["laser"].update(beams=0), r"bad\.yaml: quick\.laser\.beams must be >= 1, got 0"),
    (lambda d: d["quick"]["controller"].update(cruise_speed=0.9),
     r"bad\.yaml: quick\.controller\.cruise_speed must be <= robots\.max_speed, got 0\.9 > 0\.5"),
])
def test_bad_values(tmp_path, edit, message):
    doc = _base()
    edit(doc)
    with pytest.raises(ScenarioError, match=message):
        load_scenario(_write(tmp_path, doc))


def test_scenario_error_is_value_error():
    assert issubclass(ScenarioError, ValueError)


def test_missing_map_file_is_named(tmp_path):
    doc = _base()
    doc["obstacles"]["maps"] = [{"file": "maps/nowhere/map.yaml"}]
    with pytest.raises(ScenarioError, match=r"bad\.yaml: obstacles\.maps\[0\]\.file: map file '.*nowhere/map\.yaml' "
                                            r"does not exist"):
        load_scenario(_write(tmp_path, doc))


def test_missing_scenario_file(tmp_path):
    with pytest.raises(ScenarioError, match="does not exist"):
        load_scenario(tmp_path / "nope.yaml")


def test_not_yaml(tmp_path):
    p = tmp_path / "broken.yaml"
    p.write_text("format: [unclosed\n")
    with pytest.raises(ScenarioError, match=r"broken\.yaml: not valid YAML"):
        load_scenario(p)


# --------------------------------------------------------------------------- maps and rasterising
def test_depot_map_is_used():
    sc = load_scenario(ROOT / "scenarios" / "depot.yaml")
    assert len(sc.obstacles.maps) == 1
    g = sc.obstacles.maps[0]["grid"]
    assert (g.rows, g.cols) == (307, 604) and g.resolution == pytest.approx(0.05)
    # the A* path on the prior map avoids the prior map's occupied cells by the planner clearance
    pre = sc.preplanned()
    grid = rasterize(sc.prior_map, sc.workspace, sc.path["planner"]["resolution"])
    cells = np.array(grid.cells)
    occ = np.argwhere(cells == 100)
    centres = np.asarray(grid.origin) + (occ[:, ::-1] + 0.5) * grid.resolution
    d = np.min(np.linalg.norm(pre.object_poses[:, None, :2] - centres[None], axis=2), axis=1)
    assert np.all(d >= sc.path["planner"]["clearance"] - grid.resolution)


def test_rasterize_marks_shapes(tmp_path):
    sc = load_scenario(ROOT / "scenarios" / "paper.yaml")
    grid = rasterize(sc.prior_map, sc.workspace, 0.05)
    cells = np.array(grid.cells)
    assert cells.shape == (180, 180)

    def at(x, y):
        r, c = grid.cell_of((x, y))
        return cells[r, c]

    assert at(*sc.prior_map.boxes[1]["center"]) == 100   # where the map puts it
    assert at(1.0, 3.0) == 100                            # the pillar
    assert at(3.0, 3.0) == 0                              # the passage


def test_boundary_points_lie_on_obstacles():
    sc = load_scenario(ROOT / "scenarios" / "paper.yaml")
    pts = obstacle_boundary_points(sc.obstacles, None, 0.02)
    truth = hs.Obstacles(polygons=[hs.make_box(np.array(b["center"]), b["size_x"], b["size_y"], b["theta"])
                                   for b in sc.obstacles.boxes],
                         circles=[hs.Circle(center=np.array(c["center"]), radius=c["radius"])
                                  for c in sc.obstacles.circles])
    # every sampled point touches an obstacle: a tiny rectangle there has clearance ~0
    for p in pts[:: max(1, len(pts) // 50)]:
        c = hs.certify_path(np.array([[p[0], p[1], 0.0]]), 1e-4, 1e-4, truth).min_clearance
        assert c <= 1e-4


# --------------------------------------------------------------------------- one scene model (C++)
def test_loader_is_the_cpp_one_and_its_error_is_value_error():
    assert ScenarioError is hs.ScenarioError and issubclass(hs.ScenarioError, ValueError)
    sc = load_scenario(ROOT / "scenarios" / "doorway.yaml")
    cpp = hs.io.load_scenario_file(str(ROOT / "scenarios" / "doorway.yaml"))
    # enums (controller.formation) by name, as the wrapper gives them
    assert sc.controller == {k: getattr(getattr(cpp.scene.controller, k), "name", getattr(cpp.scene.controller, k))
                             for k in sc.controller}
    # keys the file omits keep the C++ struct's value
    assert sc.controller["replan_rate"] == hs.sim.ControllerSettings().replan_rate
    assert sc.simulation["max_joint_force"] == hs.sim.SimulationSettings().max_joint_force


def test_wall_thickness_rule_is_the_scenes(tmp_path):
    doc = _base()
    doc["workspace"].update(walls=True, wall_thickness=0.05)  # accepted, as Scene.validate accepts it
    assert load_scenario(_write(tmp_path, doc)).workspace["wall_thickness"] == 0.05
    doc["workspace"]["wall_thickness"] = 0.049
    with pytest.raises(ScenarioError, match=r"bad\.yaml: workspace\.wall_thickness must be >= 0\.05 m, got 0\.049"):
        load_scenario(_write(tmp_path, doc))


@pytest.mark.parametrize("file_edit, code_edit", [
    (lambda d: d["workspace"].update(walls=True, wall_thickness=0.049),
     lambda s: setattr(s, "workspace", _with(s.workspace, walls=True, wall_thickness=0.049))),
    (lambda d: d["object"].update(width=0), lambda s: setattr(s, "object", _with(s.object, width=0.0))),
    (lambda d: d["sensor"]["laser"].update(beams=0), lambda s: setattr(s, "laser", _with(s.laser, beams=0))),
    (lambda d: d["controller"].update(replan_rate=50),
     lambda s: setattr(s, "controller", _with(s.controller, replan_rate=50.0))),
])
def test_a_rule_reads_the_same_from_a_file_and_from_code(tmp_path, file_edit, code_edit):
    """Each value rule lives once, in C++: the file's message is "<file>: " + Scene.validate's."""
    scene = load_scenario(ROOT / "scenarios" / "paper.yaml").scene()
    code_edit(scene)
    with pytest.raises(ValueError) as in_code:
        scene.validate()
    doc = _base()
    file_edit(doc)
    with pytest.raises(ScenarioError) as in_file:
        load_scenario(_write(tmp_path, doc))
    assert str(in_file.value) == "bad.yaml: " + str(in_code.value)


def _with(settings, **values):
    for k, v in values.items():
        setattr(settings, k, v)
    return settings


def test_default_supports_are_three_eighths_of_the_length(tmp_path):
    doc = _base()
    doc.pop("supports")
    doc["object"]["length"] = 2.4
    sc = load_scenario(_write(tmp_path, doc))
    assert sc.supports == (-2.4 * 3 / 8, 2.4 * 3 / 8)  # bit for bit the earlier Python rule
    assert sc.supports == pytest.approx((-0.9, 0.9))
    assert hs.sim.ObjectSpec().s2 == 2.0 * 3 / 8  # the struct's default is the same rule for its L = 2 m


def test_preplanned_and_obstacles_are_the_scenes():
    sc = load_scenario(ROOT / "scenarios" / "paper.yaml")
    scene = sc.scene()
    np.testing.assert_array_equal(sc.preplanned().P, scene.preplanned_path().P)
    exact = sc.true_obstacles()
    assert len(exact.polygons) == len(sc.obstacles.boxes) and len(exact.circles) == len(sc.obstacles.circles)


def test_depot_boundary_points_are_the_maps_occupied_boundary():
    sc = load_scenario(ROOT / "scenarios" / "depot.yaml")
    grid = sc.obstacles.maps[0]["grid"]
    cells = np.asarray(hs.planning.occupied_boundary_points(grid, False))
    spec = type(sc.obstacles)(maps=sc.obstacles.maps)
    np.testing.assert_array_equal(obstacle_boundary_points(spec, None, 0.02), cells)
    assert len(cells) == 5825


def test_planner_grid_is_the_cpp_rasterisation():
    sc = load_scenario(ROOT / "scenarios" / "depot.yaml")
    a = np.array(sc.planner_grid().cells)
    b = np.array(rasterize(sc.prior_map, sc.workspace, sc.path["planner"]["resolution"]).cells)
    np.testing.assert_array_equal(a, b)
