"""From Python: the SE(2) planner, the feasibility oracle, the differential_offset drive."""
import math

import numpy as np
import pytest

import hyperspring as hs
from pathlib import Path

from hyperspring.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]

needs_ompl = pytest.mark.skipif(not hs.planning.se2_planner_available(), reason="built without OMPL")


def wall_with_gap(gap=0.9):
    return hs.Obstacles(polygons=[hs.make_box((3.0, -2.0 - gap / 4), 0.2, 4.0 - gap / 2),
                                  hs.make_box((3.0, 2.0 + gap / 4), 0.2, 4.0 - gap / 2)])


def settings(**kw):
    return hs.Se2PlannerSettings(lower=(-1.0, -3.5), upper=(7.0, 3.5), seed=3, **kw)


@needs_ompl
@pytest.mark.parametrize("planner", ["rrt_connect", "rrt_star"])
def test_plan_se2_passes_the_gap_and_is_certified(planner):
    obs = wall_with_gap()
    s = settings(planner=planner, iterations=3000 if planner == "rrt_star" else 20000)
    r = hs.plan_se2(obs, (0.5, -2.0, math.pi / 2), (5.5, 2.0, -math.pi / 2), settings=s)
    assert r.solved and r.object_poses.shape == (30, 3)
    assert np.all(np.abs(np.diff(r.object_poses[:, 2])) <= math.pi)
    cert = hs.certify_path(r.object_poses, 2.0, 0.4, obs)
    assert cert.collision_free and r.min_clearance >= s.margin
    again = hs.plan_se2(obs, (0.5, -2.0, math.pi / 2), (5.5, 2.0, -math.pi / 2), settings=s)
    np.testing.assert_array_equal(r.object_poses, again.object_poses)  # deterministic


@needs_ompl
def test_plan_se2_bad_input_names_the_field():
    with pytest.raises(ValueError, match="settings.planner"):
        hs.plan_se2(wall_with_gap(), (0.5, -2.0, 0.0), (5.5, 2.0, 0.0), settings=settings(planner="prm"))
    with pytest.raises(ValueError, match="start"):
        hs.plan_se2(wall_with_gap(), (3.0, -2.0, 0.0), (5.5, 2.0, 0.0), settings=settings())


@needs_ompl
def test_feasibility_witness_on_the_doorway_is_certified():
    scene = load_scenario("scenarios/doorway.yaml").scene()
    f = hs.sim.feasibility_witness(scene)
    assert f.found and f.status == "certified"
    assert f.object_poses.shape == (scene.path_points, 3)
    assert hs.certify_path(f.object_poses, scene.object.length, scene.object.width,
                           hs.Obstacles(polygons=[])).collision_free
    assert f.certificate.collision_free and f.system_clearance > 0.0


@needs_ompl
def test_feasibility_witness_reports_none_within_budget():
    scene = load_scenario("scenarios/doorway.yaml").scene()
    box = hs.sim.BoxObstacle((4.0, 0.0), 0.5, 20.0)  # closes the room
    scene.obstacles.boxes = list(scene.obstacles.boxes) + [box]
    f = hs.sim.feasibility_witness(scene, hs.Se2PlannerSettings(iterations=500, margin=0.01))
    assert not f.found and f.status == "none found within budget"


def test_robot_spec_drive_fields_and_closed_loop():
    scene = load_scenario("scenarios/doorway.yaml").scene()
    assert scene.robot.drive == "omni"
    scene.robot.drive = "differential_offset"
    scene.robot.differential.offset = 0.12
    assert scene.robot.differential.offset == 0.12
    assert "differential_offset" in repr(scene.robot)
    result = hs.sim.simulate(scene)
    assert result.reached_goal and not result.collided
    scene.robot.drive = "tank"
    with pytest.raises(ValueError, match="robots.drive"):
        scene.validate()


@needs_ompl
def test_scenario_path_planner_se2_sets_path_poses():
    from hyperspring.scenario import parse_scenario
    text = (ROOT / "scenarios/doorway.yaml").read_text().replace(
        "path: {points: 30, heading_rule: interpolate, waypoints: []}",
        "path: {points: 30, planner: {type: se2, seed: 1}}").replace(
        "robots: {radius: 0.2}", "robots: {radius: 0.2, drive: differential_offset}")
    sc = parse_scenario(text, base_dir=ROOT / "scenarios")
    scene = sc.scene()
    assert scene.robot.drive == "differential_offset"
    assert scene.path_poses.shape == (30, 3)
    np.testing.assert_array_equal(scene.preplanned_path().object_poses, scene.path_poses)
    assert hs.certify_path(scene.path_poses, 2.0, 0.4, scene.prior_obstacles()).collision_free
