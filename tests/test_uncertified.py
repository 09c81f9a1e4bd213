"""Closed loop, method adaptive, when nothing certifies (docs/method.md, "When nothing certifies"):
an unmapped wall right across a walled corridor. Adaptive slows down, stops short of it and times
out without contact, and says so (events, counts, replan records); hyperelliptic drives into it.
The tracker and the unclear-pose search are tested in cpp_tests/sim/test_uncertified.cpp and
test_path_tracker.cpp / test_replanner.cpp; this checks the Python surface end to end."""
from __future__ import annotations

import math

import pytest

import hyperspring as hs
from hyperspring import runs


def blocked_corridor(method):
    s = hs.Scene(
        workspace=hs.Workspace(lower=(-2.0, -1.0), upper=(7.0, 1.0), walls=True),
        start=(0.0, 0.0, 0.0),
        goal=(5.0, 0.0, 0.0),
        method=method,
        laser=hs.sim.LaserSettings(beams=360, angle_increment=2 * math.pi / 360),
    )
    s.obstacles = hs.ObstacleSet(boxes=[hs.sim.BoxObstacle((2.0, 0.0), 0.2, 2.0)])  # the prior map has no wall
    opt = s.optimizer
    adaptive = opt.adaptive
    adaptive.max_attempts = 4  # nothing can certify: keep each correction short
    opt.adaptive = adaptive
    s.optimizer = opt
    s.simulation.timeout = 12.0
    s.replanning.enabled = False  # the stop-and-wait behaviour alone (global replanning: test_global_replan.py)
    return s


def kinds(result):
    return [e.kind for e in result.events]


def test_adaptive_stops_short_and_times_out_and_reports_it():
    r = hs.sim.simulate(blocked_corridor("adaptive"))
    assert not r.collided and r.min_clearance > 0 and r.min_robot_clearance > 0
    assert r.timed_out and not r.reached_goal
    assert hs.sim.EventKind.uncertified_slowdown in kinds(r)
    assert kinds(r).count(hs.sim.EventKind.uncertified_stop) == r.uncertified_stops >= 1
    assert 0 < r.uncertified_replans <= r.replans
    unc = [rec for rec in r.replans_log if rec.uncertified]
    assert len(unc) == r.uncertified_replans
    assert all(0.0 <= rec.stop_parameter <= rec.unclear_parameter for rec in unc)
    assert r.object_true[-1, 0] + 1.0 < 1.9  # the object's front ends short of the wall
    m = runs.metrics(r)
    assert m["uncertified_replans"] == r.uncertified_replans and m["uncertified_stops"] == r.uncertified_stops


def test_with_global_replanning_it_ends_blocked_and_says_why():
    scene = blocked_corridor("adaptive")
    scene.replanning.enabled = True
    r = hs.sim.simulate(scene)
    assert r.outcome == "blocked" and "no path on the sensed map" in r.outcome_reason
    assert not r.collided and not r.timed_out and r.time < scene.simulation.timeout


def test_hyperelliptic_drives_into_it_unchanged():
    r = hs.sim.simulate(blocked_corridor("hyperelliptic"))
    assert r.collided
    assert r.uncertified_replans == 0 and r.uncertified_stops == 0
    assert not any(rec.uncertified for rec in r.replans_log)
    assert all(math.isinf(rec.stop_parameter) for rec in r.replans_log)


@pytest.mark.parametrize("field, value", [("uncertified_speed_fraction", 0.0), ("uncertified_speed_fraction", 1.2),
                                          ("uncertified_stop_distance", -0.1),
                                          ("uncertified_stop_distance", math.nan)])
def test_bad_settings_raise_value_error_naming_the_field(field, value):
    s = blocked_corridor("adaptive")
    opt = s.optimizer
    adaptive = opt.adaptive
    setattr(adaptive, field, value)
    opt.adaptive = adaptive
    s.optimizer = opt
    with pytest.raises(ValueError, match=field):
        hs.sim.simulate(s)
    assert field in repr(hs.AdaptiveSettings())
