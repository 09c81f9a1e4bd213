"""The `adaptive` method from Python: hs.correct_path, the settings struct, the
formation certificate, and selection by name in scenario files, the CLI and the harness."""
import numpy as np
import pytest

import hyperspring as hs
from hyperspring.scenario import load_scenario

L, H, C = 2.0, 0.4, 1.5


def _straight(n=30):
    P = np.column_stack([np.linspace(-0.75, 7.25, n), np.zeros(n)])
    return P, np.zeros(n)


def _box(x0, y0, x1, y1, step=0.02):
    xs, ys = np.arange(x0, x1 + 1e-9, step), np.arange(y0, y1 + 1e-9, step)
    return np.vstack([np.column_stack([xs, np.full_like(xs, y0)]), np.column_stack([xs, np.full_like(xs, y1)]),
                      np.column_stack([np.full_like(ys, x0), ys]), np.column_stack([np.full_like(ys, x1), ys])])


def test_correct_path_adaptive_reports_its_attempts_and_certifies():
    pot = hs.HyperellipticPotential(L, H, robot_distance=C)
    P, theta = _straight()
    pts = _box(3.5, 0.1, 4.3, 0.9)  # 0.1 m into the object's band
    s = hs.OptimizerSettings()
    s.adaptive.time_budget = 10.0  # attempts, not the clock, bound the test
    r = hs.correct_path(pot, P, theta, pts, method="adaptive", settings=s)
    assert r.object_poses.shape == (30, 3) and r.P.shape == (30, 2) and r.Q.shape == (30, 2)
    assert [a.kind for a in r.attempts][:2] == ["unchanged", "rule"]
    assert r.certified_attempt >= 1 and r.attempts[r.certified_attempt].certified
    obstacles = hs.Obstacles()
    obstacles.points = pts
    cert = hs.geometry.certify_formation(r.object_poses, L, H, -0.75, 0.75, 0.2, obstacles)
    assert cert.collision_free
    assert s.model == "hyperelliptic"  # the caller's settings are not modified
    h = hs.correct_path(pot, P, theta, pts, method="hyperelliptic")
    assert len(h.attempts) == 0 and h.certified_attempt == -1


def test_an_attempt_ends_at_its_first_certified_checkpoint():
    pot = hs.HyperellipticPotential(L, H, robot_distance=C)
    P, theta = _straight()
    pts = _box(3.5, 0.1, 4.3, 0.9)
    runs = {}
    for every in (10, 0):
        s = hs.OptimizerSettings(adaptive=hs.AdaptiveSettings(time_budget=10.0, check_every=every))
        runs[every] = hs.correct_path(pot, P, theta, pts, method="adaptive", settings=s)
    a, b = runs[10], runs[0]
    assert a.certified_attempt == b.certified_attempt >= 1
    ra, rb = a.attempts[a.certified_attempt], b.attempts[b.certified_attempt]
    assert rb.sweeps == rb.iterations and ra.sweeps < ra.iterations and ra.sweeps % 10 == 0
    assert a.attempts[0].sweeps == 0  # "unchanged": no optimiser run
    assert np.linalg.norm(a.P - P) < np.linalg.norm(b.P - P)  # stopped earlier, nearer the given path
    with pytest.raises(ValueError, match="adaptive.check_every must be >= 0"):
        hs.OptimizerSettings(adaptive=hs.AdaptiveSettings(check_every=-1))


def test_correct_path_rejects_unknown_method_and_bad_settings():
    pot = hs.HyperellipticPotential(L, H, robot_distance=C)
    P, theta = _straight()
    with pytest.raises(ValueError, match="method must be one of"):
        hs.correct_path(pot, P, theta, np.zeros((0, 2)), method="magic")
    with pytest.raises(ValueError, match="adaptive.proximity_power"):
        hs.OptimizerSettings(adaptive=hs.AdaptiveSettings(proximity_power=9.0))


def test_adaptive_is_a_scenario_method():
    sc = load_scenario("scenarios/doorway.yaml").with_overrides(method="adaptive")
    assert sc.method == "adaptive"
    s = sc.optimizer_settings()
    assert s.model == "adaptive"
    assert s.adaptive.robot_radius == pytest.approx(sc.robots["radius"])
    assert sc.scene().optimizer.model == "adaptive"
