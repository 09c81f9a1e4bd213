"""Scene families, the Dask evaluation harness, statistics and the report."""
from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

import hyperspring as hs
from hyperspring import cli
from hyperspring.evaluation import FamilyError, evaluate, load_family, parse_family, report
from hyperspring.evaluation.harness import NONDETERMINISTIC, evaluate_scene
from hyperspring.evaluation.stats import wilson
from hyperspring.evaluation.witness import find_witness, truth_of
from hyperspring.scenario import ScenarioError

ROOT = Path(__file__).resolve().parents[1]
FAMILIES = ROOT / "scenarios" / "families"
SHIPPED = sorted(FAMILIES.glob("*.yaml"))
CI = FAMILIES / "ci_small.yaml"


def _raw(name="ci_small"):
    return yaml.safe_load((FAMILIES / f"{name}.yaml").read_text())


def _error(raw, match):
    with pytest.raises(FamilyError, match=match) as e:
        parse_family(raw, source="bad.yaml", base_dir=FAMILIES)
    assert isinstance(e.value, ScenarioError) and str(e.value).startswith("bad.yaml: ")


# --------------------------------------------------------------------------- family files
@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_shipped_families_load_and_build(path):
    fam = load_family(path)
    gs = fam.scene(3)
    sc = gs.scenario()
    assert sc.name == f"{fam.name}-3" and len(sc.preplanned().object_poses) == sc.path["points"]
    assert set(fam.parameters) <= {k for k in gs.params}


def test_family_errors_name_file_key_and_expectation():
    raw = _raw()
    _error(dict(raw, paramters={}), r"paramters: unknown key \(did you mean 'parameters'\?\)")
    _error(dict(raw, format="hyperspring-family/9"), r"format: expected 'hyperspring-family/1'")
    _error(dict(raw, kind="hallway"), r"kind: expected one of doorway, doorway_hall, corridor_turn")
    bad = copy.deepcopy(raw)
    bad["parameters"]["door_width"] = {"uniform": [1.3, 0.8]}
    _error(bad, r"parameters.door_width.uniform: expected a list \[lo, hi\] with lo <= hi, got \[1.3, 0.8\]")
    bad["parameters"]["door_width"] = {"normal": [1, 2]}
    _error(bad, r"parameters.door_width: expected a constant, \{uniform")
    bad["parameters"]["door_width"] = {"uniform": [0.8, "wide"]}
    _error(bad, r"parameters.door_width.uniform\[1\]: expected a number \(door width \[m\]\), got 'wide'")
    bad["parameters"] = {"door_wdth": 1.0}
    _error(bad, r"parameters.door_wdth: unknown key \(did you mean 'door_width'\?\)")
    bad = copy.deepcopy(raw)
    bad["scenario"]["method"]["optimizer"]["iterations"] = 0
    _error(bad, r"bad.yaml: scenario: method.optimizer.iterations must be in \[1, 100000\], got 0")
    bad["scenario"] = {"obstacles": {}}
    _error(bad, r"scenario.obstacles: unknown key")
    _error(dict(_raw("barn"), data={"worlds": "nowhere.json"}), r"data.worlds: file '.*nowhere.json' does not exist")
    with pytest.raises(FamilyError, match=r"missing.yaml: family file does not exist"):
        load_family(FAMILIES / "missing.yaml")


def test_scenes_depend_on_family_seed_and_index_only():
    fam = load_family(FAMILIES / "clutter_aisle.yaml")
    a = fam.scene(17).raw
    for i in (3, 40, 16):   # building other scenes in between changes nothing
        fam.scene(i)
    assert load_family(FAMILIES / "clutter_aisle.yaml").scene(17).raw == a == fam.scene(17).raw
    assert fam.scene(18).raw != a and fam.scene(17, seed=fam.seed + 1).raw != a
    assert fam.scene(17).seed != fam.scene(18).seed


def test_doorway_witnesses_are_certified_on_the_truth():
    fam = load_family(FAMILIES / "doorway.yaml")
    for i in range(5):
        gs = fam.scene(i)
        sc = gs.scenario()
        w = find_witness(gs, sc)
        assert w.feasible, f"scene {i}: best witness clearance {w.clearance:+.3f}"
        cert = hs.certify_path(w.poses, sc.object["length"], sc.object["width"], truth_of(sc))
        assert cert.collision_free and cert.min_clearance == pytest.approx(w.clearance)
        np.testing.assert_allclose(w.poses[[0, -1], :2], [sc.start[:2], sc.goal[:2]], atol=1e-9)


def test_barn_scaling_and_prior_perturbation():
    fam = load_family(FAMILIES / "barn.yaml")
    gs = fam.scene(0)
    sc = gs.scenario()
    S = gs.params["scale"]
    radii = np.array([c["radius"] for c in sc.obstacles.circles])
    np.testing.assert_allclose(radii, 0.075 * S, rtol=1e-12)
    assert len(sc.prior_map.circles) == len(sc.obstacles.circles) - gs.params["missing"]
    assert sc.goal[1] == pytest.approx(9.6 * S + 2.0) and sc.start[2] == pytest.approx(np.pi / 2)


# --------------------------------------------------------------------------- statistics
def test_wilson_interval_known_values():
    lo, hi = wilson(5, 10)
    assert (lo, hi) == (pytest.approx(0.2366, abs=1e-4), pytest.approx(0.7634, abs=1e-4))
    assert wilson(0, 10) == (0.0, pytest.approx(0.2775, abs=1e-4))
    assert wilson(10, 10) == (pytest.approx(0.7225, abs=1e-4), 1.0)
    assert all(np.isnan(wilson(0, 0)))


# --------------------------------------------------------------------------- end to end on the LocalCluster
def _table(folder):
    return pd.read_parquet(Path(folder) / "results.parquet").drop(columns=list(NONDETERMINISTIC))


def test_evaluate_localcluster_identical_for_1_and_2_workers_resume_and_report(tmp_path):
    n = 16
    s1 = evaluate(CI, n=n, out=tmp_path / "w1", workers=1, chunk_size=16, progress=False)
    s2 = evaluate(CI, n=n, out=tmp_path / "w2", workers=2, chunk_size=4, progress=False)
    t1, t2 = _table(tmp_path / "w1"), _table(tmp_path / "w2")
    assert len(t1) == 3 * n and t1["scene"].nunique() == n
    pd.testing.assert_frame_equal(t1, t2)
    for m in ("none", "baseline", "hyperelliptic"):
        assert {k: s1["methods"][m][k] for k in ("all", "feasible", "failures")} == \
            {k: s2["methods"][m][k] for k in ("all", "feasible", "failures")}
    assert s2["workers"] == 2 and s1["workers"] == 1
    # the rows agree with evaluating a scene directly, in this process
    fam = load_family(CI)
    direct = pd.DataFrame(evaluate_scene(fam, 7, ["baseline", "hyperelliptic", "none"], "optimize", fam.seed))
    row = t1[t1["scene"] == 7].reset_index(drop=True)
    assert list(direct["success"]) == list(row["success"])
    np.testing.assert_allclose(direct["min_clearance"], row["min_clearance"], rtol=0, atol=0)
    # resume (here on an existing cluster, by its address): a lost chunk is redone, nothing else
    chunks = sorted((tmp_path / "w2" / "chunks").glob("chunk_*.parquet"))
    chunks[1].unlink()
    from dask.distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=":0") as cluster:   # --scheduler ADDRESS
        s3 = evaluate(CI, n=n, out=tmp_path / "w2", scheduler=cluster.scheduler_address, progress=False)
    assert s3["scenes_run_this_run"] == 4
    pd.testing.assert_frame_equal(_table(tmp_path / "w2"), t1)
    s4 = evaluate(CI, n=n, out=tmp_path / "w2", progress=False)
    assert s4["scenes_run_this_run"] == 0
    with pytest.raises(ValueError, match="holds a run with other settings"):
        evaluate(CI, n=n, out=tmp_path / "w2", seed=99, progress=False)
    # the method the paper proposes clears every one of these doorways; the preplanned path does not
    hyp = s1["methods"]["hyperelliptic"]["feasible"]
    assert hyp["rate"] > s1["methods"]["none"]["feasible"]["rate"]
    summary = json.loads((tmp_path / "w1" / "summary.json").read_text())
    assert summary["methods"]["none"]["all"]["n"] == n
    text = report(tmp_path / "w1")
    assert "| hyperelliptic |" in text and "### by door_width" in text
    for f in ("report.md", "clearance.png", "success_vs_door_width.png"):
        assert (tmp_path / "w1" / f).stat().st_size > 0
    report(tmp_path / "w1", gallery_method="none")  # the preplanned path fails: its gallery re-optimises them
    assert (tmp_path / "w1" / "worst_failures_none.png").stat().st_size > 0


def test_cli_evaluate_usage_errors(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: hyperspring-family/1\nname: x\nkind: doorway\nparameters: {door_width: -1}\n")
    assert cli.main(["evaluate", str(bad), "--n", "2", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "bad.yaml: parameters.door_width: expected a value in [0.3, 3]" in err
    assert cli.main(["evaluate", str(CI), "--n", "2", "--methods", "magic", "--out", str(tmp_path / "o")]) == 2
    assert "--methods: expected names from none, baseline, hyperelliptic, adaptive, se2_replan, got 'magic'" in capsys.readouterr().err
    assert cli.main(["report", str(tmp_path / "nothing")]) == 2


def test_help_lists_every_option(capsys):
    for cmd, opts in (("evaluate", ["--methods", "--n", "--seed", "--seed-role", "--mode", "--out", "--workers", "--scheduler", "--maps",
                                    "--chunk-size", "--no-progress"]),
                      ("report", ["--gallery-method", "--no-plots"])):
        with pytest.raises(SystemExit) as e:
            cli.main([cmd, "--help"])
        assert e.value.code == 0
        out = capsys.readouterr().out
        assert all(o in out for o in opts) and "hyperspring-family/1" in out


def test_drift_and_laser_noise_are_family_parameters_on_their_own_stream():
    plain = parse_family(_raw(), source="ci.yaml", base_dir=FAMILIES)
    raw = _raw()
    raw["parameters"].update({"drift_xy": {"uniform": [0.01, 0.03]}, "drift_theta": 0.015,
                              "laser_noise": {"choice": [0.0, 0.02]}})
    noisy = parse_family(raw, source="ci.yaml", base_dir=FAMILIES)
    for i in range(4):
        a, b = plain.scene(i), noisy.scene(i)
        for k in ("wall_angle", "door_width", "door_offset"):  # the kind's own draws are unchanged
            assert a.params[k] == b.params[k]
        sc = b.scenario()
        assert 0.01 <= sc.localization["drift_xy"] <= 0.03 and sc.localization["drift_xy"] == b.params["drift_xy"]
        assert sc.localization["drift_theta"] == 0.015
        assert sc.laser["noise_std"] in (0.0, 0.02) and sc.laser["noise_std"] == b.params["laser_noise"]
        assert "drift_xy" not in a.params
    raw["parameters"]["drift_xy"] = {"uniform": [-0.1, 0.03]}
    _error(raw, r"bad.yaml: parameters.drift_xy.uniform\[0\]: expected a value in \[0, 1\]")


@pytest.mark.skipif(not hs.planning.se2_planner_available(), reason="built without OMPL: no SE(2) planner")
def test_map_and_barn_planner_parameter_chooses_the_preplanner_and_nothing_else():
    raw = _raw("barn")
    astar = parse_family(raw, source="barn.yaml", base_dir=FAMILIES)
    raw["parameters"]["planner"] = "se2"
    se2 = parse_family(raw, source="barn.yaml", base_dir=FAMILIES)
    a, b = astar.scene(0), se2.scene(0)
    assert a.params.pop("planner") == "astar" and b.params.pop("planner") == "se2"
    assert {k: v for k, v in a.raw.items() if k != "path"} == {k: v for k, v in b.raw.items() if k != "path"}
    assert a.raw["path"]["planner"]["type"] == "astar" and b.raw["path"]["planner"]["type"] == "se2"
    pa, pb = a.scenario().preplanned().object_poses, b.scenario().preplanned().object_poses
    assert a.params["preplanned_by"] == "astar" and b.params["preplanned_by"] == "se2"
    sc = b.scenario()
    prior = hs.certify_path(np.ascontiguousarray(pb), sc.object["length"], sc.object["width"],
                            sc.prior_obstacles())
    assert prior.min_clearance >= 0.05 - 0.01   # the SE(2) planner's margin (less half its motion tolerance)
    assert pa.shape == pb.shape and not np.allclose(pa, pb)
    np.testing.assert_array_equal(se2.scene(0).scenario().preplanned().object_poses, pb)   # seeded: the same path
    # {choice: ...} draws on a stream of its own: the kind's draws (world, scale, prior map) are unchanged
    raw["parameters"]["planner"] = {"choice": ["astar", "se2"]}
    mixed = parse_family(raw, source="barn.yaml", base_dir=FAMILIES)
    picks = set()
    for i in range(8):
        m, p = mixed.scene(i), astar.scene(i)
        picks.add(m.params["planner"])
        assert {k: v for k, v in m.raw.items() if k != "path"} == {k: v for k, v in p.raw.items() if k != "path"}
    assert picks == {"astar", "se2"}
    raw["parameters"]["planner"] = "rrt"
    _error(raw, r"bad.yaml: parameters.planner: expected one of astar, se2, got 'rrt'")


@pytest.mark.parametrize("name", ["map", "barn"])
def test_shipped_se2_families_are_the_astar_ones_with_the_se2_preplanner(name):
    plain, se2 = _raw(name), _raw(f"{name}_se2")
    assert se2.pop("name") == f"{name}_se2" and se2["parameters"].pop("planner") == "se2"
    for r in (plain, se2):
        r.pop("name", None)
        r.pop("description")
    assert plain == se2
