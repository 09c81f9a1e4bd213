"""``hyperspring ros launch``: planner, simulator and controller as three processes over DDS on
loopback reach the in-process run's outcome, and the bag holds every topic with its QoS."""
from __future__ import annotations

import json
import subprocess
import sys

import pytest

from ros_helpers import needs_ros2

from hyperspring.ros import live
from hyperspring.runs import run_scenario
from hyperspring.scenario import load_scenario
from hyperspring.shipped import resolve

pytestmark = needs_ros2

#: the tolerances docs/ros.md states between a launch and the in-process run
TIME_TOLERANCE = 0.30      # relative, on the simulated time to the goal (docs/ros.md: measured spread)
CLEARANCE_TOLERANCE = 0.05  # [m], on the smallest object clearance


def test_launch_matches_the_in_process_run_and_records_a_bag(tmp_path):
    sc = load_scenario(resolve("doorway")).with_overrides(quick=True)
    ref = run_scenario(sc, sc.method)
    out = tmp_path / "launch"
    proc = subprocess.run([sys.executable, "-m", "hyperspring", "ros", "launch", "doorway", "--quick", "--out",
                           str(out), "--timeout", "90"], capture_output=True, text=True, timeout=150)
    logs = proc.stderr + "".join((out / f"{n}.log").read_text() for n in ("sim", "planner", "controller")
                                 if (out / f"{n}.log").is_file())
    met = json.loads((out / "metrics.json").read_text())
    assert (met["reached_goal"], met["collided"], met["dropped"]) == (ref.reached_goal, ref.collided, ref.dropped), logs
    assert proc.returncode == (0 if ref.reached_goal and not ref.collided and not ref.dropped else 1), logs
    assert abs(met["time"] - ref.time) <= TIME_TOLERANCE * ref.time, (met["time"], ref.time)
    assert abs(met["min_clearance"] - ref.min_clearance) <= CLEARANCE_TOLERANCE, (met["min_clearance"], ref.min_clearance)
    assert met["late_commands"] == 0, logs

    from mcap.reader import make_reader

    with open(out / "run.mcap", "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        channels = {c.topic: c for c in summary.channels.values()}
        counts = {channels_by_id.topic: n for channels_by_id, n in
                  ((summary.channels[cid], n) for cid, n in summary.statistics.channel_message_counts.items())}
        clock = [m.log_time for _, _, m in reader.iter_messages(topics=["/clock"], log_time_order=False)]
    # Every live topic is a channel of the bag with its QoS metadata.
    for topic in ("/clock", "/map", "/robot1/scan", "/robot2/scan", "/robot1/odom", "/robot1/cmd_vel",
                  "/object/plan", "/robot1/plan", "/hyperspring/markers", "/diagnostics", "/sim/truth"):
        assert topic in channels, (topic, sorted(channels))
    assert "durability: 1" in channels["/map"].metadata["offered_qos_profiles"]       # transient local
    assert "reliability: 2" in channels["/robot1/scan"].metadata["offered_qos_profiles"]  # best effort
    # What it recorded is on simulated time from 2026 (not 1970), running forward. Not asserted: that
    # messages are in the bag. The launch's recorder can miss part of a run or all of it (docs/ros.md,
    # "Known limits"); the outcome and metrics above come from the simulator node.
    assert clock == sorted(clock) and all(t >= live.SIM_EPOCH * 1_000_000_000 for t in clock), counts
