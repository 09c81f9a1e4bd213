"""Fuzz targets (docs/reliability.md, "Fuzzing"): each takes the fuzzer's bytes and drives one
entry point of hyperspring, through the Python package and its C++ bindings.

The invariant every target checks: the only allowed outcomes are a result whose numbers are
finite, or one of the documented exception types (``ALLOWED``: ValueError and its subclasses
ScenarioError and FamilyError, NoPathError, FileNotFoundError for a map file named by the input).
Anything else is a finding: a crash of the process, another exception type, a non-finite
number in a result (raised here as ``FuzzFinding``), or an input running longer than the
runner's per-input timeout.
"""
from __future__ import annotations

import math
import os
import tempfile
from pathlib import Path

import numpy as np

import hyperspring as hs
from hyperspring.evaluation import families
from hyperspring.yaml_limits import safe_load
from fuzz_common import FuzzFinding, Reader  # noqa: F401 - re-exported for the corpus test

SCENARIOS = Path(__file__).resolve().parent.parent / "scenarios"
ALLOWED = (ValueError, hs.planning.NoPathError, FileNotFoundError)


# HYPERSPRING_FUZZ_TOLERATE_NONFINITE=1: a non-finite result is printed, not raised (for bisecting
# crashes only). Unset -- as in CI -- a non-finite result is a finding.
TOLERATE_NONFINITE = os.environ.get("HYPERSPRING_FUZZ_TOLERATE_NONFINITE") == "1"
_reported = set()


def _finite(name: str, *values) -> None:
    for v in values:
        a = np.asarray(v, dtype=float)
        if not np.all(np.isfinite(a)):
            if TOLERATE_NONFINITE:
                if name not in _reported:
                    _reported.add(name)
                    print(f"[fuzz] known finding (tolerated): {name}: non-finite value {a.ravel()[:4]}", flush=True)
                return
            raise FuzzFinding(f"{name}: non-finite value in the result: {a.ravel()[:8]}")


def _text(data: bytes) -> str:
    return data.decode("utf-8", errors="replace")


# ---- loaders -------------------------------------------------------------------------------

def scenario_yaml(data: bytes) -> None:
    """A scenario file's text through the C++ loader (hs.io.parse_scenario_text), then Scene.validate."""
    try:
        sc = hs.io.parse_scenario_text(_text(data), "fuzz.yaml", os.fspath(SCENARIOS))
        scene = sc.build_scene("hyperelliptic")
    except ALLOWED:
        return
    _finite("scene.start", scene.start, scene.goal)


def family_yaml(data: bytes) -> None:
    """A family file's text through the bounded YAML reader and parse_family."""
    try:
        raw = safe_load(_text(data))
    except Exception as e:  # noqa: BLE001 - YAML errors are documented as FamilyError by load_family
        import yaml
        if isinstance(e, yaml.YAMLError):
            return
        raise
    try:
        fam = families.parse_family(raw, source="fuzz.yaml", base_dir=SCENARIOS / "families")
    except ALLOWED:
        return
    _finite("family.seed", float(fam.seed))


def map_yaml(data: bytes) -> None:
    """A ROS map YAML (and a tiny PGM beside it) through the C++ map reader."""
    with tempfile.TemporaryDirectory() as d:
        (Path(d) / "m.pgm").write_bytes(b"P5\n4 3\n255\n" + bytes([0, 255, 205, 0] * 3))
        y = Path(d) / "m.yaml"
        y.write_bytes(data)
        try:
            grid = hs.maps.load_ros_map(os.fspath(y))
        except ALLOWED:
            return
        _finite("map.origin", grid.origin, grid.resolution)


def profile_yaml(data: bytes) -> None:
    """A coefficient profile's text through the C++ profile loader (hs.io.parse_profile_text)."""
    try:
        prof = hs.io.parse_profile_text(_text(data), "fuzz.yaml")
    except ALLOWED:
        return
    values = [v for section in prof.coefficients.values() if isinstance(section, dict) for v in section.values()
              if isinstance(v, (int, float)) and not isinstance(v, bool)]
    _finite("profile.coefficients", *values)


def bag(data: bytes) -> None:
    """An MCAP bag's bytes through the bag reader (CRCs checked): the path and the scans of /plan, /scan."""
    try:
        from hyperspring.ros import read_path, read_scan_points
    except ImportError:
        return
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "fuzz.mcap"
        path.write_bytes(data)
        try:
            poses, _ = read_path(path, "/plan")
        except ALLOWED:
            return
        _finite("bag.path", poses)
        try:
            points, _ = read_scan_points(path, "/scan", "map", scan_pose=(0.0, 0.0, 0.0))
        except ALLOWED:
            return
        _finite("bag.scan", points)


# ---- numerical API -------------------------------------------------------------------------

def potential(data: bytes) -> None:
    r = Reader(data)
    try:
        pot = hs.HyperellipticPotential(r.real(0.01, 5), r.real(0.01, 2), n=r.real(1, 40), B=r.real(0, 1),
                                        d_max=r.real(0, 3), d_min=r.real(0, 3))
        pts = r.array(1 + r.count(6), 2, -5, 5)
        v, g = pot.value(pts), pot.gradient(pts)
    except ALLOWED:
        return
    _finite("potential.value", v)
    _finite("potential.gradient", g)


def optimizer(data: bytes) -> None:
    r = Reader(data)
    try:
        pot = hs.HyperellipticPotential(r.real(0.2, 4), r.real(0.1, 1))
        st = hs.OptimizerSettings()
        st.k = r.real(1e-3, 10)
        st.iterations = 1 + r.count(60)
        st.max_step = r.real(1e-3, 1)
        n = 2 + r.count(10)
        P = np.cumsum(r.array(n, 2, -0.5, 0.5), axis=0)
        theta = np.cumsum(r.array(n, 1, -0.3, 0.3)[:, 0])
        obs = r.array(r.count(12), 2, -3, 3)
        res = hs.SpringPathOptimizer(pot, st).optimize(P, theta, obs)
    except ALLOWED:
        return
    _finite("optimizer.P", res.P)
    _finite("optimizer.Q", res.Q)
    _finite("optimizer.object_poses", res.object_poses)
    th = np.asarray(res.object_poses)[:, 2]
    if th.size > 1 and np.max(np.abs(np.diff(th))) > math.pi:
        raise FuzzFinding(f"optimizer: heading jump over pi between neighbours: {np.diff(th)}")


def certificate(data: bytes) -> None:
    r = Reader(data)
    try:
        n = 1 + r.count(8)
        poses = np.column_stack([np.cumsum(r.array(n, 2, -0.5, 0.5), axis=0), r.array(n, 1, -4, 4)])
        circles = [hs.Circle(r.array(1, 2, -3, 3)[0], r.real(0.01, 1)) for _ in range(r.count(3))]
        polys = [hs.ConvexPolygon(r.array(3 + r.count(3), 2, -3, 3)) for _ in range(r.count(2))]
        obs = hs.Obstacles(points=r.array(r.count(6), 2, -3, 3), polygons=polys, circles=circles)
        c = hs.certify_path(poses, r.real(0.05, 3), r.real(0.05, 1), obs)
    except ALLOWED:
        return
    # +inf is the clearance of a path with no obstacles at all; NaN or -inf is a finding.
    _finite("certificate.min_clearance", 0.0 if c.min_clearance == math.inf else c.min_clearance)
    if c.collision_free and c.min_clearance <= 0:
        raise FuzzFinding(f"certificate: collision_free with min_clearance {c.min_clearance}")


def planner(data: bytes) -> None:
    r = Reader(data)
    try:
        rows, cols = 2 + r.count(14), 2 + r.count(14)
        cells = np.array([[100 if r.byte() % 5 == 0 else 0 for _ in range(cols)] for _ in range(rows)], dtype=np.int8)
        grid = hs.OccupancyGrid(cells, r.real(0.01, 0.5), r.array(1, 2, -2, 2)[0])
        st = hs.PlannerSettings()
        st.clearance = r.real(0.0, 0.3)
        res = hs.plan_path(grid, r.array(1, 2, -2, 4)[0], r.array(1, 2, -2, 4)[0], st)
    except ALLOWED:
        return
    _finite("planner.path", res.path, res.length)


def scene(data: bytes) -> None:
    """Scene fields from the bytes through Scene.validate and, for a valid scene, a short simulated run."""
    r = Reader(data)
    s = hs.Scene()
    try:
        s.start = np.array([r.real(-2, 8), r.real(-2, 8), r.real(-4, 4)])
        s.goal = np.array([r.real(-2, 8), r.real(-2, 8), r.real(-4, 4)])
        s.object.length, s.object.width = r.real(0.1, 4), r.real(0.05, 1)
        s.laser.beams = 1 + r.count(90)
        s.laser.range_max = r.real(0.1, 10)
        s.simulation.timeout = r.real(0.05, 0.5)
        s.validate()
        # A validated scene may still be refused by the run with a clear ValueError (e.g. a goal
        # heading 1e300 rad from the start heading, found by this target: the preplanned path's
        # heading rule names it); anything else, or a non-finite result, is a finding.
        res = hs.sim.simulate(s)
    except ALLOWED:
        return
    _finite("simulate", res.time, res.path_length)


TARGETS = {f.__name__: f for f in (scenario_yaml, family_yaml, map_yaml, profile_yaml, bag, potential, optimizer,
                                     certificate, planner, scene)}

# the ROS node's message handlers and params files (fuzz/ros_targets.py; they need the ros2 extra)
import ros_targets  # noqa: E402

TARGETS.update(ros_targets.TARGETS)
