"""The SE(2) feasibility oracle (feasible / infeasible / undecided), the building family on a map it was
not written for, the seeds policy and the tables' denominators and outcome counts."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

import hyperspring._core as core
from hyperspring.evaluation import FamilyError, parse_family
from hyperspring.evaluation.oracle import FEASIBLE, INFEASIBLE, UNDECIDED, OracleBudget, classify
from hyperspring.evaluation.report import oracle_line, success_table
from hyperspring.evaluation.seeds import check_seed_role
from hyperspring.evaluation.stats import summarize
from hyperspring.scenario import parse_scenario


def _corridor(boxes):
    """A 5 m x 1.2 m walled corridor, a 1.0 x 0.4 m object from x = 0.8 to x = 4.2."""
    raw = {"format": "hyperspring-scenario/1", "name": "corridor", "seed": 0,
           "workspace": {"lower": [0.0, 0.0], "upper": [5.0, 1.2], "walls": True},
           "obstacles": {"boxes": boxes},
           "object": {"length": 1.0, "width": 0.4, "mass": 10.0}, "supports": {"robot_distance": 0.5},
           "robots": {"radius": 0.2}, "start": [0.8, 0.6, 0.0], "goal": [4.2, 0.6, 0.0],
           "path": {"points": 20, "heading_rule": "interpolate", "waypoints": []}}
    return parse_scenario(raw).scene()


WALL_ACROSS = [{"center": [2.5, 0.6], "size": [0.2, 1.2]}]            # closes the corridor
PILLAR = [{"center": [2.5, 0.35], "size": [0.3, 0.7]}]                 # 0.5 m free above it: a detour


def test_blocked_corridor_is_infeasible_and_an_open_one_feasible():
    blocked = classify(_corridor(WALL_ACROSS), OracleBudget(iterations=2000))
    assert blocked.verdict == INFEASIBLE and blocked.how == "grid_blocked"
    assert blocked.grid_states > 0 and blocked.rrt_iterations == 2000      # the RRT spent its budget first
    assert blocked.row()["oracle"] == INFEASIBLE and blocked.row()["oracle_grid_states"] == blocked.grid_states
    open_ = classify(_corridor([]), OracleBudget(iterations=2000))
    assert open_.verdict == FEASIBLE and open_.how == "rrt_connect" and open_.poses is not None
    assert open_.poses[0][0] == pytest.approx(0.8) and open_.poses[-1][0] == pytest.approx(4.2)


def test_the_grid_alone_proves_a_detour_feasible_and_never_calls_it_infeasible():
    # one RRT iteration cannot find the detour; the grid's clear cells can (0.5 m gap for a 0.4 m object)
    v = classify(_corridor(PILLAR), OracleBudget(iterations=1, resolution=0.025, headings=144, refine=0))
    assert v.verdict == FEASIBLE and v.how == "grid"
    assert v.grid_resolution == pytest.approx(0.025) and v.grid_headings == 144
    assert classify(_corridor([]), OracleBudget(iterations=1, resolution=0.05, headings=36, refine=0)).verdict \
        != INFEASIBLE


def test_a_tiny_budget_leaves_the_scene_undecided():
    v = classify(_corridor(PILLAR), OracleBudget(iterations=1, resolution=0.4, headings=8, refine=0))
    assert v.verdict == UNDECIDED and v.how == "" and v.grid_states > 0
    # the same detour with the default budget is decided
    assert classify(_corridor(PILLAR)).verdict == FEASIBLE


# --------------------------------------------------------------------------- building family
def _write_map(folder):
    """A 10 m x 6 m building the family was not written for: outer walls, an inner wall with a 1.5 m door,
    an unknown strip at the top; 0.05 m cells, ROS map_server format."""
    res, w, h = 0.05, 200, 120
    img = np.full((h, w), 254, np.uint8)                      # free
    img[:4, :] = img[-4:, :] = 0                              # walls (row 0 is the top)
    img[:, :4] = img[:, -4:] = 0
    img[4:10, 4:-4] = 205                                     # unknown
    img[:, 98:102] = 0                                        # the inner wall at x = 4.9-5.1 m
    img[50:80, 98:102] = 254                                  # its door, y = 2.0-3.5 m
    (folder / "office.pgm").write_bytes(f"P5\n{w} {h}\n255\n".encode() + img.tobytes())
    (folder / "office.yaml").write_text("image: office.pgm\nresolution: 0.05\norigin: [-1.0, -2.0, 0.0]\n"
                                        "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    return folder / "office.yaml"


def _building(folder, **params):
    return parse_family({"format": "hyperspring-family/1", "name": "office", "kind": "building", "seed": 3,
                         "data": {"maps": {"office": str(_write_map(folder))}},
                         "parameters": dict({"map": "office", "distance": {"uniform": [3.0, 6.0]}}, **params)},
                        source="office.yaml", base_dir=folder)


def test_building_family_generates_valid_scenes_on_an_unseen_map(tmp_path):
    fam = _building(tmp_path, pallets=2)
    verdicts = []
    for i in range(3):
        gs = fam.scene(i)
        sc = gs.scenario()
        L, H = sc.object["length"], sc.object["width"]
        lo, hi = np.array([-1.0, -2.0]), np.array([9.0, 4.0])
        for pose in (sc.start, sc.goal):
            assert np.all(np.asarray(pose[:2]) > lo) and np.all(np.asarray(pose[:2]) < hi)
            assert core.certify_path(np.array([pose]), L, H, sc.true_obstacles()).min_clearance > 0.0
        assert 0.8 * 3.0 <= gs.params["start_goal_distance"] <= 1.2 * 6.0
        placed = gs.params["pallets_placed"]
        assert len(sc.true_obstacles().polygons) == len(sc.prior_obstacles().polygons) + placed
        assert gs.raw["obstacles"]["unknown_is_occupied"] is True
        scene = sc.scene()
        verdicts.append(classify(scene).verdict)
    assert set(verdicts) <= {FEASIBLE, INFEASIBLE, UNDECIDED} and FEASIBLE in verdicts


def test_building_family_names_a_missing_map_and_an_unknown_name(tmp_path):
    with pytest.raises(FamilyError, match=r"data.maps.office: map file '.*nowhere.yaml' does not exist"):
        parse_family({"format": "hyperspring-family/1", "name": "b", "kind": "building",
                      "data": {"maps": {"office": "nowhere.yaml"}}, "parameters": {"map": "office"}},
                     source="b.yaml", base_dir=tmp_path)
    with pytest.raises(FamilyError, match=r"parameters.map: expected one of office, got 'depot'"):
        _building(tmp_path, map="depot")


# --------------------------------------------------------------------------- seeds, tables
def test_seed_roles():
    check_seed_role("doorway", 101, "dev")
    check_seed_role("doorway", 7101, "test")
    with pytest.raises(FamilyError, match=r"the test seed of 'doorway', kept for the published table"):
        check_seed_role("doorway", 7101, "dev")
    with pytest.raises(FamilyError, match=r"the test seed of 'doorway' is 7101, got --seed 5"):
        check_seed_role("doorway", 5, "test")
    with pytest.raises(FamilyError, match=r"family 'mine' has no test seed"):
        check_seed_role("mine", 5, "test")


def _rows():
    rows = []
    for scene, oracle in enumerate(["feasible", "feasible", "infeasible", "undecided"]):
        for m, outcome in (("adaptive", ["reached", "reached", "blocked", "failed"][scene]),
                           ("none", ["reached", "failed", "failed", "failed"][scene])):
            rows.append({"scene": scene, "method": m, "oracle": oracle, "feasible": oracle == "feasible",
                         "success": outcome == "reached", "outcome": outcome,
                         "failure": "" if outcome == "reached" else ("blocked" if outcome == "blocked" else "collision"),
                         "object_collided": m == "none" and scene > 0, "robot_collided": m == "none" and scene == 3,
                         "min_clearance": 0.1, "wall_time": 1.0})
    return pd.DataFrame(rows)


def test_tables_show_both_rates_the_outcomes_and_the_oracle_counts():
    df = _rows()
    s = summarize(df)
    assert (s["feasible_scenes"], s["infeasible_scenes"], s["undecided_scenes"]) == (2, 1, 1)
    assert s["oracle"]["undecided_fraction"] == pytest.approx(0.25)
    a, n = s["methods"]["adaptive"], s["methods"]["none"]
    assert (a["all"]["successes"], a["all"]["n"], a["feasible"]["successes"], a["feasible"]["n"]) == (2, 4, 2, 2)
    assert a["outcomes"] == {"reached": 2, "blocked": 1, "failed": 1, "errors": 0, "collisions": 0,
                             "object_collisions": 0, "robot_collisions": 0}
    assert n["outcomes"]["collisions"] == 3 and n["outcomes"]["robot_collisions"] == 1
    assert n["feasible"]["rate"] == pytest.approx(0.5) and n["all"]["rate"] == pytest.approx(0.25)
    table = success_table(df)
    assert "success, all scenes" in table[0] and "success, feasible scenes" in table[0]
    assert "reached / blocked / failed" in table[0]
    adaptive = next(line for line in table if line.startswith("| adaptive"))
    assert "50.0 % [15.0, 85.0] (2/4)" in adaptive and "100.0 % [34.2, 100.0] (2/2)" in adaptive
    assert "| 2 / 1 / 1 |" in adaptive and "| 0 (0, 0) |" in adaptive
    assert "| 3 (3, 1) |" in next(line for line in table if line.startswith("| none"))
    line = oracle_line(df, "RRT-Connect 50000 iterations")
    assert "2 feasible, 1 infeasible, 1 undecided (25.0 %" in line and "budget: RRT-Connect" in line
    assert math.isclose(s["oracle"]["undecided_ci95"][0], 0.0456, abs_tol=1e-3)


def test_cli_refuses_a_test_seed_for_development_and_records_the_role(tmp_path, capsys):
    from hyperspring import cli

    out = tmp_path / "o"
    assert cli.main(["evaluate", "doorway", "--seed", "7101", "--n", "1", "--out", str(out), "--no-progress"]) == 2
    assert "--seed 7101: the test seed of 'doorway', kept for the published table" in capsys.readouterr().err
    assert not out.exists()                                   # refused before anything is written
    assert cli.main(["evaluate", "doorway", "--seed-role", "test", "--seed", "3", "--n", "1", "--out", str(out)]) == 2
    assert "the test seed of 'doorway' is 7101, got --seed 3" in capsys.readouterr().err
