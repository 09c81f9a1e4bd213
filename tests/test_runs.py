"""Saved results: real EventKind members, save/load round trip, metrics identical on core and saved results."""
from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest

import hyperspring as hs
from hyperspring import runs
from hyperspring.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.skipif(not hasattr(hs, "Simulator"), reason="no closed-loop simulator in this build")


@pytest.fixture(scope="module")
def doorway_none():
    """The doorway without avoidance: the object hits the door jamb (the file expects a collision)."""
    sc = load_scenario(ROOT / "scenarios" / "doorway.yaml")
    assert sc.expected["none"].collided is True
    core = hs.Simulator(sc.scene("none")).run()
    return sc, core


def test_series_and_summary_are_declared_result_fields():
    declared = {f["name"] for f in hs._core.fields(hs.SimulationResult)}
    assert set(runs.SERIES) <= declared and set(runs.SUMMARY) <= declared
    assert {"t", "joint_force", "localization_error", "localization_rejections"} <= set(runs.SERIES)
    core_names = set(dir(hs.SimulationResult))
    assert set(runs.SERIES) <= core_names and set(runs.SUMMARY) <= core_names


def test_metrics_equal_on_core_saved_and_loaded(doorway_none, tmp_path):
    sc, core = doorway_none
    assert core.collided
    saved = runs.from_simulation(core, sc, "none")
    loaded = runs.load_result(runs.save_result(tmp_path / "r.npz", saved))
    m_core, m_saved, m_loaded = (runs.metrics(r, sc, "none") for r in (core, saved, loaded))
    assert m_core == m_saved == m_loaded
    assert m_core["collided"] and m_core["matches_expected"]
    assert m_core["collision_events"], "a run that collided lists its collision events"
    assert {e["kind"] for e in m_core["collision_events"]} <= {"object_collision", "robot_collision"}
    n_collisions = sum(e.kind in runs.COLLISION_KINDS for e in core.events)
    assert len(m_core["collision_events"]) == min(20, n_collisions)


def test_event_kinds_stay_enum_members(doorway_none, tmp_path):
    sc, core = doorway_none
    saved = runs.from_simulation(core, sc, "none")
    loaded = runs.load_result(runs.save_result(tmp_path / "r.npz", saved))
    for r in (saved, loaded):
        assert len(r.events) == len(core.events) > 0
        for e, c in zip(r.events, core.events):
            assert isinstance(e.kind, hs.sim.EventKind) and e.kind == c.kind
            assert e.time == c.time and e.robot == c.robot and e.value == c.value
            np.testing.assert_array_equal(e.position, c.position)
    # stored by name in the file (no pickles), restored to the enum on load
    with np.load(tmp_path / "r.npz", allow_pickle=False) as z:
        assert set(z["event_kind"]) <= set(hs.sim.EventKind.__members__)


def test_round_trip_keeps_series_replans_and_meta(doorway_none, tmp_path):
    sc, core = doorway_none
    saved = runs.from_simulation(core, sc, "none")
    saved.meta["quick"] = True
    loaded = runs.load_result(runs.save_result(tmp_path / "r.npz", saved))
    for k in runs.SERIES:
        np.testing.assert_array_equal(getattr(loaded, k), np.asarray(getattr(core, k)))
    assert loaded.summary() == saved.summary()
    np.testing.assert_array_equal(loaded.preplanned.object_poses, core.preplanned.object_poses)
    assert len(loaded.replans_log) == len(core.replans_log)
    assert loaded.meta == {"scenario": "doorway", "scenario_file": str(ROOT / "scenarios" / "doorway.yaml"),
                           "method": "none", "seed": sc.seed, "quick": True}
    assert runs.succeeded(loaded) == runs.succeeded(core) is False


def test_event_kind_by_name():
    assert runs.event_kind("robot_collision") is hs.sim.EventKind.robot_collision
    assert runs.event_kind(hs.sim.EventKind.dropped) is hs.sim.EventKind.dropped
    with pytest.raises(ValueError, match="unknown event kind 'crash'"):
        runs.event_kind("crash")


def test_load_result_rejects_other_files(tmp_path):
    # Deliberately parallel to test_read_points_errors in tests/test_optimize_driver.py: both write
    # bad files and match each loader's own message; the loaders and messages differ.
    np.savez(tmp_path / "x.npz", a=np.zeros(3))
    with pytest.raises(ValueError, match="not a hyperspring result"):
        runs.load_result(tmp_path / "x.npz")
    (tmp_path / "y.npz").write_text("junk")
    with pytest.raises(ValueError, match="not a hyperspring result"):
        runs.load_result(tmp_path / "y.npz")


def test_progress_is_a_share_of_the_path():
    sc = load_scenario(ROOT / "scenarios" / "doorway.yaml")
    centre = sc.preplanned().object_poses
    meter = runs._ProgressLine(centre, sc.goal)
    assert meter.fraction(centre[0]) == pytest.approx(0.0, abs=1e-12)
    s = hs.geometry.arc_length(np.ascontiguousarray(centre[:, :2]))
    mid = len(centre) // 2
    assert meter.fraction(centre[mid]) == pytest.approx(s[mid] / s[-1], rel=1e-9)
    assert meter.fraction(centre[-1]) == pytest.approx(1.0)


def test_progress_lines_while_running():
    sc = load_scenario(ROOT / "scenarios" / "doorway.yaml")
    buf = io.StringIO()
    res = runs.run_scenario(sc, "hyperelliptic", progress=buf, progress_interval=2.0, progress_wall=0.0)
    lines = buf.getvalue().splitlines()
    assert res.reached_goal and len(lines) >= 3
    shares = [float(line.split("s  ")[1].split("%")[0]) for line in lines]
    assert shares == sorted(shares) and 0.0 <= shares[0] and shares[-1] <= 100.0
    assert shares[-1] > 80.0  # the last report is close to the goal, as a share of the whole path
    assert all("m to the goal" in line and "s wall" in line for line in lines)
    quiet = io.StringIO()  # by default a line waits for a second of wall time: this fast run prints none
    runs.run_scenario(sc, "hyperelliptic", progress=quiet, progress_interval=2.0)
    assert res.wall_time > 1.0 or quiet.getvalue() == ""


def test_saved_result_embeds_its_scenario(tmp_path):
    from hyperspring import cli

    src = tmp_path / "door.yaml"
    src.write_text((ROOT / "scenarios" / "doorway.yaml").read_text())
    sc = load_scenario(src)
    res = runs.run_scenario(sc, "none")
    path = runs.save_result(tmp_path / "out" / "result.npz", res)
    src.unlink()  # the YAML is gone: the result still knows its scenario
    loaded = runs.load_result(path)
    assert loaded.scenario_yaml == (ROOT / "scenarios" / "doorway.yaml").read_text()
    again = runs.scenario_of(loaded)
    assert again.name == "doorway"
    np.testing.assert_array_equal(again.preplanned().object_poses, sc.preplanned().object_poses)
    assert cli.main(["plot", str(path)]) == cli.EXIT_OK
    assert (tmp_path / "out" / "trajectory_none.png").is_file()
