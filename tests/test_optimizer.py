"""SpringPathOptimizer from Python: property tests of the invariants, fixed
points, energy descent, the baseline model and bad input."""
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import hyperspring as hs

C = 1.5


def make_opt(**kw):
    return hs.SpringPathOptimizer(hs.HyperellipticPotential(2.0, 0.5, robot_distance=C), hs.OptimizerSettings(**kw))


def random_path(rng, n):
    heading = rng.uniform(-np.pi, np.pi)
    x = rng.uniform(-5, 5, size=2)
    P, th = [], []
    for _ in range(n):
        P.append(x.copy())
        th.append(heading + rng.uniform(-0.3, 0.3))
        heading += rng.uniform(-0.4, 0.4)
        x += rng.uniform(0.1, 0.5) * np.array([np.cos(heading), np.sin(heading)])
    return np.array(P), np.array(th)


@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 2**31),
    n=st.integers(2, 40),
    model=st.sampled_from(["hyperelliptic", "compression_spring", "none"]),
    order=st.sampled_from([hs.method.IterationOrder.sweep_major, hs.method.IterationOrder.point_major]),
    m=st.integers(0, 300),
)
def test_invariants(seed, n, model, order, m):
    rng = np.random.default_rng(seed)
    P, th = random_path(rng, n)
    obs = P[rng.integers(0, n, size=m)] + rng.uniform(-1.5, 1.5, size=(m, 2))
    r = make_opt(model=model, order=order).optimize(P, th, obs)
    assert r.P[0].tobytes() == P[0].tobytes() and r.P[-1].tobytes() == P[-1].tobytes()
    assert r.theta[0].tobytes() == th[0].tobytes() and r.theta[-1].tobytes() == th[-1].tobytes()
    for a in (r.P, r.Q, r.theta, r.object_poses, r.repulsion):
        assert np.all(np.isfinite(a))
    np.testing.assert_allclose(np.linalg.norm(r.Q - r.P, axis=1), C, rtol=1e-9)
    assert np.all(np.abs(np.diff(r.theta)) <= math.pi)
    centre = r.P + 0.75 * np.c_[np.cos(r.theta), np.sin(r.theta)]
    np.testing.assert_allclose(r.object_poses[:, :2], centre, atol=1e-12)


def test_straight_path_is_a_fixed_point():
    P = np.c_[np.linspace(0, 6, 30), np.zeros(30)]
    r = make_opt().optimize(P, np.zeros(30), np.zeros((0, 2)))
    np.testing.assert_allclose(r.P, P, atol=1e-12)
    assert r.converged and r.spring_energy < 1e-20


def test_zigzag_at_rest_lengths_stays_put():
    P = np.c_[0.4 * np.arange(12), 0.3 * (np.arange(12) % 2)]
    th = 0.2 * np.sin(np.arange(12))
    r = make_opt().optimize(P, th)
    np.testing.assert_allclose(r.P, P, atol=1e-12)
    np.testing.assert_allclose(r.theta, th, atol=1e-12)


def test_stretched_path_shortens_with_energy_never_rising():
    i = np.arange(20)
    P = np.c_[0.3 * i, 0.8 * np.sin(0.5 * i)]
    th = np.full(20, 0.1)
    rest = np.full(19, 0.7 * np.linalg.norm(P[-1] - P[0]) / 19)
    energies = [make_opt(iterations=k, tolerance=0.0).optimize(P, th, rest_lengths_p=rest, rest_lengths_q=rest).spring_energy
                for k in range(1, 31)]
    assert all(b <= a * (1 + 1e-12) for a, b in zip(energies, energies[1:]))
    r = make_opt().optimize(P, th, rest_lengths_p=rest, rest_lengths_q=rest)
    length = lambda X: np.linalg.norm(np.diff(X, axis=0), axis=1).sum()  # noqa: E731
    assert length(r.P) < 0.9 * length(P)


@pytest.mark.parametrize("case", ["rest", "compressed", "coincident"])
def test_hessian_safeguards(case):
    P = np.c_[np.linspace(0, 3, 10), np.zeros(10)]
    rest = np.full(9, 3.0 / 9)
    if case == "rest":
        P[4, 1] = 1e-9
    elif case == "compressed":
        P[1:9, 1] = 0.05 * (np.arange(1, 9) % 2)
        rest = 2 * rest
    else:
        P[2] = P[1]
        P[6] = P[7] = P[5]
    prev = math.inf
    for k in range(1, 16):
        r = make_opt(iterations=k, tolerance=0.0).optimize(P, np.zeros(10), rest_lengths_p=rest, rest_lengths_q=rest)
        assert np.all(np.isfinite(r.P)) and np.all(np.isfinite(r.theta))
        assert r.spring_energy <= prev * (1 + 1e-12)
        prev = r.spring_energy


def test_models_differ_and_none_ignores_obstacles():
    P = np.c_[np.linspace(0, 6, 15), np.zeros(15)]
    obs = np.array([[3.0, 0.4], [3.5, -0.45], [2.0, 0.3]])
    none = make_opt(model="none").optimize(P, np.zeros(15), obs)
    np.testing.assert_allclose(none.P, P, atol=1e-12)
    # model none has no push, so its diagnostics report none (they used to be the potential's)
    assert math.isinf(none.smallest_distance) and none.active_points == 0 and not none.repulsion.any()
    hyper = make_opt().optimize(P, np.zeros(15), obs)
    base = make_opt(model="compression_spring").optimize(P, np.zeros(15), obs)
    assert np.abs(hyper.P - P).max() > 1e-3
    assert np.abs(base.P - hyper.P).max() > 1e-4


def test_result_fields():
    P = np.c_[np.linspace(0, 6, 10), np.zeros(10)]
    r = make_opt().optimize(P, np.zeros(10), np.array([[3.0, 0.45]]))
    assert r.P.shape == (10, 2) and r.Q.shape == (10, 2) and r.theta.shape == (10,)
    assert r.object_poses.shape == (10, 3) and r.repulsion.shape == (10, 2) and r.min_distance.shape == (10,)
    assert r.updates > 0 and r.sweeps >= 1 and r.active_points >= 1
    assert r.smallest_distance == r.min_distance.min()
    assert "OptimizerResult" in repr(r)


def test_bad_input():
    opt = make_opt()
    P = np.c_[np.linspace(0, 2, 5), np.zeros(5)]
    th = np.zeros(5)
    with pytest.raises(ValueError, match=r"P must be N×2 with N >= 2, got 1×2"):
        opt.optimize(P[:1], th[:1])
    with pytest.raises(ValueError, match=r"P must have shape \(N, 2\), got \(5, 3\)"):
        opt.optimize(np.zeros((5, 3)), th)
    with pytest.raises(ValueError, match="theta must have one entry per pathway point"):
        opt.optimize(P, th[:4])
    with pytest.raises(ValueError, match="P must be finite"):
        opt.optimize(np.where(P == P[2], np.nan, P), th)
    with pytest.raises(ValueError, match="theta must be finite"):
        opt.optimize(P, np.array([0, 0, np.nan, 0, 0.0]))
    with pytest.raises(ValueError, match="obstacles must be finite"):
        opt.optimize(P, th, np.array([[np.inf, 0.0]]))
    with pytest.raises(ValueError, match=r"obstacles must have shape \(N, 2\)"):
        opt.optimize(P, th, np.zeros(3))
    with pytest.raises(ValueError, match="theta must be continuous"):
        opt.optimize(P, np.array([0, 0, 4.0, 0, 0]))
    with pytest.raises(ValueError, match="rest_lengths_p must have N − 1 = 4 entries"):
        opt.optimize(P, th, rest_lengths_p=np.ones(3))
    with pytest.raises(ValueError, match="k must be finite and > 0, got 0"):
        hs.OptimizerSettings(k=0.0)
    with pytest.raises(ValueError, match="k must be finite and > 0, got -1"):
        hs.OptimizerSettings(k=-1.0)
    with pytest.raises(ValueError, match=r"iterations must be in \[1, 100000\], got 0"):
        hs.OptimizerSettings(iterations=0)
    with pytest.raises(ValueError, match="robot_distance must be finite and > 0, got 0"):
        hs.HyperellipticPotential(2.0, 0.5, robot_distance=0.0)
    s = hs.OptimizerSettings()
    s.k = float("nan")  # fields are writable: the optimizer validates on construction
    with pytest.raises(ValueError, match="k must be finite and > 0, got nan"):
        hs.SpringPathOptimizer(hs.HyperellipticPotential(2.0, 0.5), s)


def test_settings_share_one_style_keywords_defaults_repr():
    for cls, field in ((hs.OptimizerSettings, "k"), (hs.PlannerSettings, "clearance"), (hs.CertificateSettings, "corner_tolerance")):
        default = cls()
        assert getattr(cls(**{field: 0.5}), field) == 0.5
        assert repr(default).startswith(cls.__name__ + "(") and field + "=" in repr(default)
        with pytest.raises(TypeError, match="unexpected keyword argument 'bogus'"):
            cls(bogus=1)


def test_the_model_is_selected_by_registered_name_and_parameters_are_checked():
    pot = hs.HyperellipticPotential(2.0, 0.5, robot_distance=1.5)
    P = np.array([[0.0, 0.0], [2.5, 0.0], [5.0, 0.0]])
    obs = np.array([[2.5, 0.3]])
    by_name = hs.SpringPathOptimizer(pot, hs.OptimizerSettings(model="none")).optimize(P, np.zeros(3), obs)
    assert by_name.active_points == 0
    assert "none" in hs.method.obstacle_model_names()
    assert hs.OptimizerSettings(model=hs.method.ObstacleModel.adaptive).model == "adaptive"  # a built-in's value
    assert "model_name" not in {f["name"] for f in hs._core.fields(hs.OptimizerSettings)}  # one selector
    with pytest.raises(ValueError, match="model must be one of hyperelliptic, compression_spring, none"):
        hs.OptimizerSettings(model="potential")
    with pytest.raises(ValueError, match="'gain' is not a parameter of model hyperelliptic"):
        hs.OptimizerSettings(model_parameters={"gain": 1.0})
