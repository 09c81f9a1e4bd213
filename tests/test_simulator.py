"""The simulator from Python: scenes (keyword construction, validation naming the
field), scans, the closed loop through a misplaced doorway, determinism, the
observer callback and the GIL."""
import math
import threading

import numpy as np
import pytest

import hyperspring as hs


def open_scene(**kw):
    """Open 12 x 6 m field, no walls; the object goes 3 m along +x with no correction."""
    s = hs.Scene(
        workspace=hs.Workspace(lower=(-3.0, -3.0), upper=(9.0, 3.0), walls=False),
        start=(0.0, 0.0, 0.0),
        goal=(3.0, 0.0, 0.0),
        method="none",
        laser=hs.sim.LaserSettings(beams=360, angle_increment=2 * math.pi / 360),
    )
    for k, v in kw.items():
        setattr(s, k, v)
    return s


def doorway_scene(door_truth, door_prior, door_width=1.0):
    """A wall at x in [3.0, 3.3] with a doorway; the prior map puts it at door_prior."""
    s = hs.Scene(
        workspace=hs.Workspace(lower=(-1.5, -3.0), upper=(7.5, 3.0)),
        start=(0.0, door_prior, 0.0),
        goal=(6.0, door_prior, 0.0),
    )

    def wall(centre):
        lo, hi = centre - door_width / 2, centre + door_width / 2
        return [
            hs.sim.BoxObstacle((3.15, (-3.0 + lo) / 2), 0.3, lo + 3.0),
            hs.sim.BoxObstacle((3.15, (hi + 3.0) / 2), 0.3, 3.0 - hi),
        ]

    s.obstacles = hs.ObstacleSet(boxes=wall(door_truth))
    s.prior_map = hs.ObstacleSet(boxes=wall(door_prior))
    s.simulation.timeout = 60.0
    return s


# ---- scenes -------------------------------------------------------------------------


def test_scene_fields_are_read_write_and_keywords():
    s = hs.Scene(seed=3, path_points=20, object=hs.sim.ObjectSpec(length=2.5, width=0.5))
    assert s.seed == 3 and s.path_points == 20
    assert s.object.length == 2.5
    s.object.length = 2.2  # nested settings are references
    assert s.object.length == 2.2
    s.method = "compression_spring"
    assert s.optimizer.model == "compression_spring"
    s.waypoints = [[1.0, 1.0], [2.0, 3.0]]
    assert s.waypoints.shape == (2, 2) and s.waypoints.dtype == np.float64
    np.testing.assert_array_equal(s.start, [0.0, 0.0, 0.0])
    with pytest.raises(TypeError, match="unexpected keyword argument 'nonsense'"):
        hs.Scene(nonsense=1)
    with pytest.raises(ValueError, match="waypoints must have shape"):
        s.waypoints = np.zeros((3, 3))


def test_obstacle_set_add_methods():
    o = hs.ObstacleSet()
    o.add_box((1.0, 2.0), 0.5, 0.5, theta=0.3)
    o.add_circle((4.0, 1.0), 0.3)
    o.add_polygon([[5, 1], [6, 1], [6, 2], [5, 2]])
    assert (len(o.boxes), len(o.circles), len(o.polygons)) == (1, 1, 1)
    o.add_grid(hs.OccupancyGrid(np.zeros((4, 4), dtype=np.int8), 0.1, (0.0, 0.0)))
    assert len(o.grids) == 1


@pytest.mark.parametrize(
    "mutate, field",
    [
        (lambda s: setattr(s.object, "length", -1.0), "object.length"),
        (lambda s: setattr(s.object, "width", float("nan")), "object.width"),
        (lambda s: setattr(s.robot, "radius", -0.2), r"robots\.radius must be finite and > 0, got -0\.2"),
        (lambda s: setattr(s, "start", (float("nan"), 0.0, 0.0)), "start"),
        (lambda s: setattr(s, "goal", (20.0, 0.0, 0.0)), "goal is outside the workspace"),
        (lambda s: s.obstacles.add_box((0.5, 0.0), 0.5, 0.5), "start: the object overlaps"),
        (lambda s: s.obstacles.add_polygon([[5, 1], [6, 1], [5.5, 1.2], [6, 2], [5, 2]]), r"obstacles\.polygons\[0\]\.vertices must be convex"),
        (lambda s: s.prior_map.add_circle((5.0, 2.0), -1.0), r"prior_map.circles\[0\].radius"),
        (lambda s: setattr(s.laser, "beams", 0), r"sensor\.laser\.beams must be >= 1, got 0"),
        (lambda s: setattr(s.laser, "dropout_probability", 1.5), r"sensor\.laser\.dropout_probability must be in \[0, 1\), got 1\.5"),
        (lambda s: setattr(s.controller, "cruise_speed", 5.0), "controller.cruise_speed"),
    ],
)
def test_bad_scenes_raise_value_error_naming_the_field(mutate, field):
    s = open_scene()
    mutate(s)
    with pytest.raises(ValueError, match=field):
        s.validate()
    with pytest.raises(ValueError, match=field):
        hs.Simulator(s)


def test_preplanned_path():
    s = open_scene(path_points=30)
    p = s.preplanned_path()
    assert p.P.shape == (30, 2) and p.object_poses.shape == (30, 3)
    np.testing.assert_allclose(np.linalg.norm(p.Q - p.P, axis=1), s.object.s2 - s.object.s1, atol=1e-12)


# ---- sensors ------------------------------------------------------------------------


def test_scan_of_a_wall_at_a_known_distance():
    s = open_scene(goal=(-1.0, 0.0, 0.0), laser=hs.sim.LaserSettings())
    s.obstacles.add_box((2.5, 0.0), 1.0, 4.0)  # left face at x = 2.0
    sim = hs.Simulator(s)
    scan = sim.scan(1)  # robot 2 at (0.75, 0)
    assert scan.ranges.shape == (1000,)
    assert scan.angle_min == pytest.approx(-math.pi)
    assert scan.angle_increment == pytest.approx(math.radians(0.36))
    angles = scan.angle_min + np.arange(1000) * scan.angle_increment
    hit = np.abs(angles) < math.atan2(2.0, 1.25) - 0.01
    np.testing.assert_allclose(scan.ranges[hit], 1.25 / np.cos(angles[hit]), atol=1e-4)
    miss = (np.abs(angles) > math.atan2(2.0, 1.25) + 0.01) & (np.abs(angles) < math.pi - 0.01)
    assert np.all(np.isposinf(scan.ranges[miss]))
    # Robot 1's beam along +x passes under the object and robot 2.
    assert sim.scan(0).ranges[500] == pytest.approx(2.75, abs=1e-4)
    pts = scan.points_world(scan.pose_true)
    assert pts.shape == (scan.valid_returns(), 2)
    with pytest.raises(IndexError):
        sim.scan(2)


def test_noise_and_dropouts_follow_the_settings():
    base = dict(
        workspace=hs.Workspace(lower=(-2.2, -2.2), upper=(2.2, 2.2), walls=True),
        goal=(1.0, 0.0, 0.0),
        method="none",
    )
    exact = hs.Simulator(hs.Scene(**base))
    noisy = hs.Simulator(hs.Scene(laser=hs.sim.LaserSettings(noise_std=0.01), **base))
    err = np.concatenate([noisy.scan(r).ranges - exact.scan(r).ranges for r in (0, 1, 0, 1)])
    assert err.size == 4000 and np.all(np.isfinite(err))
    assert abs(err.mean()) < 4 * 0.01 / math.sqrt(err.size)
    assert err.std() == pytest.approx(0.01, rel=0.08)
    drop = hs.Simulator(hs.Scene(laser=hs.sim.LaserSettings(dropout_probability=0.3), **base))
    r = np.concatenate([drop.scan(k).ranges for k in (0, 1, 0, 1, 0)])
    assert np.mean(np.isinf(r)) == pytest.approx(0.3, abs=0.03)


def test_odometry_drift():
    exact = hs.sim.OdometryDrift(hs.sim.LocalizationSettings(), 1)
    exact.advance(10.0)
    np.testing.assert_array_equal(exact.error, [0.0, 0.0, 0.0])
    xs = []
    for seed in range(2000):
        d = hs.sim.OdometryDrift(hs.sim.LocalizationSettings(drift_xy=0.02, drift_theta=0.0), seed)
        for _ in range(9):
            d.advance(1.0)
        xs.append(d.error[0])
    assert np.std(xs) == pytest.approx(0.02 * 3.0, rel=0.08)
    with pytest.raises(ValueError, match="distance"):
        d.advance(-1.0)


# ---- the loop -----------------------------------------------------------------------


def test_drift_off_believed_equals_true_exactly():
    r = hs.Simulator(open_scene()).run()
    assert r.reached_goal
    np.testing.assert_array_equal(r.robot1_believed, r.robot1_true)
    np.testing.assert_array_equal(r.object_believed[:, :2].shape, r.object_true[:, :2].shape)
    assert r.t.shape == (r.object_true.shape[0],) and r.object_true.dtype == np.float64


def test_formation_offset_drops_the_object():
    sim = hs.Simulator(open_scene())
    for _ in range(10):
        assert sim.step()
    sim.set_formation_offset(0.5)
    r = sim.run()
    assert r.dropped and not r.reached_goal
    assert [e.kind for e in r.events].count(hs.sim.EventKind.dropped) == 1
    assert r.object_robot_contacts == 0


def test_doorway_none_collides_hyperelliptic_passes():
    none = doorway_scene(0.4, 0.0)
    none.method = "none"
    r0 = hs.sim.simulate(none)
    assert r0.preplanned_clearance_prior > 0.0 >= r0.preplanned_clearance_true
    assert r0.clearance.min() <= 0.0 and r0.collided and not r0.reached_goal
    assert any(e.kind == hs.sim.EventKind.object_collision for e in r0.events)

    he = doorway_scene(0.4, 0.0)
    he.method = "hyperelliptic"
    r1 = hs.Simulator(he).run()
    assert r1.clearance.min() > 0.0 and r1.min_robot_clearance > 0.0
    assert r1.reached_goal and not r1.collided and not r1.dropped
    assert r1.replans == len(r1.replan_paths) == r1.replan_wall_times.shape[0] > 10
    for rec in r1.replans_log:
        np.testing.assert_allclose(np.linalg.norm(rec.Q - rec.P, axis=1), 1.5, atol=1e-9)
    # The corrected path through the door is shifted toward the true doorway (y = 0.4).
    near_door = np.abs(r1.object_true[:, 0] - 3.15) < 0.2
    assert np.all(r1.object_true[near_door, 1] > 0.15)
    assert r1.real_time_factor > 0.0  # speed itself is measured by benchmarks/, never asserted in tests


def test_same_seed_same_hash_and_different_seed_differs():
    s = doorway_scene(0.4, 0.0)
    s.laser.noise_std = 0.01
    s.laser.dropout_probability = 0.05
    s.localization.drift_xy = 0.005
    s.simulation.timeout = 6.0
    a, b = hs.sim.simulate(s), hs.sim.simulate(s)
    assert a.hash() == b.hash()
    np.testing.assert_array_equal(a.object_true, b.object_true)
    s.seed = 11
    assert hs.sim.simulate(s).hash() != a.hash()


def test_drift_and_noise_with_room_to_spare_reach_the_goal():
    s = doorway_scene(0.0, 0.0, door_width=2.0)
    s.laser = hs.sim.LaserSettings(noise_std=0.01, dropout_probability=0.05)
    s.localization = hs.sim.LocalizationSettings(drift_xy=0.01, drift_theta=0.005)
    s.controller.goal_tolerance = 0.15
    s.controller.goal_heading_tolerance = 0.1
    r = hs.sim.simulate(s)
    assert r.reached_goal and not r.collided
    assert np.any(r.robot1_believed != r.robot1_true)


def test_callback_every_step_and_false_stops():
    seen = []
    r = hs.Simulator(open_scene()).run(callback=lambda st: seen.append((st.step, st.time)))
    assert [k for k, _ in seen] == list(range(1, len(seen) + 1))
    assert len(seen) == r.t.shape[0] - 1

    sim = hs.Simulator(open_scene())
    r = sim.run(callback=lambda st: st.step < 4)
    assert r.stopped and r.t.shape[0] == 5

    def boom(st):
        raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        hs.Simulator(open_scene()).run(callback=boom)


def test_run_releases_the_gil():
    s = doorway_scene(0.4, 0.0)
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(1)
            stop.wait(0.001)

    t = threading.Thread(target=ticker)
    t.start()
    try:
        hs.Simulator(s).run()
    finally:
        stop.set()
        t.join()
    assert len(ticks) > 5


def test_cold_start_replans_from_the_preplanned_points():
    warm = doorway_scene(0.4, 0.0)
    warm.method = "hyperelliptic"
    cold = doorway_scene(0.4, 0.0)
    cold.method = "hyperelliptic"
    cold.controller.warm_start = False
    assert warm.controller.warm_start and not cold.controller.warm_start
    rw, rc = hs.sim.simulate(warm), hs.sim.simulate(cold)
    assert rc.reached_goal and not rc.collided and rc.clearance.min() > 0.0
    assert rw.hash() != rc.hash()  # the option changes the run
