"""Global replanning in the closed loop (docs/planner.md, "Global replanning").

Two aisles either side of a mapped shelf row; the preplanned path runs straight down the lower
aisle, which an unmapped pallet closes from wall to shelf. The way round is the upper aisle.
`adaptive` with global replanning (the default) reaches the goal; without it it stops short of
the pallet and waits until the timeout. With the upper aisle closed as well there is no way at
all: the run ends `blocked`, with why, well before the timeout. `se2_replan` (OMPL replanning on
the sensed occupancy, no correction) runs on the same scene and is judged on the true geometry.
"""
from __future__ import annotations

import math

import pytest

import hyperspring as hs
from hyperspring import runs
from hyperspring.scenario import METHODS, load_scenario

pytestmark = pytest.mark.skipif(not hs.planning.se2_planner_available(), reason="hyperspring was built without OMPL")

SHELF = hs.sim.BoxObstacle((4.5, 1.2), 6.0, 0.6)              # the shelf row: x in [1.5, 7.5], y in [0.9, 1.5]
LOWER_PALLET = hs.sim.BoxObstacle((4.5, -0.15), 1.0, 2.1)     # closes the lower aisle (y in [-1.2, 0.9])
UPPER_PALLET = hs.sim.BoxObstacle((4.5, 2.55), 1.0, 2.1)      # closes the upper aisle (y in [1.5, 3.6])


def aisles(method, pallets, timeout=70.0, replanning=True):
    s = hs.Scene(
        workspace=hs.Workspace(lower=(-1.0, -1.2), upper=(10.0, 3.6), walls=True),
        start=(0.0, -0.15, 0.0),
        goal=(9.0, -0.15, 0.0),
        method=method,
        laser=hs.sim.LaserSettings(beams=360, angle_increment=2 * math.pi / 360),
    )
    s.object.length, s.object.width = 1.6, 0.4
    s.object.s1, s.object.s2 = -0.6, 0.6
    s.prior_map = hs.ObstacleSet(boxes=[SHELF])
    s.obstacles = hs.ObstacleSet(boxes=[SHELF] + pallets)
    opt = s.optimizer
    adaptive = opt.adaptive
    adaptive.max_attempts = 6  # keep each uncertified correction short
    opt.adaptive = adaptive
    s.optimizer = opt
    s.simulation.timeout = timeout
    s.simulation.stop_on_collision = True
    s.replanning.enabled = replanning
    return s


def kinds(result):
    return [e.kind for e in result.events]


def test_adaptive_takes_the_other_aisle():
    r = hs.sim.simulate(aisles("adaptive", [LOWER_PALLET]))
    assert r.outcome == "reached", r.outcome_reason
    assert r.reached_goal and not r.collided and r.min_clearance > 0 and r.min_robot_clearance > 0
    assert r.global_replans >= 1 and hs.sim.EventKind.global_replan in kinds(r)
    assert any(rec.global_plan for rec in r.replans_log)
    assert r.object_true[:, 1].max() > 1.5  # it went through the upper aisle
    m = runs.metrics(r)
    assert m["outcome"] == "reached" and m["global_replans"] == r.global_replans


def test_without_global_replanning_it_waits_until_the_timeout():
    r = hs.sim.simulate(aisles("adaptive", [LOWER_PALLET], timeout=30.0, replanning=False))
    assert not r.reached_goal and not r.collided
    assert r.timed_out and r.outcome == "failed" and "timed out" in r.outcome_reason
    assert r.uncertified_replans > 0 and r.global_replans == 0


def test_no_way_at_all_ends_blocked_quickly():
    scene = aisles("adaptive", [LOWER_PALLET, UPPER_PALLET])
    r = hs.sim.simulate(scene)
    assert r.outcome == "blocked" and not r.reached_goal and not r.collided
    assert "no path on the sensed map" in r.outcome_reason
    assert kinds(r).count(hs.sim.EventKind.blocked) == 1
    assert not r.timed_out and r.time < scene.simulation.timeout - 5.0


def test_se2_replan_runs_and_is_judged_on_the_truth():
    r = hs.sim.simulate(_se2_scene([LOWER_PALLET]))
    assert r.outcome in ("reached", "blocked", "failed")
    assert r.replans > 0 and r.global_replans >= 1
    # Judged on the true geometry: the clearance series comes from the true obstacles.
    assert r.min_clearance == pytest.approx(min(r.clearance), abs=1e-12)
    if r.outcome == "reached":
        assert not r.collided and r.object_true[:, 1].max() > 1.5


def _se2_scene(pallets):
    s = aisles("none", pallets)
    s.replanning.every_replan = True
    return s


def test_se2_replan_is_a_scenario_method():
    assert "se2_replan" in METHODS
    sc = load_scenario("doorway")
    scene = sc.scene("se2_replan")
    assert scene.replanning.every_replan and scene.optimizer.model == "none"
    assert not sc.scene("adaptive").replanning.every_replan


def test_bad_replanning_settings_are_named():
    s = aisles("adaptive", [LOWER_PALLET])
    s.replanning.max_replans = 0
    with pytest.raises(ValueError, match="replanning.max_replans"):
        s.validate()
