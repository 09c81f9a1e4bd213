"""Extreme, careless and concurrent input ends in a clear exception (or a
correct result), never a crash, a hang, a NaN reported as a result, a false
"collision-free" or a traceback from the command line. Tables of bad inputs (the
call, the exception type, the message) and the cases that need a subprocess
(Ctrl-C, exit codes). Twin of cpp_tests/test_bad_input.cpp; docs/reliability.md."""
import datetime
import math
import os
import re
import signal
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest
import yaml

import hyperspring as hs
from hyperspring.scenario import ScenarioError, load_scenario

ROOT = Path(__file__).resolve().parents[1]
DOORWAY = ROOT / "scenarios" / "doorway.yaml"


def open_scene(**kw):
    """Open 12 x 6 m field, no walls; the object goes 3 m along +x with no correction."""
    s = hs.Scene(workspace=hs.Workspace(lower=(-3.0, -3.0), upper=(9.0, 3.0), walls=False),
                 start=(0.0, 0.0, 0.0), goal=(3.0, 0.0, 0.0), method="none",
                 laser=hs.sim.LaserSettings(beams=360, angle_increment=2 * math.pi / 360))
    for k, v in kw.items():
        setattr(s, k, v)
    return s


def straight(scale=1.0):
    P = np.column_stack([scale * 0.1 * np.arange(30), np.zeros(30)])
    obstacles = np.column_stack([scale * (0.5 + 0.1 * np.arange(20)), np.full(20, scale * 0.5)])
    return P, np.zeros(30), obstacles


def optimizer(**settings):
    return hs.SpringPathOptimizer(hs.HyperellipticPotential(2.0, 0.4, robot_distance=1.5),
                                  hs.OptimizerSettings(**settings))


def edited_scene(edit):
    s = open_scene()
    edit(s)
    s.validate()


def set_attr(obj, name, value):
    setattr(obj, name, value)
    return obj


API_TABLE = [
    ("object mass 1e39 (Box2D float overflow)",
     lambda: edited_scene(lambda s: setattr(s, "object", set_attr(s.object, "mass", 1e39))),
     ValueError, r"object\.mass must be in \[1e-6, 1e12\] kg"),
    ("velocity_iterations 2**31 - 1",
     lambda: edited_scene(lambda s: setattr(s, "simulation", set_attr(s.simulation, "velocity_iterations", 2**31 - 1))),
     ValueError, r"velocity_iterations must be in \[1, 1000\]"),
    ("optimizer iterations 2**31 - 1", lambda: hs.OptimizerSettings(iterations=2**31 - 1),
     ValueError, r"iterations must be in \[1, 100000\]"),
    ("batch threads above the cap", lambda: hs.method.optimize_batch(optimizer(), [straight()[:2]], threads=100000),
     ValueError, r"threads must be <= 256"),
    ("L = 1e-320", lambda: hs.HyperellipticPotential(1e-320, 0.4, robot_distance=1e-321),
     ValueError, r"length must be in \[1e-100, 1e100\] m"),
    ("s1, s2 and a conflicting robot_distance",
     lambda: hs.HyperellipticPotential(2.0, 0.4, s1=-0.5, s2=0.5, robot_distance=1.5),
     ValueError, r"robot_distance = 1\.5 conflicts with s2 - s1 = 1"),
    ("k = 1e-200: a NaN result is an error, not converged", lambda: optimizer(k=1e-200).optimize(*straight()),
     ValueError, r"optimize: the result is not finite"),
    ("a path 1e160 m long", lambda: optimizer().optimize(*straight(1e160)),
     ValueError, r"optimize: the result is not finite"),
    ("optimizer iterations 2**31 (beyond int)", lambda: hs.OptimizerSettings(iterations=2**31),
     ValueError, r"OptimizerSettings\.iterations: integer out of range, got 2147483648"),
    ("scenario seed 2**64", lambda: load_scenario(DOORWAY).with_overrides(seed=2**64),
     ScenarioError, r"doorway\.yaml: seed: expected an integer in \[0, 2\*\*64 - 1\]"),
    ("a checkerboard grid of 90 000 cells of 3 mm", lambda: edited_scene(lambda s: setattr(s, "obstacles", hs.ObstacleSet(
        grids=[hs.OccupancyGrid((np.indices((300, 300)).sum(axis=0) % 2 * 100).astype(np.int8), 0.003, (4.0, 1.0))]))),
     ValueError, r"obstacles\.grids\[0\]: the occupied cells merge into more than 20000 rectangles"),
    ("string array", lambda: optimizer().optimize(straight()[0].astype(str), straight()[1]),
     TypeError, r"P must be a real numeric array, got dtype <U"),
    ("datetime array",
     lambda: optimizer().optimize(straight()[0], np.array([datetime.datetime(2020, 1, 1)] * 30, dtype="datetime64[s]")),
     TypeError, r"theta must be a real numeric array, got dtype datetime64"),
    ("complex array", lambda: optimizer().optimize(straight()[0] + 0j, straight()[1]),
     TypeError, r"P must be a real numeric array, got dtype complex128"),
]


@pytest.mark.parametrize("name, call, error, message", API_TABLE, ids=[row[0] for row in API_TABLE])
def test_bad_api_input_raises_a_clear_error(name, call, error, message):
    with pytest.raises(error, match=message):
        call()


# ---- scenario files: ScenarioError, never TypeError / OverflowError / UnicodeDecodeError ----

def _doc():
    return yaml.safe_load(DOORWAY.read_text())


def _write(tmp_path, doc, name="bad.yaml"):
    p = tmp_path / name
    p.write_text(yaml.safe_dump(doc, sort_keys=False))
    return p


def _text(tmp_path, edit):
    p = tmp_path / "bad.yaml"
    p.write_text(edit(DOORWAY.read_text()))
    return p


FILE_TABLE = [
    ("a 400-digit number", lambda t: _text(t, lambda s: s.replace("mass: 10.0", "mass: " + "9" * 400)),
     r"bad\.yaml: object\.mass"),
    ("seed 2**64", lambda t: _text(t, lambda s: s.replace("seed: 0", f"seed: {2**64}")), r"bad\.yaml: seed"),
    ("a count above 2**31", lambda t: _text(t, lambda s: s.replace("points: 30", f"points: {2**31 + 5}")),
     r"bad\.yaml: path\.points"),
    ("iterations above the cap", lambda t: _text(t, lambda s: s.replace("iterations: 30", "iterations: 2147483647")),
     r"bad\.yaml: method\.optimizer\.iterations must be in \[1, 100000\]"),
    ("a non-UTF-8 file", lambda t: (t / "bad.yaml").write_bytes(DOORWAY.read_bytes().replace(
        b"name: doorway", b"name: door\xff\xfeway")) and t / "bad.yaml", r"bad\.yaml: .*UTF-8"),
    ("a directory", lambda t: (t / "bad.yaml").mkdir() or t / "bad.yaml", r"bad\.yaml: .*is a directory"),
    ("a symlink loop", lambda t: os.symlink(t / "bad.yaml", t / "bad.yaml") or t / "bad.yaml",
     r"bad\.yaml: .*(symbolic links|symlink)"),
]


@pytest.mark.parametrize("name, make, message", FILE_TABLE, ids=[row[0] for row in FILE_TABLE])
def test_bad_scenario_file_raises_scenario_error(tmp_path, name, make, message):
    path = make(tmp_path)
    with pytest.raises(ScenarioError, match=message):
        load_scenario(path)


# ---- the command line: exit 2 with a message, never 1 with a traceback ----------------------

def _cli(*args, cwd=None, timeout=120):
    return subprocess.run([sys.executable, "-m", "hyperspring", *map(str, args)], capture_output=True, text=True,
                          cwd=cwd, timeout=timeout)


def _crafted_npz(tmp_path):
    p = tmp_path / "crafted.npz"
    np.savez(p, meta_json=np.array('{"method": "none"}'), pre_object_poses=np.zeros((2, 3)))
    return p


def _start_in_wall(tmp_path):
    doc = _doc()
    doc["start"] = [3.0, 0.0, 0.0]
    return _write(tmp_path, doc, "inwall.yaml")


CLI_TABLE = [
    ("--out names an existing file", lambda t: ["optimize", DOORWAY, "--out", (t / "f").write_text("x") and t / "f"],
     r"--out .*exists and is not a folder"),
    ("--seed -1", lambda t: ["run", DOORWAY, "--seed", "-1", "--out", t / "o"], r"--seed: invalid seed"),
    ("--seed 2**64", lambda t: ["run", DOORWAY, "--seed", str(2**64), "--out", t / "o"], r"--seed: invalid seed"),
    ("--spacing 0", lambda t: ["optimize", DOORWAY, "--spacing", "0", "--out", t / "o"],
     r"--spacing: invalid finite number > 0"),
    ("a crafted .npz", lambda t: ["plot", _crafted_npz(t)], r"crafted\.npz: not a hyperspring result"),
    ("start inside an obstacle (run)", lambda t: ["run", _start_in_wall(t), "--out", t / "o"],
     r"inwall\.yaml: start: the object overlaps a true obstacle"),
    ("start inside an obstacle (optimize)", lambda t: ["optimize", _start_in_wall(t), "--out", t / "o"],
     r"inwall\.yaml: start: the object overlaps a true obstacle"),
]


@pytest.mark.parametrize("name, make_args, message", CLI_TABLE, ids=[row[0] for row in CLI_TABLE])
def test_cli_input_errors_exit_2_with_a_message(tmp_path, name, make_args, message):
    r = _cli(*make_args(tmp_path), cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr
    assert re.search(message, r.stderr), r.stderr
    assert not (tmp_path / "o").exists()  # nothing written before the input was accepted


# ---- settings immutable once validated ------------------------------------------------------

def test_optimizer_settings_cannot_be_changed_after_validation():
    opt = optimizer()
    opt.settings.k = -3.0  # changes a copy only
    assert opt.settings.k == 3.0
    r = opt.optimize(*straight())
    assert np.isfinite(r.P).all() and r.converged in (True, False)


# ---- one Simulator, two threads ---------------------------------------------------------------

def test_one_simulator_from_two_threads_raises_instead_of_aborting():
    # A long run (290 m), so that the two threads overlap; stopped as soon as one is refused.
    long = open_scene(workspace=hs.Workspace(lower=(-3.0, -3.0), upper=(300.0, 3.0), walls=False),
                      goal=(290.0, 0.0, 0.0))
    long.simulation.timeout = 3000.0
    sim = hs.Simulator(long)
    errors, done = [], threading.Event()

    def runner():
        try:
            sim.run()
        except RuntimeError as e:
            errors.append(str(e))
        done.set()

    t = threading.Thread(target=runner)
    t.start()
    while not done.is_set():
        try:
            if not sim.step():
                break
        except RuntimeError as e:
            errors.append(str(e))
            break
    sim.request_stop()
    t.join()
    assert errors and all("in use by another thread" in e for e in errors)


# ---- the certificate's collision_free is a proof ----------------------------------------------

def test_certificate_catches_a_penetration_between_checked_poses():
    R, phi0 = math.hypot(1.0, 0.2), math.atan2(0.2, 1.0)
    theta_mid, r = 0.1 * 25.5 / 51.0, R - 1e-4
    point = [[r * math.cos(phi0 + theta_mid), r * math.sin(phi0 + theta_mid)]]
    c = hs.certify_path([[0, 0, 0], [0, 0, 0.1]], 2.0, 0.4, points=point)
    assert not c.collision_free  # was True: the proof pass finds the penetration between two checks
    assert c.sampled_collision_free  # the old, sampled verdict
    assert c.min_clearance <= 0.0
    assert abs(c.worst_pose[2] - theta_mid) < 1e-3


def test_certificate_proves_a_motion_closer_than_the_sampling_bound():
    c = hs.certify_path([[0, 0, 0], [1, 0, 0]], 2.0, 0.4, points=[[0.5, 0.2005]])
    assert c.collision_free and c.sampled_collision_free
    assert 0.0 < c.clearance_lower_bound <= c.min_clearance
    assert c.min_clearance == pytest.approx(0.0005, abs=1e-9)


# ---- huge coordinates through the CLI (was exit 134) ------------------------------------------

def test_utm_sized_scenario_runs_through_the_cli(tmp_path):
    doc = yaml.safe_load((ROOT / "scenarios" / "paper.yaml").read_text())
    shift = 5e6
    doc["workspace"]["lower"] = [v + shift for v in doc["workspace"]["lower"]]
    doc["workspace"]["upper"] = [v + shift for v in doc["workspace"]["upper"]]
    for key in ("start", "goal"):
        doc[key][0] += shift
        doc[key][1] += shift
    for shape in doc["obstacles"]["boxes"] + doc["obstacles"]["circles"]:
        shape["center"] = [v + shift for v in shape["center"]]
    path = _write(tmp_path, doc, "utm.yaml")
    r = _cli("run", path, "--quick", "--method", "none", "--out", tmp_path / "o", cwd=tmp_path, timeout=300)
    assert r.returncode in (0, 1, 3), r.stderr  # a verdict, not a crash (134) or a usage error
    assert "Traceback" not in r.stderr


# ---- Ctrl-C: every long call ends with KeyboardInterrupt, the CLI with 130 --------------------

LONG_CALLS = {
    "optimize": "opt.optimize(P, th, obs)",
    "optimize_batch": "hs.method.optimize_batch(opt, [(P, th, obs)] * 8, threads=2)",
    "run_batch": "hs.sim.run_batch([long_scene()] * 4, threads=2)",
    "Simulator.run": "hs.Simulator(long_scene()).run()",
    "certify_path": "hs.certify_path([[0, 0, 0], [1e4, 0, 0]], 2.0, 0.4, hs.Obstacles(points=[[0, 5]]),"
                    " hs.CertificateSettings(corner_tolerance=1e-5, max_checks=2 * 10**9))",
}

PRELUDE = """
import math, signal, sys
signal.signal(signal.SIGINT, signal.default_int_handler)  # even if the parent ignores SIGINT
import numpy as np
import hyperspring as hs
opt = hs.SpringPathOptimizer(hs.HyperellipticPotential(2.0, 0.4, robot_distance=1.5),
                             hs.OptimizerSettings(iterations=100000, tolerance=0.0))
n = 2000
rng = np.random.default_rng(0)
P = np.column_stack([0.05 * np.arange(n), 0.05 * rng.standard_normal(n)])
th = 0.1 * rng.standard_normal(n)
obs = np.column_stack([0.05 * np.arange(n), 0.5 + 0.2 * rng.standard_normal(n)])
def long_scene():
    # ~7000 s simulated: seconds of wall time even on an idle machine (the signal comes at 0.3 s)
    s = hs.Scene(workspace=hs.Workspace(lower=(-3.0, -3.0), upper=(3000.0, 3.0), walls=False),
                 start=(0.0, 0.0, 0.0), goal=(2900.0, 0.0, 0.0), method="none")
    s.simulation.timeout = 30000.0
    return s
print("ready", flush=True)
"""


def _interrupt(argv, delay=0.3):
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert proc.stdout.readline().strip() == "ready"
        threading.Event().wait(delay)
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=20)  # before the fix: > 15 s, killed by the timeout
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    return proc.returncode, err


@pytest.mark.parametrize("name", list(LONG_CALLS))
def test_ctrl_c_interrupts_long_calls(name):
    code, err = _interrupt([sys.executable, "-c", PRELUDE + LONG_CALLS[name] + "\nprint('finished')"])
    assert "KeyboardInterrupt" in err, err
    assert code != 0 and code != -signal.SIGABRT


def test_ctrl_c_makes_the_cli_exit_130(tmp_path):
    doc = _doc()
    doc["method"]["optimizer"] = {"k": 3.0, "iterations": 100000, "tolerance": 0.0}
    path = _write(tmp_path, doc, "slow.yaml")
    script = ("import signal, sys\nsignal.signal(signal.SIGINT, signal.default_int_handler)\n"
              "from hyperspring import cli\nprint('ready', flush=True)\n"
              f"sys.exit(cli.main(['optimize', {str(path)!r}, '--spacing', '0.002', '--out', {str(tmp_path / 'o')!r}]))")
    code, err = _interrupt([sys.executable, "-c", script], delay=1.0)
    assert code == 130, err
    assert "hyperspring: interrupted" in err and "Traceback" not in err


# ---- continuous headings on the optimiser's output ---------------------------------------------

def _close_robots_problem(seed):
    """A random problem with the robots close together relative to L and 46-57 iterations
    (the family where 3 of 3000 problems returned a heading jump over pi before the fix)."""
    rng = np.random.default_rng(seed)
    L = rng.uniform(1.0, 3.0)
    H = rng.uniform(0.2, 0.6) * L / 2
    C = rng.uniform(0.05, 0.3) * L
    iterations = int(rng.integers(46, 58))
    n = int(rng.integers(8, 30))
    heading = rng.uniform(-np.pi, np.pi)
    P, th, x = np.zeros((n, 2)), np.zeros(n), rng.uniform(-2, 2, 2)
    for i in range(n):
        P[i], th[i] = x, heading + 0.3 * rng.uniform(-1, 1)
        heading += 0.4 * rng.uniform(-1, 1)
        x = x + rng.uniform(0.05, 0.3) * np.array([np.cos(heading), np.sin(heading)])
    m = int(rng.integers(0, 80))
    obs = P[rng.integers(0, n, m)] + rng.uniform(-1, 1, (m, 2)) * L / 2
    opt = hs.SpringPathOptimizer(hs.HyperellipticPotential(L, H, robot_distance=C),
                                 hs.OptimizerSettings(iterations=iterations))
    return opt, P, np.unwrap(th), obs


@pytest.mark.parametrize("seed", [87, 304, 315])  # found by searching seeds 0-3000 before the fix
def test_optimiser_output_headings_are_continuous_and_accepted_as_input(seed):
    opt, P, th, obs = _close_robots_problem(seed)
    r = opt.optimize(P, th, obs)
    assert np.max(np.abs(np.diff(r.theta))) <= math.pi  # was a jump of about -3.25 rad
    assert r.theta[0] == th[0]
    assert abs(math.remainder(r.theta[-1] - th[-1], 2 * math.pi)) < 1e-12  # the same goal pose
    C = opt.potential.robot_distance
    assert np.allclose(r.Q, r.P + C * np.column_stack([np.cos(r.theta), np.sin(r.theta)]), atol=1e-9)
    opt.optimize(r.P, r.theta, obs)  # the optimiser accepts its own output (raised "theta must be continuous")
