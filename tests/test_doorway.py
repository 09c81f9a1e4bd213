"""The doorway (scenarios/doorway.yaml): the prior map put the door on the straight
preplanned path; the true door is 0.40 m higher. Every collision claim here comes from
the exact certificate, never the potential (the same claims as cpp_tests/method/test_doorway.cpp
and the file's ``expected``). The obstacle points are the truth's boundary points every 2 cm
(walls' inner faces included), all within the laser's 4 m of the path."""
from pathlib import Path

import numpy as np
import pytest

import hyperspring as hs
from hyperspring.scenario import load_scenario, obstacle_boundary_points

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def sc():
    return load_scenario(ROOT / "scenarios" / "doorway.yaml")


def certify(sc, result_or_poses):
    poses = getattr(result_or_poses, "object_poses", result_or_poses)
    return hs.certify_path(poses, sc.object["length"], sc.object["width"], sc.true_obstacles())


def optimize(sc, method="hyperelliptic", order=hs.method.IterationOrder.sweep_major):
    settings = sc.optimizer_settings(method)
    settings.order = order
    pre = sc.preplanned()
    points = obstacle_boundary_points(sc.obstacles, sc.workspace, 0.02)
    return hs.SpringPathOptimizer(sc.potential_object(), settings).optimize(pre.P, pre.theta, points)


def test_preplanned_path_collides_and_the_method_clears(sc):
    before = certify(sc, sc.preplanned().object_poses)
    assert not before.collision_free and before.min_clearance < 0
    after = certify(sc, optimize(sc))
    assert after.collision_free, after
    assert after.clearance_lower_bound > 0.05
    assert sc.expected["hyperelliptic"].optimize_collision_free is True


@pytest.mark.parametrize("method", ["baseline", "none"])
def test_baseline_and_none_collide_where_the_method_clears(sc, method):
    # Measured: the shape-blind compression springs only feel obstacles at the two
    # robot points, so the middle and ends of the long object still hit a jamb.
    assert not certify(sc, optimize(sc, method)).collision_free
    assert sc.expected[method].optimize_collision_free is False


def test_point_major_order_does_not_reproduce_the_paper(sc):
    # Measured: point-major moves each point alone against springs to unmoved
    # neighbours; the path does not leave the preplanned line far enough.
    assert not certify(sc, optimize(sc, order=hs.method.IterationOrder.point_major)).collision_free
    assert certify(sc, optimize(sc, order=hs.method.IterationOrder.sweep_major)).collision_free


def test_optimised_path_keeps_the_formation(sc):
    r = optimize(sc)
    np.testing.assert_allclose(np.linalg.norm(r.Q - r.P, axis=1), sc.robot_distance, rtol=1e-9)
    assert np.all(np.abs(np.diff(r.theta)) < 0.2)
