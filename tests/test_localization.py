"""From Python: the localisation and formation settings, the result's
localisation error series and final errors, validation naming the field, the figure."""
import math

import numpy as np
import pytest

import hyperspring as hs
from hyperspring.localization_plot import plot_localization_error


def drifting_doorway(seed=0, **loc):
    """The doorway test scene with the map right, drift 0.03 m/sqrt(m), 0.015 rad/sqrt(m), 2 cm noise."""
    prior = [hs.sim.BoxObstacle(center=(3.15, -1.8), size_x=0.3, size_y=2.4),
             hs.sim.BoxObstacle(center=(3.15, 1.8), size_x=0.3, size_y=2.4)]
    s = hs.Scene(
        workspace=hs.Workspace(lower=(-1.5, -3.0), upper=(7.5, 3.0)),
        start=(0.0, 0.0, 0.0),
        goal=(6.0, 0.0, 0.0),
        laser=hs.sim.LaserSettings(beams=360, angle_increment=2 * math.pi / 360, noise_std=0.02),
        localization=hs.sim.LocalizationSettings(drift_xy=0.03, drift_theta=0.015, **loc),
        seed=seed,
    )
    s.obstacles = hs.ObstacleSet(boxes=prior)
    s.prior_map = hs.ObstacleSet(boxes=prior)
    return s


def test_defaults():
    loc, ctl = hs.sim.LocalizationSettings(), hs.sim.ControllerSettings()
    assert loc.model == "map_correction"
    assert loc.correction_rate == 5.0 and loc.correction_beam_stride == 4
    assert ctl.formation == hs.sim.FormationControl.automatic
    assert ctl.compliance == pytest.approx(1e-4)
    assert "correction_rate" in repr(loc) and "formation" in repr(ctl)


def test_map_correction_in_the_loop_and_the_series():
    r = hs.Simulator(drifting_doorway(2)).run()
    assert r.localization_model == "map_correction" and r.relative_formation
    assert r.localization_corrections > 0
    T = r.t.shape[0]
    assert r.localization_error.shape == (T, 2)
    assert r.object_localization_error.shape == (T, 2)
    assert r.localization_rejections.shape == (T,)
    assert r.max_localization_error == pytest.approx(r.localization_error.max())
    assert r.final_localization_error == pytest.approx(r.object_localization_error[-1, 0], abs=1e-3)
    assert r.reached_goal and not r.dropped
    assert r.final_believed_position_error <= 0.05


def test_open_loop_is_still_available():
    s = drifting_doorway(2, model="open_loop_drift")
    c = s.controller
    c.formation = hs.sim.FormationControl.independent
    s.controller = c
    r = hs.Simulator(s).run()
    assert r.localization_model == "open_loop_drift" and not r.relative_formation
    assert r.localization_corrections == 0
    d = r.robot1_believed[:, :2] - r.robot1_true[:, :2]
    np.testing.assert_allclose(r.localization_error[:, 0], np.hypot(d[:, 0], d[:, 1]))


@pytest.mark.parametrize("field,value", [("correction_rate", 0.0), ("correction_beam_stride", 0),
                                         ("correction_min_points", 1), ("correction_max_distance", -1.0),
                                         ("correction_min_inlier_fraction", 2.0)])
def test_bad_localization_settings_name_the_field(field, value):
    s = drifting_doorway()
    loc = s.localization
    setattr(loc, field, value)
    s.localization = loc
    with pytest.raises(ValueError, match=f"localization.{field}"):
        hs.Simulator(s)


@pytest.mark.parametrize("field", ["relative_heading_noise", "compliance"])
def test_bad_controller_settings_name_the_field(field):
    s = drifting_doorway()
    c = s.controller
    setattr(c, field, -1.0)
    s.controller = c
    with pytest.raises(ValueError, match=f"controller.{field}"):
        hs.Simulator(s)


def test_figure(tmp_path):
    r = hs.Simulator(drifting_doorway(1)).run()
    out = plot_localization_error(r, tmp_path / "loc.png", goal_tolerance=0.05)
    assert out.exists() and out.stat().st_size > 1000


ROOT = __import__("pathlib").Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("name", ["paper", "doorway", "depot", "corridor_turn", "slalom"])
def test_every_shipped_scenario_has_a_realistic_variant(name):
    from hyperspring.scenario import load_scenario
    sc = load_scenario(ROOT / "scenarios" / f"{name}.yaml")
    assert sc.realistic == {"laser": {"noise_std": 0.02}, "localization": {"drift_xy": 0.03, "drift_theta": 0.015}}
    plain, real = sc.scene(), sc.with_overrides(realistic=True).scene()
    assert plain.localization.drift_xy == 0.0 and plain.laser.noise_std == 0.0
    assert real.localization.drift_xy == 0.03 and real.localization.drift_theta == 0.015
    assert real.laser.noise_std == 0.02 and real.laser.beams == plain.laser.beams
    quick = sc.with_overrides(quick=True, realistic=True)
    assert quick.scene().laser.beams == sc.with_overrides(quick=True).scene().laser.beams
    assert quick.scene().laser.noise_std == 0.02 and quick.localization["drift_xy"] == 0.03
    assert "realistic=True" in repr(quick)


def test_localisation_keys_in_a_scenario_file():
    from hyperspring.scenario import ScenarioError, parse_scenario
    text = (ROOT / "scenarios" / "paper.yaml").read_text()
    text = text.replace("localization: {drift_xy: 0.0, drift_theta: 0.0}",
                        "localization: {drift_xy: 0.01, drift_theta: 0.0, model: open_loop_drift, correction_rate: 2,"
                        " correction_beam_stride: 3, correction_min_points: 12, correction_max_distance: 0.3,"
                        " correction_min_inlier_fraction: 0.4}")
    text = text.replace("controller: {control_rate: 20, replan_rate: 2, cruise_speed: 0.4}",
                        "controller: {control_rate: 20, replan_rate: 2, cruise_speed: 0.4, formation: relative,"
                        " relative_heading_noise: 0.001, compliance: 0.0}")
    s = parse_scenario(text, base_dir=ROOT / "scenarios").scene()
    loc, ctl = s.localization, s.controller
    assert loc.model == "open_loop_drift" and loc.correction_rate == 2
    assert (loc.correction_beam_stride, loc.correction_min_points) == (3, 12)
    assert loc.correction_max_distance == 0.3 and loc.correction_min_inlier_fraction == 0.4
    assert ctl.formation == hs.sim.FormationControl.relative
    assert ctl.relative_heading_noise == 0.001 and ctl.compliance == 0.0
    with pytest.raises(ScenarioError, match="localization.model"):
        parse_scenario(text.replace("model: open_loop_drift", "model: amcl"), base_dir=ROOT / "scenarios")
    with pytest.raises(ScenarioError, match="controller.formation"):
        parse_scenario(text.replace("formation: relative", "formation: tight"), base_dir=ROOT / "scenarios")


def test_cli_run_realistic(tmp_path, capsys):
    from hyperspring import cli
    rc = cli.main(["run", str(ROOT / "scenarios" / "doorway.yaml"), "--quick", "--realistic", "--out", str(tmp_path)])
    assert rc == cli.EXIT_OK, capsys.readouterr().err
    assert (tmp_path / "result.npz").exists()
