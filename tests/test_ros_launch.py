"""``hyperspring ros launch``: planner, simulator and controller as three processes over DDS on
loopback reach the in-process run's outcome, and the bag holds every topic with its QoS."""
from __future__ import annotations

import json
import subprocess
import sys

import pytest

from ros_helpers import needs_ros2

from hyperspring.ros import live
from hyperspring.ros.recorder import LIVE_TOPICS
from hyperspring.runs import run_scenario
from hyperspring.scenario import load_scenario
from hyperspring.shipped import resolve

pytestmark = needs_ros2

#: the tolerances docs/ros.md states between a launch and the in-process run (measured on doorway,
#: paper, depot: times 0.7 to 1.7 % shorter over DDS, clearances within 0.012 m)
TIME_TOLERANCE = 0.05      # relative, on the simulated time to the goal
CLEARANCE_TOLERANCE = 0.02  # [m], on the smallest object clearance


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
    assert met["late_commands"] == 0 and met["late_plans"] == 0, logs

    from mcap.reader import make_reader

    with open(out / "run.mcap", "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        channels = {c.topic: c for c in summary.channels.values()}
        counts = {summary.channels[cid].topic: n for cid, n in summary.statistics.channel_message_counts.items()}
        clock = [m.log_time for _, _, m in reader.iter_messages(topics=["/clock"], log_time_order=False)]
    # Every live topic is a channel of the bag with its QoS metadata, and holds messages.
    assert set(channels) == set(LIVE_TOPICS), sorted(channels)
    assert "durability: 1" in channels["/map"].metadata["offered_qos_profiles"]       # transient local
    assert "reliability: 2" in channels["/robot1/scan"].metadata["offered_qos_profiles"]  # best effort
    assert counts.get("/map") == 1, counts  # the latched map
    assert all(counts.get(t, 0) > 0 for t in LIVE_TOPICS), counts
    # Everything the simulator published is in the bag (the recorder was matched before its first
    # message and drained after its last): the simulator's log states what it published.
    published = json.loads(next(line for line in logs.splitlines() if line.startswith("sim: published "))[15:])
    for topic, n in published.items():
        if "scan" not in topic:  # best effort: not resent when lost
            assert counts.get(topic) == n, (topic, counts.get(topic), n)
    # /clock on simulated time from 2026 (not 1970), running forward, covers the run tick by tick.
    epoch = live.SIM_EPOCH * 1_000_000_000
    assert clock == sorted(clock) and clock[0] == epoch, clock[:3]
    assert abs((clock[-1] - epoch) * 1e-9 - met["time"]) < 1e-6, (clock[-1], met["time"])
    dt = 1.0 / float(sc.controller["control_rate"])
    assert len(set(clock)) == round(met["time"] / dt) + 1, (len(set(clock)), met["time"])
    if "/tf" in LIVE_TOPICS:  # tf2_msgs built: live /tf with REP 105 frames, /tf_static with the lasers
        from mcap_ros2.decoder import DecoderFactory

        with open(out / "run.mcap", "rb") as f:
            reader = make_reader(f, decoder_factories=[DecoderFactory()])
            first = {}
            for _, channel, _, msg in reader.iter_decoded_messages(topics=["/tf", "/tf_static"]):
                first.setdefault(channel.topic, msg)
        assert {(t.header.frame_id, t.child_frame_id) for t in first["/tf"].transforms} == {
            ("map", "object"), ("map", "robot1/odom"), ("robot1/odom", "robot1/base_link"),
            ("map", "robot2/odom"), ("robot2/odom", "robot2/base_link")}
        assert {(t.header.frame_id, t.child_frame_id) for t in first["/tf_static"].transforms} == {
            ("robot1/base_link", "robot1/laser"), ("robot2/base_link", "robot2/laser")}
        assert counts["/tf"] == counts["/clock"] and counts["/tf_static"] == 1, counts
