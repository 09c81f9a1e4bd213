"""The offset doorway (issue 3's acceptance scene): the prior map put the door
on the straight preplanned path; the true door is offset sideways. Every
collision claim here comes from the exact certificate, never the potential."""
import numpy as np
import pytest

import hyperspring as hs

L, H, C = 2.0, 0.5, 1.5
DOOR_WIDTH = 0.9
WALL_X = (3.9, 4.1)


def door_boxes(offset):
    """The wall with its true door, as two exact boxes (for the certificate)."""
    lo, hi = offset - DOOR_WIDTH / 2, offset + DOOR_WIDTH / 2
    cx, sx = sum(WALL_X) / 2, WALL_X[1] - WALL_X[0]
    return [hs.make_box((cx, (lo - 3.0) / 2), sx, lo + 3.0), hs.make_box((cx, (hi + 3.0) / 2), sx, 3.0 - hi)]


def door_points(offset, spacing=0.02):
    """Points on the boundary of the wall (what a laser could return)."""
    pts = []
    for x in np.arange(WALL_X[0], WALL_X[1] + 1e-9, spacing):
        for y in np.arange(-3.0, 3.0 + 1e-9, spacing):
            if abs(y - offset) <= DOOR_WIDTH / 2:
                continue
            on_face = min(abs(x - WALL_X[0]), abs(x - WALL_X[1])) < 1e-9
            on_jamb = abs(abs(y - offset) - DOOR_WIDTH / 2) < spacing
            if on_face or on_jamb:
                pts.append((x, y))
    return np.array(pts)


def preplanned(n=30):
    P = np.c_[np.linspace(0.0, 8.0, n), np.zeros(n)]
    return P, np.zeros(n)


def certify(result_or_poses, offset):
    poses = getattr(result_or_poses, "object_poses", result_or_poses)
    return hs.certify_path(poses, L, H, hs.Obstacles(polygons=door_boxes(offset)))


def optimize(offset, model=hs.ObstacleModel.hyperelliptic, order=hs.IterationOrder.sweep_major):
    pot = hs.HyperellipticPotential(L, H, robot_distance=C)  # the paper's n, B, d_max, d_min
    opt = hs.SpringPathOptimizer(pot, hs.OptimizerSettings(k=3.0, iterations=30, model=model, order=order))
    P, th = preplanned()
    return opt.optimize(P, th, door_points(offset))


def preplanned_poses():
    P, th = preplanned()
    return np.c_[P + [C / 2, 0.0], th]


@pytest.mark.parametrize("offset", [0.25, 0.3, 0.4])
def test_preplanned_path_collides_and_the_method_clears(offset):
    before = certify(preplanned_poses(), offset)
    assert not before.collision_free and before.min_clearance < 0
    after = certify(optimize(offset), offset)
    assert after.collision_free, after
    assert after.clearance_lower_bound > 0.05


@pytest.mark.parametrize("offset", [0.25, 0.3, 0.4])
def test_baseline_collides_where_the_method_clears(offset):
    # Measured: the shape-blind compression springs only feel obstacles at the two
    # robot points, so the middle and ends of the long object still hit a jamb.
    base = certify(optimize(offset, model=hs.ObstacleModel.compression_spring), offset)
    assert not base.collision_free, base


def test_point_major_order_does_not_reproduce_the_paper_at_0_3_m():
    # Measured: point-major moves each point alone against springs to unmoved
    # neighbours; the path does not leave the preplanned line far enough.
    assert not certify(optimize(0.3, order=hs.IterationOrder.point_major), 0.3).collision_free
    assert certify(optimize(0.3, order=hs.IterationOrder.sweep_major), 0.3).collision_free


def test_optimised_path_keeps_the_formation():
    r = optimize(0.3)
    np.testing.assert_allclose(np.linalg.norm(r.Q - r.P, axis=1), C, rtol=1e-9)
    assert np.all(np.abs(np.diff(r.theta)) < 0.2)
