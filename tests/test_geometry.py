"""Obstacles, the collision certificate and the path helpers from Python: hand-made
clearances (touching is exactly 0, inside is -depth), motions through thin obstacles,
polygons against dense boundary points, agreement with brute force (hypothesis),
resampling and headings, and a ValueError for every kind of bad input."""
import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import hyperspring as hs


def brute_force(pose, length, width, points=(), polygons=(), circles=()):
    values = [hs.geometry.rectangle_point_clearance(pose, length, width, p) for p in points]
    values += [hs.geometry.rectangle_polygon_clearance(pose, length, width, p) for p in polygons]
    values += [hs.geometry.rectangle_circle_clearance(pose, length, width, c) for c in circles]
    return min(values, default=math.inf)


def boundary_points(vertices, spacing):
    out = []
    for a, b in zip(vertices, np.roll(vertices, -1, axis=0)):
        m = int(math.ceil(np.linalg.norm(b - a) / spacing))
        out += [a + (b - a) * i / m for i in range(m)]
    return np.array(out)


# ---- clearances ---------------------------------------------------------------------

def test_point_touching_is_exactly_zero_and_inside_is_minus_depth():
    pose = (0.0, 0.0, 0.0)
    assert hs.geometry.rectangle_point_clearance(pose, 2.0, 1.0, (1.0, 0.3)) == 0.0
    assert hs.geometry.rectangle_point_clearance(pose, 2.0, 1.0, (1.0, 0.5)) == 0.0
    assert hs.geometry.rectangle_point_clearance(pose, 2.0, 1.0, (1.5, 0.0)) == 0.5
    assert hs.geometry.rectangle_point_clearance(pose, 2.0, 1.0, (0.0, 0.0)) == -0.5
    assert hs.geometry.rectangle_point_clearance(pose, 2.0, 1.0, (0.75, 0.0)) == -0.25
    assert hs.geometry.rectangle_point_clearance((1.0, 1.0, math.pi / 2), 2.0, 1.0, (1.0, 2.5)) == pytest.approx(0.5, abs=1e-15)


def test_polygon_and_circle_clearances():
    pose = (0.0, 0.0, 0.0)
    assert hs.geometry.rectangle_polygon_clearance(pose, 2.0, 1.0, hs.make_box((1.5, 0.0), 1.0, 2.0)) == 0.0
    assert hs.geometry.rectangle_polygon_clearance(pose, 2.0, 1.0, hs.make_box((2.0, 0.0), 1.0, 2.0)) == 0.5
    assert hs.geometry.rectangle_polygon_clearance(pose, 2.0, 1.0, hs.make_box((0.0, 0.0), 10.0, 10.0)) == -5.5
    # A plain (K, 2) array is accepted as a polygon too.
    tri = [[2.0, -1.0], [3.0, -1.0], [2.0, 1.0]]
    assert hs.geometry.rectangle_polygon_clearance(pose, 2.0, 1.0, tri) == 1.0
    assert hs.geometry.rectangle_circle_clearance(pose, 2.0, 1.0, hs.Circle((1.5, 0.0), 0.5)) == 0.0
    assert hs.geometry.rectangle_circle_clearance(pose, 2.0, 1.0, (0.75, 0.0, 0.25)) == -0.5
    assert hs.geometry.rectangle_circle_clearance(pose, 2.0, 1.0, hs.Circle((2.0, 1.5), 0.5)) == pytest.approx(
        math.sqrt(2) - 0.5, abs=1e-15)


def test_make_box_is_ccw_and_exact():
    box = hs.make_box((1.0, -2.0), 2.0, 0.5)
    np.testing.assert_array_equal(box.vertices, [[0, -2.25], [2, -2.25], [2, -1.75], [0, -1.75]])
    x, y = box.vertices.T
    assert 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) == pytest.approx(1.0)


@given(st.floats(-3, 3), st.floats(-3, 3), st.floats(-math.pi, math.pi), st.floats(0.2, 1.0), st.floats(-math.pi, math.pi))
def test_polygon_agrees_with_dense_boundary_points(x, y, theta, size, phase):
    spacing = 0.02
    box = hs.make_box((0.5, 0.2), size, 0.5 * size, phase)
    pose = (x, y, theta)
    exact = hs.geometry.rectangle_polygon_clearance(pose, 1.5, 0.4, box)
    pts = boundary_points(box.vertices, spacing)
    sampled = hs.certify_path(np.array([pose]), 1.5, 0.4, points=pts).min_clearance
    if exact > 0:
        assert exact - 1e-12 <= sampled <= exact + 0.5 * spacing + 1e-12
    else:
        assert sampled <= 0.5 * spacing + 1e-12  # a boundary point is inside or near


# ---- certify_path -------------------------------------------------------------------

def test_single_pose_touching_and_no_obstacles():
    r = hs.certify_path([[0.0, 0.0, 0.0]], 2.0, 1.0, points=[[3.0, 3.0], [1.0, 0.2]])
    assert r.min_clearance == 0.0
    assert not r.collision_free
    assert (r.segment, r.fraction, r.checks) == (0, 0.0, 1)
    np.testing.assert_array_equal(r.witness_point, [1.0, 0.2])
    empty = hs.certify_path([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], 2.0, 1.0)
    assert empty.min_clearance == math.inf and empty.collision_free and empty.checks == 0
    assert np.isnan(empty.witness_point).all()
    assert "CertificateResult(min_clearance=inf" in repr(empty)
    with pytest.raises(AttributeError):
        empty.min_clearance = 1.0


def test_thin_obstacles_between_two_poses_are_caught():
    poses = np.array([[-3.0, 0.0, 0.0], [3.0, 0.0, 0.0]])
    for pose in poses:
        assert hs.geometry.rectangle_point_clearance(pose, 2.0, 0.4, (0.0, 0.05)) > 1.9
    r = hs.certify_path(poses, 2.0, 0.4, points=[[0.0, 0.05]])
    assert r.min_clearance == pytest.approx(-0.15, abs=1e-12)
    assert not r.collision_free
    wall = hs.Obstacles(polygons=[hs.make_box((0.0, 0.0), 0.005, 1.0)])
    assert hs.certify_path(poses, 2.0, 0.4, wall).min_clearance <= 0.0
    coarse = hs.certify_path(poses, 2.0, 0.4, wall, hs.CertificateSettings(corner_tolerance=100.0))
    # Both poses are clear (the sampled verdict), the bound is not: the proof pass bisects
    # the motion and finds the wall (collision_free is a proof).
    assert coarse.sampled_collision_free and not coarse.collision_free
    assert coarse.min_clearance <= 0.0 and coarse.checks > 2


def test_rotation_only_sweeps_a_corner_through_a_point():
    point = (0.7 * math.cos(math.pi / 4), 0.7 * math.sin(math.pi / 4))
    poses = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, math.pi / 2]])
    assert all(hs.geometry.rectangle_point_clearance(p, 2.0, 0.2, point) > 0.3 for p in poses)
    r = hs.certify_path(poses, 2.0, 0.2, points=[point], corner_tolerance=1e-3)
    assert r.min_clearance == pytest.approx(-0.1, abs=1e-3)
    assert r.fraction == pytest.approx(0.5, abs=0.01)
    assert r.worst_pose[2] == pytest.approx(math.pi / 4, abs=0.02)


def test_circle_swept_across():
    poses = np.array([[-3.0, 0.0, 0.0], [3.0, 0.0, 0.0]])
    clear = hs.certify_path(poses, 2.0, 0.4, circles=[hs.Circle((0.0, 0.6), 0.1)])
    assert clear.min_clearance == pytest.approx(0.3, abs=1e-12) and clear.collision_free
    hit = hs.certify_path(poses, 2.0, 0.4, hs.Obstacles(circles=[(0.0, 0.25, 0.1)]))
    assert hit.min_clearance == pytest.approx(-0.05, abs=1e-12) and not hit.collision_free


scene = st.fixed_dictionaries({
    "points": st.lists(st.tuples(st.floats(-3, 3), st.floats(-3, 3)), max_size=30),
    "boxes": st.lists(st.tuples(st.floats(-3, 3), st.floats(-3, 3), st.floats(0.05, 1), st.floats(0.05, 1),
                                st.floats(-math.pi, math.pi)), max_size=3),
    "circles": st.lists(st.tuples(st.floats(-3, 3), st.floats(-3, 3), st.floats(0.05, 0.5)), max_size=3),
    "poses": st.lists(st.tuples(st.floats(-3, 3), st.floats(-3, 3), st.floats(-4, 4)), min_size=1, max_size=5),
    "length": st.floats(0.2, 2.0),
    "width": st.floats(0.1, 1.0),
})


@given(scene)
def test_certificate_at_the_poses_equals_brute_force(s):
    polygons = [hs.make_box((x, y), a, b, t) for x, y, a, b, t in s["boxes"]]
    circles = [hs.Circle((x, y), r) for x, y, r in s["circles"]]
    points = np.array(s["points"], dtype=float).reshape(-1, 2)
    poses = np.array(s["poses"], dtype=float)
    obstacles = hs.Obstacles(points=points, polygons=polygons, circles=circles)
    expected = min(brute_force(p, s["length"], s["width"], points, polygons, circles) for p in poses)
    # max_checks = the poses: no budget for the proof pass, so exactly the given poses are checked.
    r = hs.certify_path(poses, s["length"], s["width"], obstacles,
                        hs.CertificateSettings(corner_tolerance=1e9, max_checks=len(poses)))
    assert r.min_clearance == expected
    assert r.checks == (len(poses) if np.isfinite(expected) else 0)
    assert r.sampled_collision_free == (expected > 0)
    assert r.collision_free == (r.clearance_lower_bound > 0)
    if np.isfinite(expected):
        assert brute_force(r.worst_pose, s["length"], s["width"], points, polygons, circles) == expected
    # With sub-sampling the poses are still checked, so the result can only be lower.
    fine = hs.certify_path(poses, s["length"], s["width"], obstacles, hs.CertificateSettings(corner_tolerance=0.05))
    assert fine.min_clearance <= expected
    assert fine.clearance_lower_bound >= fine.min_clearance - 0.025


def test_many_points_and_poses_and_threads():
    rng = np.random.default_rng(3)
    points = rng.uniform(-4.5, 4.5, size=(5000, 2))
    i = np.arange(300)
    poses = np.column_stack([-4 + 8 * i / 299, 0.5 * np.sin(0.05 * i), 0.01 * i])
    with ThreadPoolExecutor(2) as pool:  # the GIL is released: concurrent calls agree
        results = list(pool.map(lambda _: hs.certify_path(poses, 1.0, 0.3, points=points), range(4)))
    assert len({r.min_clearance for r in results}) == 1
    assert results[0].checks > 4000


def test_obstacles_properties_read_write():
    o = hs.Obstacles()
    assert o.points.shape == (0, 2) and o.polygons == [] and o.circles == []
    o.points = [[1.0, 2.0]]
    o.polygons = [hs.make_box((0, 0), 1, 1), [[0, 0], [1, 0], [0, 1]]]
    o.circles = [hs.Circle((0, 0), 1.0)]
    assert o.points.shape == (1, 2) and len(o.polygons) == 2 and o.circles[0].radius == 1.0
    c = hs.Circle((1.0, 2.0), 0.5)
    c.radius = 0.25
    c.center = (3.0, 4.0)
    assert c.radius == 0.25 and list(c.center) == [3.0, 4.0]
    p = hs.ConvexPolygon(np.array([[0, 0], [1, 0], [1, 1]], dtype=np.float32))
    p.vertices = [[0, 0], [2, 0], [0, 2]]
    assert p.vertices.dtype == np.float64 and p.vertices[1, 0] == 2.0
    s = hs.CertificateSettings(corner_tolerance=0.01)
    s.max_checks = 5
    assert s.corner_tolerance == 0.01 and s.max_checks == 5


# ---- path helpers -------------------------------------------------------------------

def test_resample_endpoints_bit_exact_and_spacing_equal():
    a, b = np.array([0.1, -0.3]), np.array([7.7, 2.9])
    ts = np.array([0.0, 0.013, 0.013, 0.4, 0.41, 0.41, 1.0])
    line = a + ts[:, None] * (b - a)
    line[-1] = b
    for count in (2, 3, 31, 1000):
        r = hs.geometry.resample_polyline(line, count)
        assert r.shape == (count, 2)
        assert r[0].tobytes() == line[0].tobytes() and r[-1].tobytes() == line[-1].tobytes()
        spacing = np.linalg.norm(b - a) / (count - 1)
        np.testing.assert_allclose(np.linalg.norm(np.diff(r, axis=0), axis=1), spacing, rtol=1e-12)
    np.testing.assert_array_equal(hs.geometry.arc_length([[0, 0], [3, 4], [3, 4], [3, 0]]), [0, 5, 5, 9])


def test_headings_of_a_spiral_winding_four_times_are_continuous():
    t = np.linspace(0, 8 * np.pi, 400)
    r = 0.5 + 0.1 * t
    spiral = np.column_stack([r * np.cos(t), r * np.sin(t)])
    h = hs.geometry.path_headings(spiral)
    assert np.all(np.abs(np.diff(h)) <= np.pi)
    assert np.all(np.diff(h) > 0)
    assert h[-1] - h[0] == pytest.approx(8 * np.pi, abs=0.2)
    g = hs.geometry.path_headings(spiral, hs.geometry.HeadingRule.tangent, start_heading=h[0] + 6 * np.pi,
                         goal_heading=math.remainder(h[-1], 2 * np.pi))
    assert g[0] == h[0] + 6 * np.pi
    assert np.all(np.abs(np.diff(g)) <= np.pi)
    u = hs.geometry.unwrap_angles(np.angle(np.exp(1j * h)))
    np.testing.assert_allclose(u - u[0], h - h[0], atol=1e-9)


def test_interpolated_headings():
    h = hs.geometry.path_headings([[0, 0], [1, 0], [1, 0], [1, 3]], hs.geometry.HeadingRule.interpolate, 0.5, 2.5)
    np.testing.assert_allclose(h, [0.5, 1.0, 1.0, 2.5], atol=1e-15)


# ---- bad input ----------------------------------------------------------------------

ok_poses = np.zeros((2, 3))


@pytest.mark.parametrize("call, match", [
    (lambda: hs.certify_path(np.zeros((2, 2)), 1, 1), r"poses must have shape \(N, 3\)"),
    (lambda: hs.certify_path(np.zeros((0, 3)), 1, 1), "poses must be N×3 with N ≥ 1"),
    (lambda: hs.certify_path([[0, 0, math.nan]], 1, 1), "poses must be finite.*at row 0"),
    (lambda: hs.certify_path(ok_poses, 0.0, 1), "length must be finite and > 0, got 0"),
    (lambda: hs.certify_path(ok_poses, 1, -2.0), "width must be finite and > 0, got -2"),
    (lambda: hs.certify_path(ok_poses, 1, 1, corner_tolerance=0.0), "settings.corner_tolerance"),
    (lambda: hs.certify_path(ok_poses, 1, 1, hs.Obstacles(), hs.CertificateSettings(max_checks=0)),
     "max_checks must be >= 1"),
    (lambda: hs.certify_path([[0, 0, 0], [1e3, 0, 0]], 1, 1, hs.Obstacles(), hs.CertificateSettings(max_checks=10)),
     "more than settings.max_checks = 10"),
    (lambda: hs.certify_path(ok_poses, 1, 1, points=np.zeros((3, 3))), r"points must have shape \(N, 2\)"),
    (lambda: hs.certify_path(ok_poses, 1, 1, points=[[0, math.inf]]), "points must be finite"),
    (lambda: hs.certify_path(ok_poses, 1, 1, polygons=[hs.make_box((0, 0), 1, 1), [[0, 0], [1, 0]]]),
     r"polygons\[1\] must have at least 3 vertices"),
    (lambda: hs.certify_path(ok_poses, 1, 1, polygons=[[[0, 0], [0, 1], [1, 0]]]),
     r"polygons\[0\] must be convex and counter-clockwise"),
    (lambda: hs.certify_path(ok_poses, 1, 1, polygons=[[[0, 0], [2, 1], [0, 2], [0.5, 1]]]), "turns clockwise"),
    (lambda: hs.certify_path(ok_poses, 1, 1, circles=[(0, 0, 0)]), r"circles\[0\].radius must be finite and > 0"),
    (lambda: hs.certify_path(ok_poses, 1, 1, circles=[(0, 0)]), r"circles\[0\] must be a Circle or \(x, y, radius\)"),
    (lambda: hs.ConvexPolygon([[0, 0], [1, 0], [1, 1], [math.nan, 1]]), "vertices must be finite"),
    (lambda: hs.ConvexPolygon(np.zeros(4)), r"vertices must have shape \(N, 2\)"),
    (lambda: hs.Circle((0, 0), -1.0), "radius must be finite and > 0, got -1"),
    (lambda: hs.Circle((0, math.nan), 1.0), "center must be finite"),
    (lambda: hs.Circle((0, 0, 0), 1.0), r"center must be \(x, y\)"),
    (lambda: hs.make_box((0, 0), 0.0, 1.0), "size_x must be finite and > 0, got 0"),
    (lambda: hs.make_box((0, 0), 1.0, 1.0, math.inf), "theta must be finite"),
    (lambda: hs.geometry.rectangle_point_clearance((0, 0), 1, 1, (0, 0)), r"pose must be \(x, y, theta\)"),
    (lambda: hs.geometry.rectangle_point_clearance((0, 0, math.nan), 1, 1, (0, 0)), "pose must be finite"),
    (lambda: hs.geometry.rectangle_point_clearance((0, 0, 0), 1, 1, (0, math.nan)), "point must be finite"),
    (lambda: hs.geometry.rectangle_polygon_clearance((0, 0, 0), 1, 1, [[0, 0], [1, 0]]), "polygon must have at least 3"),
    (lambda: hs.geometry.rectangle_circle_clearance((0, 0, 0), 1, 1, (0, 0, -1)), r"circle.radius must be finite and > 0"),
    (lambda: hs.geometry.arc_length(np.zeros((0, 2))), "polyline must be N×2 with N ≥ 1"),
    (lambda: hs.geometry.resample_polyline([[0, 0]], 5), "polyline must be N×2 with N ≥ 2"),
    (lambda: hs.geometry.resample_polyline([[0, 0], [1, 0]], 1), "count must be >= 2, got 1"),
    (lambda: hs.geometry.resample_polyline([[1, 1], [1, 1]], 5), "finite total length > 0, got 0"),
    (lambda: hs.geometry.resample_polyline([[0, 0], [math.nan, 1]], 5), "polyline must be finite"),
    (lambda: hs.geometry.resample_polyline(np.zeros((3, 3)), 5), r"polyline must have shape \(N, 2\)"),
    (lambda: hs.geometry.unwrap_angles([0.0, math.nan]), "angles must be finite, got nan at index 1"),
    (lambda: hs.geometry.unwrap_angles(np.zeros((2, 2))), r"angles must have shape \(N,\)"),
    (lambda: hs.geometry.path_headings([[0, 0], [1, 0]], hs.geometry.HeadingRule.interpolate), "needs both start_heading"),
    (lambda: hs.geometry.path_headings([[0, 0], [1, 0]], hs.geometry.HeadingRule.interpolate, 0.0), "no goal_heading"),
    (lambda: hs.geometry.path_headings([[0, 0], [1, 0]], hs.geometry.HeadingRule.interpolate, 0.0, 4.0), "more than π"),
    (lambda: hs.geometry.path_headings([[0, 0], [1, 0]], start_heading=math.nan), "start_heading must be finite"),
    (lambda: hs.geometry.path_headings([[0, 0]]), "path must be N×2 with N ≥ 2"),
    (lambda: hs.geometry.path_headings([[2, 2], [2, 2]]), "path must have a finite total length"),
])
def test_bad_input_raises_value_error(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_non_numeric_input_raises_type_error():
    with pytest.raises(TypeError, match="poses must be a numeric array"):
        hs.certify_path(None, 1, 1)
    with pytest.raises(TypeError, match="polygons must be a sequence"):
        hs.Obstacles(polygons=hs.make_box((0, 0), 1, 1))


def test_polygon_signed_distance_and_the_one_validator():
    box = hs.make_box(np.array([0.0, 0.0]), 2.0, 1.0)
    d = hs.geometry.polygon_signed_distance(box, np.array([[0.0, 0.0], [2.0, 0.0], [1.0, 0.5]]))
    np.testing.assert_allclose(d, [-0.5, 1.0, 0.0], atol=1e-15)
    # a straight turn is a valid polygon for the certificate, but not for a Scene (Box2D)
    straight = [[0, 0], [1, 0], [2, 0], [2, 1], [0, 1]]
    hs.ConvexPolygon(np.array(straight, dtype=float))
    scene = hs.Scene(workspace=hs.Workspace(lower=np.array([-3.0, -3.0]), upper=np.array([9.0, 3.0]), walls=False),
                     goal=np.array([3.0, 0.0, 0.0]))
    scene.obstacles.add_polygon([[5, 1], [6, 1], [7, 1], [7, 2], [5, 2]])
    with pytest.raises(ValueError, match=r"obstacles\.polygons\[0\]\.vertices must be strictly convex"):
        scene.validate()
