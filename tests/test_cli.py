"""The command line: optimize on every shipped scenario (outcome asserted from the certificate), usage errors, demo."""
from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
import yaml

import hyperspring as hs
from hyperspring import cli
from hyperspring.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = sorted((ROOT / "scenarios").glob("*.yaml"))
HAS_SIM = hasattr(hs, "Simulator")


@pytest.mark.parametrize("method", ["none", "baseline", "hyperelliptic"])
@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_optimize_outcome_matches_file(path, method, tmp_path):
    sc = load_scenario(path)
    exp = sc.expected[method].optimize_collision_free
    assert exp is not None, f"{path.name}: expected.{method}.optimize_collision_free not recorded"
    r = cli.optimize_scenario(sc, method)
    cert = r["certificate"]
    assert cert.collision_free == exp, f"{path.name}/{method}: min clearance {cert.min_clearance:+.4f} m"
    # the preplanned path collides on the truth in every shipped scene (that is the point of them)
    assert not r["certificate_preplanned"].collision_free
    # start and goal fixed, |P - Q| = C
    np.testing.assert_allclose(r["optimized"][[0, -1]], r["preplanned"][[0, -1]], atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(r["Q"] - r["P"], axis=1), sc.robot_distance, atol=1e-9)


def test_optimize_command_writes_files(tmp_path, capsys):
    rc = cli.main(["optimize", str(ROOT / "scenarios" / "doorway.yaml"), "--out", str(tmp_path)])
    assert rc == 0
    rep = json.loads((tmp_path / "certificate.json").read_text())
    assert rep["certificate"]["collision_free"] and rep["certificate"]["min_clearance"] > 0
    assert not rep["certificate_preplanned"]["collision_free"]
    path = np.loadtxt(tmp_path / "path.csv", delimiter=",", comments="#")
    assert path.shape == (30, 7)
    assert (tmp_path / "optimize.png").stat().st_size > 10_000
    assert "collision-free" in capsys.readouterr().out


def test_optimize_with_points_file(tmp_path):
    sc = load_scenario(ROOT / "scenarios" / "doorway.yaml")
    pts = cli.optimize_scenario(sc)["points"]
    np.save(tmp_path / "pts.npy", pts)
    np.savetxt(tmp_path / "pts.csv", pts, delimiter=",", header="x,y")
    for f in ("pts.npy", "pts.csv"):
        rc = cli.main(["optimize", str(ROOT / "scenarios" / "doorway.yaml"), "--points", str(tmp_path / f),
                       "--out", str(tmp_path / f"o_{f}")])
        assert rc == 0
    # no points: nothing pushes, the path stays in the jamb -> exit 1
    np.save(tmp_path / "none.npy", np.zeros((0, 2)))
    assert cli.main(["optimize", str(ROOT / "scenarios" / "doorway.yaml"), "--points", str(tmp_path / "none.npy"),
                     "--out", str(tmp_path / "o_none")]) == 1


def test_scenario_error_exit_code(tmp_path, capsys):
    doc = yaml.safe_load((ROOT / "scenarios" / "doorway.yaml").read_text())
    doc["objct"] = doc.pop("object")
    p = tmp_path / "typo.yaml"
    p.write_text(yaml.safe_dump(doc))
    assert cli.main(["optimize", str(p), "--out", str(tmp_path)]) == 2
    assert "typo.yaml: objct: unknown key (did you mean 'object'?)" in capsys.readouterr().err


def test_usage_errors_exit_2(capsys):
    with pytest.raises(SystemExit) as e:
        cli.main(["run"])
    assert e.value.code == 2
    with pytest.raises(SystemExit) as e:
        cli.main(["run", "x.yaml", "--method", "magic"])
    assert e.value.code == 2


def test_help_mentions_every_option(capsys):
    for cmd, opts in (("demo", ["--out", "--quick"]), ("run", ["--method", "--seed", "--out", "--quick", "--gif"]),
                      ("plot", ["--out", "--gif"]), ("optimize", ["--points", "--method", "--spacing", "--out"])):
        with pytest.raises(SystemExit) as e:
            cli.main([cmd, "--help"])
        assert e.value.code == 0
        out = capsys.readouterr().out
        for o in opts:
            assert o in out
        assert "exit codes" in out


def test_entry_point_installed():
    exe = shutil.which("hyperspring")
    if exe is None:
        pytest.skip("the hyperspring entry point is not on PATH")
    out = subprocess.run([exe, "version"], capture_output=True, text=True, check=True).stdout
    assert out.strip() == hs.__version__


@pytest.mark.skipif(not HAS_SIM, reason="the closed-loop simulator (hyperspring.Simulator) is not in this build")
def test_demo_quick(tmp_path):
    rc = cli.main(["demo", "--quick", "--out", str(tmp_path)])
    for f in ("fig3_hyperellipses.png", "fig4_repulsion.png", "fig7a_preplanned.png", "fig7b_hyperelliptic.png",
              "time_series.png", "run_hyperelliptic.gif", "metrics.json"):
        assert (tmp_path / f).is_file(), f
    m = json.loads((tmp_path / "metrics.json").read_text())["methods"]
    assert set(m) == {"none", "baseline", "hyperelliptic"}
    assert rc == (0 if (m["hyperelliptic"]["reached_goal"] and not m["hyperelliptic"]["collided"]) else 1)


@pytest.mark.skipif(not HAS_SIM, reason="the closed-loop simulator (hyperspring.Simulator) is not in this build")
@pytest.mark.parametrize("method", ["none", "baseline", "hyperelliptic"])
@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_closed_loop_outcome_matches_file(path, method):
    from hyperspring.runs import run_scenario

    sc = load_scenario(path)
    exp = sc.expected[method]
    if exp.collided is None and exp.reached_goal is None:
        pytest.skip(f"{path.name}: no closed-loop outcome recorded for {method}")
    res = run_scenario(sc, method)  # the full settings: the outcomes docs/results.md reports
    if exp.collided is not None:
        assert res.collided == exp.collided, f"min clearance {res.min_clearance:+.4f} m"
    if exp.reached_goal is not None:
        assert res.reached_goal == exp.reached_goal
