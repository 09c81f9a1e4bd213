"""The C++ optimiser against benchmarks/numpy_reference.py, an independent
vectorised NumPy re-implementation of the same algorithm (springs, safeguards,
backtracking, lever rule, normalisation): they must agree to 1e-9 on the
doorway problem of the benchmarks (paper configuration, both obstacle models)
and on random cases (both orders, all normalisations).

Where the iteration itself amplifies rounding, agreement to 1e-9 is not a
property of the code but of the input, so those runs are not compared at full
length: point-major on the doorway parks the object on the d = d_min cut-off,
where the push is discontinuous (measured: 2e-14 after 1 iteration, 1e-8 after
2, 1e-3 after 30), and the un-normalised `sum` of hundreds of pushes makes
each update expansive (3e-8 after 30 iterations, seed 0). Both are compared
over a few iterations only."""
import importlib.util
import pathlib

import numpy as np
import pytest

import hyperspring as hs

_path = pathlib.Path(__file__).resolve().parent.parent / "benchmarks" / "numpy_reference.py"
_spec = importlib.util.spec_from_file_location("numpy_reference", _path)
ref = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(ref)

TOL = 1e-9


def cpp(geometry, obstacles, P, theta, *, n=10.0, normalization="active", **settings):
    pot = hs.HyperellipticPotential(geometry["length"], geometry["width"], s1=geometry["s1"], s2=geometry["s2"], n=n,
                                    normalization=getattr(hs.method.Normalization, normalization))
    kw = dict(settings)
    if "order" in kw:
        kw["order"] = getattr(hs.method.IterationOrder, kw["order"])
    return hs.SpringPathOptimizer(pot, hs.OptimizerSettings(**kw)).optimize(P, theta, obstacles)


def check(geometry, obstacles, P, theta, **kw):
    r = cpp(geometry, obstacles, P, theta, **kw)
    n = ref.Reference(**geometry, **kw).optimize(P, theta, obstacles)
    np.testing.assert_allclose(r.P, n["P"], rtol=0, atol=TOL)
    np.testing.assert_allclose(r.theta, n["theta"], rtol=0, atol=TOL)
    np.testing.assert_allclose(r.Q, n["Q"], rtol=0, atol=TOL)
    np.testing.assert_allclose(r.repulsion, n["repulsion"], rtol=0, atol=TOL)
    np.testing.assert_allclose(r.min_distance, n["min_distance"], rtol=0, atol=TOL)
    assert r.updates == n["updates"] and r.sweeps == n["sweeps"] and r.converged == n["converged"]
    assert r.active_points == n["active_points"]
    assert r.spring_energy == pytest.approx(n["spring_energy"], rel=1e-9, abs=1e-15)
    return r, n


@pytest.mark.parametrize("model", ["hyperelliptic", "compression_spring"])
def test_doorway_agrees(model):
    P, theta, obstacles, geometry = ref.doorway_problem()
    assert len(obstacles) > 1500
    r, _ = check(geometry, obstacles, P, theta, model=model)  # the paper's configuration: 30 sweeps
    assert r.sweeps == 30 and np.abs(r.P - P).max() > 0.05  # the obstacles really moved the path


@pytest.mark.parametrize("model", ["hyperelliptic", "compression_spring"])
def test_doorway_point_major_agrees_over_its_first_iteration(model):
    P, theta, obstacles, geometry = ref.doorway_problem()
    check(geometry, obstacles, P, theta, model=model, order="point_major", iterations=1)


def test_doorway_scan_matches_the_benchmark_scene():
    # bench_scene.hpp casts the same beams: 1597 returns of 2000 beams
    assert len(ref.doorway_problem()[2]) == 1597


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("normalization", ["active", "all_points", "sum"])
def test_random_cases_agree(seed, normalization):
    rng = np.random.default_rng(seed)
    n_pts = int(rng.integers(5, 25))
    heading = rng.uniform(-np.pi, np.pi)
    x = rng.uniform(-3, 3, 2)
    P, th = [], []
    for _ in range(n_pts):
        P.append(x.copy())
        th.append(heading + rng.uniform(-0.3, 0.3))
        heading += rng.uniform(-0.4, 0.4)
        x = x + rng.uniform(0.1, 0.5) * np.array([np.cos(heading), np.sin(heading)])
    P, th = np.array(P), np.array(th)
    obstacles = P[rng.integers(0, n_pts, 300)] + rng.uniform(-1.5, 1.5, (300, 2))
    length = rng.uniform(1.0, 2.5)
    geometry = dict(length=length, width=rng.uniform(0.2, 0.6), s1=-0.35 * length, s2=0.4 * length)
    n = [10.0, 3.7, 1.0, 25.0][seed]
    iterations = int(rng.integers(5, 40)) if normalization != "sum" else 3
    check(geometry, obstacles, P, th, n=n, normalization=normalization,
          order=["sweep_major", "point_major"][seed % 2], iterations=iterations)
