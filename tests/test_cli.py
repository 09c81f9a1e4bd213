"""The command line: optimize on every shipped scenario (outcome asserted from the certificate), usage errors, demo."""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

import hyperspring as hs
from hyperspring import cli
from hyperspring.optimize import OptimizeOutcome, optimize_scenario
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
    r = optimize_scenario(sc, method)
    assert isinstance(r, OptimizeOutcome) and r.method == method
    cert = r.certificate
    assert cert.collision_free == exp, f"{path.name}/{method}: min clearance {cert.min_clearance:+.4f} m"
    # the preplanned path collides on the truth in every shipped scene (that is the point of them)
    assert not r.certificate_preplanned.collision_free
    # start and goal fixed, |P - Q| = C
    np.testing.assert_allclose(r.optimized[[0, -1]], r.preplanned[[0, -1]], atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(r.Q - r.P, axis=1), sc.robot_distance, atol=1e-9)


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
    pts = optimize_scenario(sc).points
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
    out = subprocess.run([exe, "--version"], capture_output=True, text=True, check=True).stdout
    assert out.strip() == f"hyperspring {hs.__version__}"


def test_python_dash_m():
    done = subprocess.run([sys.executable, "-m", "hyperspring", "--version"], capture_output=True, text=True)
    assert done.returncode == 0 and done.stdout.strip() == f"hyperspring {hs.__version__}"
    done = subprocess.run([sys.executable, "-m", "hyperspring", "run"], capture_output=True, text=True)
    assert done.returncode == 2 and "required: SCENARIO" in done.stderr


def test_epilog_documents_every_exit_code(capsys):
    with pytest.raises(SystemExit):
        cli.main(["--help"])
    out = capsys.readouterr().out
    for code in (cli.EXIT_OK, cli.EXIT_FAILED, cli.EXIT_USAGE, cli.EXIT_UNEXPECTED):
        assert f"\n  {code}  " in out


@pytest.mark.skipif(not HAS_SIM, reason="the closed-loop simulator (hyperspring.Simulator) is not in this build")
def test_demo_quick(tmp_path, capsys):
    rc = cli.main(["demo", "--quick", "--out", str(tmp_path)])
    for f in ("fig3_hyperellipses.png", "fig4_repulsion.png", "fig7a_preplanned.png", "fig7b_hyperelliptic.png",
              "time_series.png", "run_hyperelliptic.gif", "metrics.json"):
        assert (tmp_path / f).is_file(), f
    m = json.loads((tmp_path / "metrics.json").read_text())["methods"]
    assert set(m) == {"none", "baseline", "hyperelliptic"}
    err = capsys.readouterr().err
    off = [k for k, v in m.items() if not v.get("matches_expected", True)]
    for k in off:  # every run that departs from the file's expectation is named in a warning
        assert f"WARNING: paper/{k}: outcome differs" in err and "--strict makes this exit 3" in err
    if not off:
        assert "WARNING" not in err
    # under --quick a departure only warns (exit 3 needs --strict): the exit code is the method's goal
    assert rc == (0 if (m["hyperelliptic"]["reached_goal"] and not m["hyperelliptic"]["collided"]) else 1)
    # a progress line only after a second of wall time (these quick runs take less): never "0.0 s wall";
    # each run says how long it took (tests/test_runs.py checks the progress line itself)
    assert "0.0 s wall" not in err and "points over" not in err
    assert all(f"  {k}: done in " in err and " of wall time, " in err for k in m)


def _doorway_expecting(tmp_path, collided):
    doc = yaml.safe_load((ROOT / "scenarios" / "doorway.yaml").read_text())
    doc["expected"]["none"]["collided"] = collided
    tmp_path.mkdir(parents=True, exist_ok=True)
    p = tmp_path / "doorway_expect.yaml"
    p.write_text(yaml.safe_dump(doc))
    return p


@pytest.mark.skipif(not HAS_SIM, reason="the closed-loop simulator (hyperspring.Simulator) is not in this build")
def test_run_exit_codes_and_plot(tmp_path, capsys):
    # the doorway without avoidance collides, as its file expects: the run failed its goal (1), no warning
    rc = cli.main(["run", str(_doorway_expecting(tmp_path, True)), "--method", "none", "--out", str(tmp_path / "a")])
    err = capsys.readouterr().err
    assert rc == cli.EXIT_FAILED and "WARNING" not in err
    # the same run against a file expecting no collision: warning and exit 3
    rc = cli.main(["run", str(_doorway_expecting(tmp_path / "b", False)), "--method", "none",
                   "--out", str(tmp_path / "b")])
    err = capsys.readouterr().err
    assert rc == cli.EXIT_UNEXPECTED
    assert "WARNING: doorway/none: outcome differs from the scenario's expected section" in err
    assert json.loads((tmp_path / "b" / "metrics.json").read_text())["matches_expected"] is False
    # --seed on a scene without noise says that it changes nothing
    rc = cli.main(["run", str(tmp_path / "doorway_expect.yaml"), "--method", "none", "--seed", "7",
                   "--out", str(tmp_path / "c")])
    assert rc == cli.EXIT_FAILED and "--seed does not change the run" in capsys.readouterr().err
    # plot exits 0 once the figures are written, and says that the plotted run failed
    rc = cli.main(["plot", str(tmp_path / "a" / "result.npz"), "--out", str(tmp_path / "p")])
    out = capsys.readouterr().out
    assert rc == cli.EXIT_OK
    assert (tmp_path / "p" / "trajectory_none.png").stat().st_size > 10_000
    assert "plotted run: doorway/none FAILED (collided" in out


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


def test_has_randomness():
    scene = load_scenario(ROOT / "scenarios" / "doorway.yaml").scene()
    assert not cli.has_randomness(scene)
    scene.laser.noise_std = 0.01
    assert cli.has_randomness(scene)
    scene.laser.noise_std = 0.0
    scene.localization.drift_theta = 0.001
    assert cli.has_randomness(scene)
