"""The planner node over real DDS on loopback, seen by a plain rclpy client (its own process, no
hyperspring import): it publishes the robots' odometry and scans, and receives the plans, the
footprint, the markers and the status with the documented frames, stamps and QoS."""
from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from ros_helpers import needs_ros2

from hyperspring.ros import live
from hyperspring.scenario import load_scenario
from hyperspring.shipped import resolve

pytestmark = needs_ros2

CLIENT = textwrap.dedent(r'''
    import json, math, sys, time
    import rclpy
    from rclpy.qos import QoSProfile, DurabilityPolicy, ReliabilityPolicy, qos_profile_sensor_data
    from nav_msgs.msg import Odometry, Path
    from sensor_msgs.msg import LaserScan
    from geometry_msgs.msg import PolygonStamped
    from visualization_msgs.msg import MarkerArray
    from diagnostic_msgs.msg import DiagnosticArray

    poses = json.loads(sys.argv[1])          # both robots' poses (x, y, yaw)
    wall = json.loads(sys.argv[2])           # one wall segment: points (x, y) in map
    rclpy.init()
    node = rclpy.create_node("plain_client")
    rel = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
    latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    odom = [node.create_publisher(Odometry, f"/robot{i + 1}/odom", rel) for i in (0, 1)]
    scan = [node.create_publisher(LaserScan, f"/robot{i + 1}/scan", qos_profile_sensor_data) for i in (0, 1)]
    got = {}
    def keep(topic):
        def cb(msg):
            got.setdefault(topic, msg)
        return cb
    for topic in ("/robot1/plan", "/robot2/plan", "/object/plan"):
        node.create_subscription(Path, topic, keep(topic), rel)
    node.create_subscription(PolygonStamped, "/object/footprint", keep("/object/footprint"), latched)
    node.create_subscription(MarkerArray, "/hyperspring/markers", keep("/hyperspring/markers"), rel)
    node.create_subscription(DiagnosticArray, "/diagnostics", keep("/diagnostics"), rel)
    stamp = rclpy.time.Time(seconds=1767225600, nanoseconds=0).to_msg()
    def send():
        for i, (x, y, yaw) in enumerate(poses):
            m = Odometry()
            m.header.frame_id, m.header.stamp, m.child_frame_id = "map", stamp, f"robot{i + 1}/base_link"
            m.pose.pose.position.x, m.pose.pose.position.y = x, y
            m.pose.pose.orientation.z, m.pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
            odom[i].publish(m)
        for i, (x, y, yaw) in enumerate(poses):
            s = LaserScan()
            s.header.frame_id, s.header.stamp = f"robot{i + 1}/base_link", stamp
            s.angle_min, s.angle_increment, s.range_min, s.range_max = -math.pi, 2 * math.pi / 360, 0.05, 8.0
            s.angle_max = s.angle_min + 359 * s.angle_increment
            ranges = []
            for k in range(360):          # a ray caster against the wall points: nearest point within 1 degree
                a = yaw + s.angle_min + k * s.angle_increment
                best = float("inf")
                for px, py in wall:
                    dx, dy = px - x, py - y
                    r = math.hypot(dx, dy)
                    if abs(math.remainder(math.atan2(dy, dx) - a, 2 * math.pi)) < 0.5 * s.angle_increment:
                        best = min(best, r)
                ranges.append(best if best <= s.range_max else float("inf"))
            s.ranges = ranges
            scan[i].publish(s)
    end = time.monotonic() + 30.0
    want = {"/robot1/plan", "/robot2/plan", "/object/plan", "/object/footprint", "/hyperspring/markers", "/diagnostics"}
    last = 0.0
    while time.monotonic() < end and not want <= set(got):
        if time.monotonic() - last > 0.5 and node.count_subscribers("/robot1/scan") > 0:
            send(); last = time.monotonic()
        rclpy.spin_once(node, timeout_sec=0.05)
    qos = {}
    for topic in sorted(want):
        infos = node.get_publishers_info_by_topic(topic)
        qos[topic] = [(int(i.qos_profile.reliability), int(i.qos_profile.durability)) for i in infos]
    out = {"missing": sorted(want - set(got)), "qos": qos}
    for topic in ("/robot1/plan", "/robot2/plan", "/object/plan"):
        if topic in got:
            m = got[topic]
            out[topic] = {"frame": m.header.frame_id, "sec": m.header.stamp.sec, "n": len(m.poses),
                          "first": [m.poses[0].pose.position.x, m.poses[0].pose.position.y]}
    if "/object/footprint" in got:
        m = got["/object/footprint"]
        out["footprint"] = {"frame": m.header.frame_id, "points": [[p.x, p.y] for p in m.polygon.points]}
    if "/hyperspring/markers" in got:
        out["markers"] = sorted({(mk.ns, mk.header.frame_id) for mk in got["/hyperspring/markers"].markers})
    if "/diagnostics" in got:
        out["status"] = {kv.key: kv.value for kv in got["/diagnostics"].status[0].values}
    print(json.dumps(out))
    node.destroy_node(); rclpy.shutdown()
''')


def test_plain_client_receives_plans_footprint_markers_and_status(tmp_path):
    sc = load_scenario(resolve("doorway")).with_overrides(quick=True)
    start = np.asarray(sc.start, dtype=float)
    u = np.array([math.cos(start[2]), math.sin(start[2])])
    robots = [[*(start[:2] + s * u), float(start[2])] for s in sc.supports]
    wall = [[float(start[0] + 1.0), float(y)] for y in np.arange(start[1] - 1.5, start[1] + 1.5, 0.02)]
    dom = live.pick_domain_id(os.getpid() + 7)
    env = live.discovery_environment(dom)
    planner = subprocess.Popen([sys.executable, "-m", "hyperspring", "ros", "planner", "doorway", "--quick",
                                "--domain-id", str(dom), "--duration", "40"], env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:
        client = subprocess.run([sys.executable, "-c", CLIENT, json.dumps(robots), json.dumps(wall)], env=env,
                                capture_output=True, text=True, timeout=60)
    finally:
        planner.terminate()
        log = planner.communicate(timeout=20)[0].decode(errors="replace")
    assert client.returncode == 0, client.stderr + log
    assert "hyperspring" not in CLIENT.replace("/hyperspring/markers", "").replace("hyperspring planner", "")
    out = json.loads(client.stdout.strip().splitlines()[-1])
    assert out["missing"] == [], (out, log)
    for topic in ("/robot1/plan", "/robot2/plan", "/object/plan"):
        assert out[topic]["frame"] == "map" and out[topic]["n"] >= 2
        assert out[topic]["sec"] == live.SIM_EPOCH  # the plans carry the scan's stamp (not 1970)
    # robot 1's plan starts at robot 1, robot 2's at robot 2 (s1, s2 on the object's axis)
    assert np.allclose(out["/robot1/plan"]["first"], robots[0][:2], atol=0.3)
    assert np.allclose(out["/robot2/plan"]["first"], robots[1][:2], atol=0.3)
    fp = np.asarray(out["footprint"]["points"])
    assert out["footprint"]["frame"] == "map" and fp.shape == (4, 2)
    assert np.allclose(fp.mean(axis=0), start[:2], atol=1e-6)
    assert math.isclose(np.linalg.norm(fp[1] - fp[0]), sc.object["length"], rel_tol=1e-5)
    assert {ns for ns, frame in out["markers"]} >= {"object", "robot1", "robot2", "certified_clearance"}
    assert all(frame == "map" for _, frame in out["markers"])
    st = out["status"]
    assert st["method"] == "adaptive" and st["certified"] in ("True", "False")
    assert float(st["scan_points"]) > 50 and float(st["latency"]) > 0 and int(st["attempts"]) >= 1
    assert math.isfinite(float(st["clearance"]))
    # QoS: plans reliable + volatile, footprint reliable + transient local (1: reliable, 1: transient local, 2: volatile)
    assert out["qos"]["/object/plan"] == [[1, 2]] and out["qos"]["/object/footprint"] == [[1, 1]]


TOPICS_PROBE = r'''
import sys, time, rclpy
rclpy.init()
n = rclpy.create_node("topics_probe")
end = time.monotonic() + 15
names = set()
wanted = {"/tb1/scan", "/object_path", "/robot2/scan"}  # discovery brings a node's topics one by one
while time.monotonic() < end and not wanted <= names:
    rclpy.spin_once(n, timeout_sec=0.2)
    names = {t for t, _ in n.get_topic_names_and_types()}
print(" ".join(sorted(names)))
'''


def test_the_planner_takes_ros_remapping_arguments():
    dom = live.pick_domain_id(os.getpid() + 19)
    env = live.discovery_environment(dom)
    planner = subprocess.Popen([sys.executable, "-m", "hyperspring", "ros", "planner", "doorway", "--quick",
                                "--domain-id", str(dom), "--duration", "30", "--ros-args", "-r",
                                "/robot1/scan:=/tb1/scan", "-r", "/object/plan:=/object_path"], env=env,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        probe = subprocess.run([sys.executable, "-c", TOPICS_PROBE], env=env, capture_output=True, text=True,
                               timeout=40)
    finally:
        planner.terminate()
        planner.wait(timeout=20)
    names = set(probe.stdout.split())
    assert {"/tb1/scan", "/object_path", "/robot2/scan"} <= names, probe.stdout + probe.stderr
    assert "/robot1/scan" not in names and "/object/plan" not in names


PARAM_CLIENT = r'''
import json, sys, time, rclpy
from rcl_interfaces.srv import DescribeParameters, GetParameters, SetParameters
from rcl_interfaces.msg import Parameter, ParameterValue, ParameterType
rclpy.init()
n = rclpy.create_node("param_client")
def call(srv, name, req):
    c = n.create_client(srv, f"/hyperspring_planner/{name}")
    if not c.wait_for_service(timeout_sec=20):
        raise SystemExit(f"no service {name}")
    f = c.call_async(req)
    rclpy.spin_until_future_complete(n, f, timeout_sec=20)
    return f.result()
d = call(DescribeParameters, "describe_parameters", DescribeParameters.Request(names=["potential.n", "controller.kp"]))
out = {"describe": [(x.name, x.description, [(r.from_value, r.to_value) for r in x.floating_point_range]) for x in d.descriptors]}
def set_n(v):
    p = Parameter(name="potential.n", value=ParameterValue(type=ParameterType.PARAMETER_DOUBLE, double_value=v))
    return [r.successful for r in call(SetParameters, "set_parameters", SetParameters.Request(parameters=[p])).results]
out["set_bad"] = set_n(0.5)
out["set_good"] = set_n(6.0)
g = call(GetParameters, "get_parameters", GetParameters.Request(names=["potential.n"]))
out["value"] = g.values[0].double_value
print(json.dumps(out))
'''


def test_parameters_carry_descriptions_and_ranges_over_ros():
    dom = live.pick_domain_id(os.getpid() + 23)
    env = live.discovery_environment(dom)
    planner = subprocess.Popen([sys.executable, "-m", "hyperspring", "ros", "planner", "doorway", "--quick",
                                "--domain-id", str(dom), "--duration", "40"], env=env,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        client = subprocess.run([sys.executable, "-c", PARAM_CLIENT], env=env, capture_output=True, text=True,
                                timeout=60)
    finally:
        planner.terminate()
        planner.wait(timeout=20)
    assert client.returncode == 0, client.stderr
    out = json.loads(client.stdout.strip().splitlines()[-1])
    (n_name, n_doc, n_range), (kp_name, kp_doc, kp_range) = out["describe"]
    assert n_name == "potential.n" and "shape exponent" in n_doc and n_range[0][0] == 1.0
    assert kp_name == "controller.kp" and "gain" in kp_doc and kp_range[0][0] == 0.0
    assert out["set_bad"] == [False] and out["set_good"] == [True] and out["value"] == 6.0
