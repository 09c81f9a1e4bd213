"""The ``ekf`` localisation model from Python: the scenario key and its settings, validation
naming the field, and the believed covariance in the result."""
from pathlib import Path

import numpy as np
import pytest

import hyperspring as hs
from hyperspring.scenario import ScenarioError, parse_scenario

ROOT = Path(__file__).resolve().parents[1]


def misplaced_doorway_text(**loc):
    """scenarios/doorway.yaml (the prior map's door 0.4 m off) with drift, 2 cm noise and `loc`."""
    text = (ROOT / "scenarios" / "doorway.yaml").read_text()
    keys = ", ".join(f"{k}: {v}" for k, v in {"drift_xy": 0.03, "drift_theta": 0.015, **loc}.items())
    assert "\nlocalization:" not in text   # only the realistic: section has one
    return text + f"\nlocalization: {{{keys}}}\n"


def test_model_key_and_settings_from_a_scenario_file():
    s = parse_scenario(misplaced_doorway_text(model="ekf", ekf_gate=6.63, ekf_gating="false",
                                              ekf_measurement_floor=0.02, ekf_laser_odometry="false"),
                       base_dir=ROOT / "scenarios").scene()
    loc = s.localization
    assert loc.model == "ekf"
    assert loc.ekf_gate == 6.63 and loc.ekf_gating is False
    assert loc.ekf_measurement_floor == 0.02 and loc.ekf_laser_odometry is False
    d = hs.sim.LocalizationSettings()
    assert d.model == "map_correction"   # the default model is unchanged
    assert d.ekf_gating and d.ekf_gate == 9.0 and d.ekf_laser_odometry
    assert "ekf_gate" in repr(d)


@pytest.mark.parametrize("key,value", [("ekf_gate", 0), ("ekf_gate", -1.0), ("ekf_measurement_floor", 0.0)])
def test_bad_ekf_settings_name_the_field(key, value):
    with pytest.raises(ScenarioError, match=f"localization.{key}"):
        parse_scenario(misplaced_doorway_text(model="ekf", **{key: value}), base_dir=ROOT / "scenarios").scene()
    with pytest.raises(ScenarioError, match="localization.model"):
        parse_scenario(misplaced_doorway_text(model="kalman"), base_dir=ROOT / "scenarios")


def test_believed_covariance_in_the_result():
    sc = parse_scenario(misplaced_doorway_text(model="ekf"), base_dir=ROOT / "scenarios")
    s = sc.scene("hyperelliptic")
    laser = s.laser
    laser.noise_std = 0.02
    s.laser = laser
    r = hs.Simulator(s).run()
    assert r.localization_model == "ekf"
    T = r.t.shape[0]
    assert r.localization_std.shape == (T, 6)
    assert np.all(r.localization_std >= 0.0) and np.all(np.isfinite(r.localization_std))
    P = r.final_localization_covariance
    assert P.shape == (6, 3)
    for block in (P[:3], P[3:]):
        assert np.allclose(block, block.T, atol=1e-12)
        assert np.all(np.linalg.eigvalsh(block) > 0.0)
    np.testing.assert_allclose(np.sqrt(np.diag(P[:3])), r.localization_std[-1, :3], rtol=1e-9)
    assert r.localization_corrections > 0 and r.localization_laser_odometry > 0
    # The prior map's door is 0.4 m off: the belief must not follow it.
    assert r.final_localization_error < 0.03
    assert r.reached_goal and r.goal_position_error <= s.controller.goal_tolerance + 0.02


def test_other_models_report_position_only_covariance():
    s = parse_scenario(misplaced_doorway_text(model="open_loop_drift"), base_dir=ROOT / "scenarios").scene()
    r = hs.Simulator(s).run()
    assert r.localization_model == "open_loop_drift"
    assert np.all(r.localization_std[:, 2] == 0.0)
    np.testing.assert_allclose(r.localization_std[:, 0], r.localization_std[:, 1])
    assert r.localization_gated == 0 and r.localization_laser_odometry == 0


def test_doorway_misplaced_family_scenes():
    from hyperspring.evaluation.families import load_family

    fam = load_family(ROOT / "scenarios" / "families" / "doorway_misplaced.yaml")
    for i in range(3):
        gs = fam.scene(i)
        s = gs.scenario().scene()
        assert s.localization.model == "ekf"
        assert (s.localization.drift_xy, s.localization.drift_theta, s.laser.noise_std) == (0.03, 0.015, 0.02)
        assert 0.3 <= gs.params["door_offset"] <= 0.6 and 1.4 <= gs.params["goal_after"] <= 2.2
        # the hall is wider than the laser's range: no side wall in range of the path
        assert s.workspace.upper[1] - 0.0 > s.laser.range_max and s.goal[0] == pytest.approx(3.0 + gs.params["goal_after"])


SCENE = 21   # a doorway_misplaced scene (development seed) where the three differ


def _doorway_misplaced_run(index: int, model: str, gating: bool = True):
    from hyperspring.evaluation.families import load_family

    fam = load_family(ROOT / "scenarios" / "families" / "doorway_misplaced.yaml")
    gs = fam.scene(index)   # the family's development seed
    s = gs.scenario().scene("adaptive")
    loc = s.localization
    loc.model = model
    loc.ekf_gating = gating
    s.localization = loc
    a = gs.params["wall_angle"]
    r = hs.Simulator(s).run()
    e = np.asarray(r.object_believed)[-1, :2] - np.asarray(r.object_true)[-1, :2]
    return r, s.controller.goal_tolerance, abs(float(e @ np.array([np.cos(a), np.sin(a)])))


def test_doorway_misplaced_ekf_ends_within_tolerance_where_map_correction_follows_the_door():
    ekf, tol, ekf_along = _doorway_misplaced_run(SCENE, "ekf")
    mc, _, mc_along = _doorway_misplaced_run(SCENE, "map_correction")
    assert ekf.localization_model == "ekf" and mc.localization_model == "map_correction"
    assert ekf.reached_goal and not ekf.collided and ekf.goal_position_error <= tol
    assert ekf_along < 0.03 and ekf.localization_laser_odometry > 0
    # map correction registers the true jambs onto the mapped ones: the belief follows the door along its wall
    assert not (mc.reached_goal and not mc.collided)
    assert mc_along > 0.1
    # with the gate off the ekf lets the map's error in along the wall
    off, _, off_along = _doorway_misplaced_run(SCENE, "ekf", gating=False)
    assert not off.reached_goal and off_along > 2 * ekf_along
