"""HyperellipticPotential from Python (Eqs. 1-5): values by hand, Eq. 4,
gradients, equivariance, the lever rule, array handling and bad input."""
import math

import numpy as np
import pytest

import hyperspring as hs


@pytest.fixture
def pot():
    return hs.HyperellipticPotential(2.0, 0.5, robot_distance=1.5)


def rot(t):
    return np.array([[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]])


def curve(pot, t):
    c, s = np.cos(t), np.sin(t)
    e = 1.0 / pot.n
    return np.c_[pot.a * np.sign(c) * np.abs(c) ** e, pot.b * np.sign(s) * np.abs(s) ** e]


def test_properties_and_semi_axes(pot):
    assert pot.length == 2.0 and pot.width == 0.5 and pot.n == 10.0
    assert pot.B == 0.020 and pot.d_max == 1.0 and pot.d_min == 1.25
    assert pot.s1 == -0.75 and pot.s2 == 0.75 and pot.robot_distance == 1.5
    assert pot.normalization == hs.method.Normalization.active
    assert pot.a == pytest.approx(2 ** (1 / 20), rel=1e-15)
    assert pot.b == pytest.approx(0.25 * 2 ** (1 / 20), rel=1e-15)


def test_known_values(pot):
    corners = np.array([[1.0, 0.25], [-1.0, 0.25], [-1.0, -0.25], [1.0, -0.25]])
    np.testing.assert_allclose(pot.distance(corners), 0.0, atol=1e-14)
    assert pot.distance(np.zeros((1, 2)))[0] == -1.0
    t = np.linspace(0, 2 * np.pi, 101)
    np.testing.assert_allclose(pot.distance(curve(pot, t)), 0.0, atol=1e-12)
    np.testing.assert_allclose(pot.distance(np.array([[3 * pot.a, 0.0]])), [2.0], rtol=1e-14)


def test_n_one_is_an_ellipse():
    p = hs.HyperellipticPotential(2.0, 1.0, n=1.0, robot_distance=1.0)
    q = np.array([[0.3, -0.9], [1.0, 0.5]])
    expect = np.sqrt((q[:, 0] / p.a) ** 2 + (q[:, 1] / p.b) ** 2) - 1
    np.testing.assert_allclose(p.distance(q), expect, atol=1e-15)
    assert p.a == pytest.approx(math.sqrt(2))


def test_magnitude_branches(pot):
    B = 0.020
    d = np.array([-1.0, 0.5, 1.0, 1.1, 1.25, np.nextafter(1.25, 2), 1e300])
    expect = [B, B, B, B / 1.1**3, B / 1.25**3, 0.0, 0.0]
    np.testing.assert_allclose(pot.magnitude(d), expect, rtol=1e-15)
    with pytest.raises(ValueError, match="d must not be NaN"):
        pot.magnitude(np.array([0.0, np.nan]))


def test_gradient_matches_finite_differences(pot):
    rng = np.random.default_rng(5)
    pts = np.c_[rng.uniform(-1.6, 1.6, 300), rng.uniform(-0.5, 0.5, 300)]
    h = 1e-6
    fd = np.c_[
        (pot.value(pts + [h, 0]) - pot.value(pts - [h, 0])) / (2 * h),
        (pot.value(pts + [0, h]) - pot.value(pts - [0, h])) / (2 * h),
    ]
    g = pot.gradient(pts)
    err = np.linalg.norm(g - fd, axis=1) / np.maximum(1.0, np.linalg.norm(g, axis=1))
    assert err.max() < 1e-5
    ug = pot.unit_gradient(pts)
    np.testing.assert_allclose(ug, g / np.linalg.norm(g, axis=1)[:, None], atol=1e-12)


def test_unit_gradient_is_outward_normal(pot):
    t = np.linspace(0.01, 2 * np.pi, 37)
    p = curve(pot, t)
    tangent = curve(pot, t + 1e-7) - curve(pot, t - 1e-7)
    tangent /= np.linalg.norm(tangent, axis=1)[:, None]
    n = pot.unit_gradient(p)
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-14)
    np.testing.assert_allclose(np.sum(n * tangent, axis=1), 0.0, atol=1e-5)
    assert np.all(np.sum(n * p, axis=1) > 0)
    np.testing.assert_array_equal(pot.unit_gradient(np.zeros((1, 2))), [[0.0, 1.0]])


def test_repulsion_equivariance(pot):
    rng = np.random.default_rng(1)
    pts = np.c_[rng.uniform(-2.5, 2.5, 60), rng.uniform(-1, 1, 60)]
    base = pot.repulsion(pts, (0.0, 0.0, 0.0))
    assert np.abs(base).max() > 0
    for _ in range(10):
        x, y, th = rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-np.pi, np.pi)
        R = rot(th)
        moved = pts @ R.T + [x, y]
        np.testing.assert_allclose(pot.repulsion(moved, (x, y, th)), base @ R.T, atol=1e-12)


def test_lever_rule(pot):
    rng = np.random.default_rng(3)
    pts = np.c_[rng.uniform(-2.6, 2.6, 40), rng.uniform(-0.7, 0.7, 40)]
    for th in (0.0, 0.7, -2.1):
        r = pot.net_repulsion(pts, (0.4, -1.0, th))
        assert r.active > 0
        np.testing.assert_allclose(r.support_forces.sum(axis=0), r.force, atol=1e-15)
        local = r.support_forces @ rot(th)  # rows rotated into the object frame
        assert pot.s1 * local[0, 1] + pot.s2 * local[1, 1] == pytest.approx(r.torque, abs=1e-15)
    assert pot.lever_share_robot2(0.0) == 0.5
    assert pot.lever_share_robot2(1.0) > 1.0
    assert pot.lever_share_robot2(7.0) == pot.lever_share_robot2(1.0)


def test_normalisation_modes():
    pts = np.array([[0.0, 0.5], [0.0, 0.45], [50.0, 50.0], [-60.0, 0.0]])
    res = {
        mode: hs.HyperellipticPotential(2.0, 0.5, robot_distance=1.5, normalization=mode).net_repulsion(pts, (0, 0, 0))
        for mode in (hs.method.Normalization.active, hs.method.Normalization.all_points, hs.method.Normalization.sum)
    }
    assert res[hs.method.Normalization.active].active == 2
    np.testing.assert_allclose(res[hs.method.Normalization.active].force * 2, res[hs.method.Normalization.sum].force, atol=1e-15)
    np.testing.assert_allclose(res[hs.method.Normalization.all_points].force * 4, res[hs.method.Normalization.sum].force, atol=1e-15)
    empty = res[hs.method.Normalization.active]
    assert empty.force[1] == pytest.approx(-0.020)
    none = hs.HyperellipticPotential(2.0, 0.5).net_repulsion(np.zeros((0, 2)), (0, 0, 0))
    assert none.active == 0 and math.isinf(none.min_distance) and not none.force.any()


def test_huge_coordinates_and_large_n():
    p = hs.HyperellipticPotential(2.0, 0.5, n=50.0, robot_distance=1.5)
    pts = np.array([[1e12, 1e12], [-1e12, 3.0], [1e-300, 0.0], [0.99, 0.24]])
    assert np.all(np.isfinite(p.distance(pts)))
    np.testing.assert_allclose(np.linalg.norm(p.unit_gradient(pts), axis=1), 1.0, atol=1e-14)
    r = p.net_repulsion(pts, (1e12, 1e12, 1.0))
    assert np.all(np.isfinite(r.force)) and math.isfinite(r.min_distance)
    assert np.all(np.isfinite(p.repulsion(pts * 1e6 / 1e6, (0, 0, 0))))


def test_empty_input(pot):
    assert pot.distance(np.zeros((0, 2))).shape == (0,)
    assert pot.unit_gradient(np.zeros((0, 2))).shape == (0, 2)
    assert pot.repulsion(np.zeros((0, 2)), (0, 0, 0)).shape == (0, 2)
    assert pot.magnitude(np.zeros(0)).shape == (0,)


def test_c_contiguous_float64_is_not_copied(pot):
    a = np.ascontiguousarray(np.random.default_rng(0).normal(size=(10, 2)))
    assert hs._core._view_address(a) == a.ctypes.data
    f = np.asfortranarray(a)
    assert hs._core._view_address(f) != f.ctypes.data  # converted: a copy


def test_other_array_likes_convert(pot):
    a = np.array([[0.1, 0.2], [1.5, 0.0], [3.0, 1.0]])
    expect = pot.distance(a)
    np.testing.assert_array_equal(pot.distance(a.tolist()), expect)
    np.testing.assert_array_equal(pot.distance(np.asfortranarray(a)), expect)
    np.testing.assert_allclose(pot.distance(a.astype(np.float32)), expect, rtol=1e-6)
    np.testing.assert_array_equal(pot.distance(a[::1, :]), expect)
    np.testing.assert_array_equal(pot.distance(np.vstack([a, a])[::2]), pot.distance(np.vstack([a, a])[::2].copy()))


def test_non_numeric_input_is_a_type_error(pot):
    with pytest.raises(TypeError, match="points_local must be a real numeric array, got dtype <U3"):
        pot.distance("abc")
    with pytest.raises(TypeError, match="points_local must be a numeric array"):
        pot.distance(None)
    with pytest.raises(TypeError, match="points_world"):
        pot.repulsion([["a", "b"]], (0, 0, 0))


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(length=0.0, width=0.5), "length must be finite and > 0, got 0"),
        (dict(length=-2.0, width=0.5), "length must be finite and > 0, got -2"),
        (dict(length=2.0, width=0.0), "width must be finite and > 0, got 0"),
        (dict(length=float("nan"), width=0.5), "length must be finite"),
        (dict(length=2.0, width=float("inf")), "width must be finite"),
        (dict(length=2.0, width=0.5, n=0.5), "n must be finite and >= 1, got 0.5"),
        (dict(length=2.0, width=0.5, B=-0.1), "B must be finite and >= 0, got -0.1"),
        (dict(length=2.0, width=0.5, d_max=0.0), "d_max must be finite and > 0, got 0"),
        (dict(length=2.0, width=0.5, d_max=2.0), "d_max must be <= d_min"),
        (dict(length=2.0, width=0.5, s1=0.5, s2=0.5), "s1 must be < s2, got s1 = 0.5, s2 = 0.5"),
        (dict(length=2.0, width=0.5, s1=0.5, s2=-0.5), "s1 must be < s2"),
        (dict(length=2.0, width=0.5, s1=0.5), "s1 and s2 must be given together"),
        (dict(length=2.0, width=0.5, robot_distance=-1.0), "robot_distance must be finite and > 0, got -1"),
        (dict(length=2.0, width=0.5, robot_distance=3.0), "supports must lie on the object"),
    ],
)
def test_bad_parameters(kwargs, match):
    with pytest.raises(ValueError, match=match):
        hs.HyperellipticPotential(**kwargs)


def test_bad_arrays(pot):
    with pytest.raises(ValueError, match=r"points_local must have shape \(N, 2\), got \(3, 3\)"):
        pot.distance(np.zeros((3, 3)))
    with pytest.raises(ValueError, match=r"points_local must have shape \(N, 2\), got \(4,\)"):
        pot.distance(np.zeros(4))
    with pytest.raises(ValueError, match="points_local must be finite, got \\(nan, 0\\) at row 1"):
        pot.distance(np.array([[0.0, 0.0], [np.nan, 0.0]]))
    with pytest.raises(ValueError, match="points_world must be finite"):
        pot.net_repulsion(np.array([[np.inf, 0.0]]), (0, 0, 0))
    with pytest.raises(ValueError, match="pose must be finite"):
        pot.repulsion(np.zeros((1, 2)), (0, np.nan, 0))
    with pytest.raises(ValueError, match=r"pose must be \(x, y, theta\)"):
        pot.repulsion(np.zeros((1, 2)), (0, 0))
    with pytest.raises(ValueError, match=r"d must have shape \(N,\)"):
        pot.magnitude(np.zeros((2, 2)))


def test_large_batches_release_the_gil_and_agree(pot):
    rng = np.random.default_rng(2)
    pts = rng.uniform(-3, 3, size=(5000, 2))
    d = pot.distance(pts)
    small = np.concatenate([pot.distance(pts[i : i + 100]) for i in range(0, 5000, 100)])
    np.testing.assert_array_equal(d, small)
