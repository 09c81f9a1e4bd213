"""The ROS 2 nodes over DDS on loopback: the planner node's scan-to-plan latency and the
closed loop's real-time factor (three processes, lockstep, simulated time), side by side with
the in-process simulator in one run.

Latency: this process plays both robots to a planner node (its own process, a private domain,
localhost-only discovery): it publishes both robots' odometry and the simulator's scans at the
scene's start and measures the wall time from the second scan's publication to the arrival of
``/object/plan`` carrying that scan's stamp, REPS times (median, p99). Real-time factor:
``hyperspring ros launch`` per scene (no bag; wall time of the whole launch, start-up included)
against ``Simulator.run`` in process.

    .venv/bin/python benchmarks/ros_nodes.py [--scene doorway] [--reps 100] [--loops doorway,paper]
        [--quick] [--out benchmarks/results/ros_nodes.md]
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import hyperspring as hs
from hyperspring.ros import live
from hyperspring.ros.sim_node import _odometry, _scan_message
from hyperspring.scenario import load_scenario
from hyperspring.shipped import resolve


def latency(scene: str, reps: int, quick: bool) -> list:
    sc = load_scenario(resolve(scene)).with_overrides(quick=quick)
    sim = hs.Simulator(sc.scene())
    st = sim.state()
    poses = [np.asarray(st.robot1_believed, dtype=float), np.asarray(st.robot2_believed, dtype=float)]
    scans = [sim.scan(0), sim.scan(1)]
    dom = live.pick_domain_id(os.getpid() + 11)
    env = live.discovery_environment(dom)
    cmd = [sys.executable, "-m", "hyperspring", "ros", "planner", scene, "--domain-id", str(dom), "--duration", "600"]
    planner = subprocess.Popen(cmd + (["--quick"] if quick else []), env=env, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
    live.apply_discovery(dom)
    import rclpy
    from nav_msgs.msg import Odometry, Path as PathMsg
    from sensor_msgs.msg import LaserScan

    rclpy.init(args=[])
    node = rclpy.create_node("latency_probe")
    odom = [node.create_publisher(Odometry, f"/robot{i + 1}/odom", live.qos("reliable")) for i in (0, 1)]
    scan = [node.create_publisher(LaserScan, f"/robot{i + 1}/scan", live.qos("sensor")) for i in (0, 1)]
    got: dict = {}
    node.create_subscription(PathMsg, "/object/plan",
                             lambda m: got.setdefault((m.header.stamp.sec, m.header.stamp.nanosec), time.perf_counter()),
                             live.qos("reliable"))
    out = []
    try:
        end = time.monotonic() + 30
        while node.count_subscribers("/robot2/scan") == 0 or node.count_publishers("/object/plan") == 0:
            rclpy.spin_once(node, timeout_sec=0.1)
            if time.monotonic() > end:
                raise RuntimeError("the planner node did not come up")
        for k in range(reps + 3):  # three warm-up corrections
            t = live.stamp(live.SIM_EPOCH + 0.1 * k)
            for i in (0, 1):
                odom[i].publish(_odometry(poses[i], np.zeros(2), i, t))
            scan[0].publish(_scan_message(scans[0], 0, 0.1, t))
            t0 = time.perf_counter()
            scan[1].publish(_scan_message(scans[1], 1, 0.1, t))
            key = (t.sec, t.nanosec)
            end = time.monotonic() + 10
            while key not in got and time.monotonic() < end:
                rclpy.spin_once(node, timeout_sec=0.01)
            if key in got and k >= 3:
                out.append(got[key] - t0)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        planner.terminate()
        planner.wait(timeout=20)
    return out


def in_process(scene: str, quick: bool) -> dict:
    sc = load_scenario(resolve(scene)).with_overrides(quick=quick)
    sim = hs.Simulator(sc.scene())
    t0 = time.perf_counter()
    ref = sim.run()
    wall_in = time.perf_counter() - t0
    return {"rtf_in_process": ref.time / wall_in, "reached_in_process": ref.reached_goal,
            "collided_in_process": ref.collided, "dropped_in_process": ref.dropped, "min_clearance_in_process": ref.min_clearance, "time_in_process": ref.time}


def loop(scene: str, quick: bool, ref: dict) -> dict:
    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        p = subprocess.run([sys.executable, "-m", "hyperspring", "ros", "launch", scene, "--out", d, "--no-bag",
                            "--timeout", "900"] + (["--quick"] if quick else []), capture_output=True, text=True)
        wall_ros = time.perf_counter() - t0
        met = json.loads((Path(d) / "metrics.json").read_text()) if (Path(d) / "metrics.json").is_file() else {}
    return {"scene": scene, "rc": p.returncode, "sim_time": met.get("time"), "wall_ros": wall_ros,
            "rtf_ros": (met.get("time") or 0.0) / wall_ros, "reached_ros": met.get("reached_goal"),
            "collided_ros": met.get("collided"), "dropped_ros": met.get("dropped"), "min_clearance_ros": met.get("min_clearance"), **ref}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", default="doorway")
    ap.add_argument("--reps", type=int, default=100)
    ap.add_argument("--loops", default="doorway")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    scenes = [s for s in a.loops.split(",") if s]
    refs = {name: in_process(name, a.quick) for name in scenes}  # before this process starts ROS 2
    lat = latency(a.scene, a.reps, a.quick)
    ms = sorted(1e3 * x for x in lat)
    lines = [f"# ROS 2 nodes over DDS on loopback ({'quick' if a.quick else 'full'} settings)", "",
             f"`{' '.join(sys.argv)}`", "",
             f"Planner node scan-to-plan latency, {a.scene}, {len(ms)} corrections of {a.reps}: "
             f"median {statistics.median(ms):.1f} ms, p99 {ms[min(len(ms) - 1, int(0.99 * len(ms)))]:.1f} ms, "
             f"min {ms[0]:.1f} ms, max {ms[-1]:.1f} ms", "",
             "| scene | outcome ROS (reached, collided, dropped) | in process | sim time ROS / in process [s] | "
             "min clearance ROS / in process [m] | RTF ROS | RTF in process |", "|---|---|---|---|---|---|---|"]
    for name in scenes:
        r = loop(name, a.quick, refs[name])
        lines.append(f"| {name} | {r['reached_ros']}, {r['collided_ros']}, {r['dropped_ros']} | "
                     f"{r['reached_in_process']}, {r['collided_in_process']}, {r['dropped_in_process']} | {r['sim_time']} / {r['time_in_process']:.2f} | "
                     f"{r['min_clearance_ros']} / {r['min_clearance_in_process']:.3f} | {r['rtf_ros']:.2f} | "
                     f"{r['rtf_in_process']:.1f} |")
    text = "\n".join(lines) + "\n"
    print(text)
    if a.out:
        Path(a.out).parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(a.out).with_suffix(".tmp")
        tmp.write_text(text)
        os.replace(tmp, a.out)


if __name__ == "__main__":
    main()
