"""Every ROS 2 process of hyperspring discovers on localhost only, with a domain id of its own."""
from __future__ import annotations

import os
import subprocess
import sys
import time

import pytest

from ros_helpers import needs_ros2

from hyperspring.ros import live


def test_discovery_environment_is_localhost_only_with_the_given_domain():
    env = live.discovery_environment(42, {"PATH": "/bin", "ROS_LOCALHOST_ONLY": "0"})
    assert env["ROS_AUTOMATIC_DISCOVERY_RANGE"] == "LOCALHOST"
    assert env["ROS_LOCALHOST_ONLY"] == "1"
    assert env["ROS_DOMAIN_ID"] == "42" and env["PATH"] == "/bin"
    assert env["FASTDDS_BUILTIN_TRANSPORTS"] == "UDPv4"  # UDP on loopback, no shared memory
    for bad in (0, 101, -1, True, 3.0):
        with pytest.raises(ValueError, match="domain id"):
            live.discovery_environment(bad, {})
    lo, hi = live.DOMAIN_RANGE
    ids = {live.pick_domain_id(s) for s in range(1000)}
    assert min(ids) == lo and max(ids) == hi - 1


def test_check_discovery_names_the_wrong_setting(monkeypatch):
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET")
    monkeypatch.setenv("ROS_LOCALHOST_ONLY", "1")
    monkeypatch.setenv("ROS_DOMAIN_ID", "5")
    with pytest.raises(RuntimeError, match="ROS_AUTOMATIC_DISCOVERY_RANGE"):
        live.check_discovery()
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    monkeypatch.setenv("FASTDDS_BUILTIN_TRANSPORTS", "SHM")
    with pytest.raises(RuntimeError, match="FASTDDS_BUILTIN_TRANSPORTS"):
        live.check_discovery()
    monkeypatch.setenv("FASTDDS_BUILTIN_TRANSPORTS", "UDPv4")
    live.check_discovery()


PROBE = r'''
import os, sys, time, rclpy
rclpy.init()
n = rclpy.create_node("probe")
end = time.monotonic() + float(sys.argv[1])
seen = set()
while time.monotonic() < end:
    rclpy.spin_once(n, timeout_sec=0.1)
    seen |= {name for name, ns in n.get_node_names_and_namespaces()}
print(" ".join(sorted(seen)), os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE"), os.environ.get("ROS_DOMAIN_ID"))
'''


@needs_ros2
def test_a_node_runs_localhost_only_and_only_its_domain_sees_it():
    dom = live.pick_domain_id(os.getpid() + 3)
    other = live.DOMAIN_RANGE[0] + (dom - live.DOMAIN_RANGE[0] + 50) % (live.DOMAIN_RANGE[1] - live.DOMAIN_RANGE[0])
    env = {k: v for k, v in os.environ.items() if not k.startswith("ROS_")}
    planner = subprocess.Popen([sys.executable, "-m", "hyperspring", "ros", "planner", "doorway", "--quick",
                                "--domain-id", str(dom), "--duration", "20"], env=env,
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        time.sleep(1.0)
        same = subprocess.run([sys.executable, "-c", PROBE, "4"], env=live.discovery_environment(dom, env),
                              capture_output=True, text=True, timeout=30)
        elsewhere = subprocess.run([sys.executable, "-c", PROBE, "2"], env=live.discovery_environment(other, env),
                                   capture_output=True, text=True, timeout=30)
    finally:
        planner.terminate()
        log = planner.communicate(timeout=20)[1].decode(errors="replace")
    assert "hyperspring_planner" in same.stdout.split(), same.stdout + same.stderr
    assert "hyperspring_planner" not in elsewhere.stdout.split()
    # given no ROS variables, the node set localhost-only discovery on its own domain before rclpy.init
    assert f"ROS_DOMAIN_ID={dom} ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST ROS_LOCALHOST_ONLY=1" in log, log
