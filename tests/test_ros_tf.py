"""Live /tf: the simulator's REP 105 frames, read back by the planner's pose source (TfPoses), and
the tf2_msgs package built from the generator wheels (python -m hyperspring.ros.tf2_build)."""
from __future__ import annotations

import math
import types

import numpy as np
import pytest

from ros_helpers import needs_ros2

from hyperspring.ros import tf2_build, tf_live

pytestmark = needs_ros2
needs_tf2 = pytest.mark.skipif(not tf_live.available(), reason="tf2_msgs is not built in this environment "
                               "(scripts/setup.sh builds it: python -m hyperspring.ros.tf2_build)")


def test_compose_is_the_planar_rigid_motion():
    a = np.array([1.0, 2.0, math.pi / 2])
    b = np.array([0.5, 0.0, 0.25])
    np.testing.assert_allclose(tf_live.compose(a, b), [1.0, 2.5, math.pi / 2 + 0.25], atol=1e-12)


def test_tf2_sources_are_the_ros2_definition(tmp_path):
    src = tf2_build.write_sources(tmp_path / "tf2_msgs")
    assert (src / "msg" / "TFMessage.msg").read_text().strip() == "geometry_msgs/TransformStamped[] transforms"
    assert "rosidl_interface_packages" in (src / "package.xml").read_text()
    assert "rosidl_generate_interfaces(tf2_msgs" in (src / "CMakeLists.txt").read_text()
    assert not tf2_build.installed(tmp_path)


@needs_tf2
def test_the_simulators_tf_gives_back_the_true_pose_and_odom_the_believed_one():
    from builtin_interfaces.msg import Time

    true1, bel1 = np.array([2.0, 1.0, 0.3]), np.array([1.8, 1.1, 0.25])
    true2, bel2 = np.array([3.0, 1.5, 0.3]), np.array([3.1, 1.4, 0.35])
    state = types.SimpleNamespace(object_true=[2.5, 1.25, 0.3], robot1_true=true1, robot1_believed=bel1,
                                  robot2_true=true2, robot2_believed=bel2)
    msg = tf_live.sim_transforms(state, Time(sec=1767225600, nanosec=50_000_000))
    frames = {(t.header.frame_id, t.child_frame_id) for t in msg.transforms}
    assert frames == {("map", "object"), ("map", "robot1/odom"), ("robot1/odom", "robot1/base_link"),
                      ("map", "robot2/odom"), ("robot2/odom", "robot2/base_link")}
    poses = tf_live.TfPoses("map")
    poses.add(tf_live.static_transforms(Time(sec=1767225600)))
    assert poses.lookup("robot1/base_link") is None  # no chain to map yet
    assert poses.add(msg)
    for child, true, bel in (("robot1/base_link", true1, bel1), ("robot2/base_link", true2, bel2)):
        pose, stamp = poses.lookup(child)
        np.testing.assert_allclose(pose, true, atol=1e-9)  # map -> base_link: the true pose (REP 105)
        assert stamp == (1767225600, 50_000_000)
        odom_link = poses.links[child][1]
        np.testing.assert_allclose(odom_link, bel, atol=1e-9)  # odom -> base_link: the believed pose
    laser, _ = poses.lookup("robot1/laser")
    np.testing.assert_allclose(laser, true1, atol=1e-9)  # the laser at base_link
    assert tf_live.TfPoses("odom").lookup("robot1/base_link") is None


def test_the_recorder_subscribes_with_each_publishers_qos_and_a_deep_history():
    from hyperspring.ros import live, recorder

    for topic, (_, kind) in recorder.LIVE_TOPICS.items():
        mine, theirs = recorder.record_qos(kind), live.qos(kind)
        assert (mine.reliability, mine.durability) == (theirs.reliability, theirs.durability), topic
        assert mine.depth == recorder.RECORD_DEPTH >= 1000
    assert ("/tf" in recorder.LIVE_TOPICS) == tf_live.available()


TF_CLIENT = r'''
import json, math, sys, time
import rclpy
from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import Path
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

odom_in_map, robots = json.loads(sys.argv[1]), json.loads(sys.argv[2])  # (x, y, yaw) each; robots in odom
rclpy.init()
node = rclpy.create_node("tf_client")
rel = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
tf_pub = node.create_publisher(TFMessage, "/tf", rel)
scan = [node.create_publisher(LaserScan, f"/robot{i + 1}/scan", qos_profile_sensor_data) for i in (0, 1)]
got = {}
node.create_subscription(Path, "/robot1/plan", lambda m: got.setdefault("p1", m), rel)
node.create_subscription(Path, "/robot2/plan", lambda m: got.setdefault("p2", m), rel)
def tf(parent, child, x, y, yaw, stamp):
    t = TransformStamped()
    t.header.frame_id, t.header.stamp, t.child_frame_id = parent, stamp, child
    t.transform.translation.x, t.transform.translation.y = x, y
    t.transform.rotation.z, t.transform.rotation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return t
end, last, k = time.monotonic() + 30, 0.0, 0
while time.monotonic() < end and len(got) < 2:
    if time.monotonic() - last > 0.5 and node.count_subscribers("/tf") > 0:
        stamp = rclpy.time.Time(seconds=1767225600 + k).to_msg(); k += 1
        links = []
        for i, r in enumerate(robots):
            links += [tf("map", f"tb{i + 1}/odom", *odom_in_map, stamp), tf(f"tb{i + 1}/odom", f"tb{i + 1}/base_footprint", *r, stamp)]
        tf_pub.publish(TFMessage(transforms=links))
        for i in (0, 1):
            s = LaserScan()
            s.header.frame_id, s.header.stamp = f"tb{i + 1}/base_footprint", stamp
            s.angle_min, s.angle_increment, s.range_min, s.range_max = -math.pi, 2 * math.pi / 360, 0.05, 8.0
            s.angle_max = s.angle_min + 359 * s.angle_increment
            s.ranges = [float("inf")] * 360
            scan[i].publish(s)
        last = time.monotonic()
    rclpy.spin_once(node, timeout_sec=0.05)
print(json.dumps({k: [m.poses[0].pose.position.x, m.poses[0].pose.position.y] for k, m in got.items()}))
node.destroy_node(); rclpy.shutdown()
'''


@needs_tf2
def test_the_planner_takes_the_robots_poses_from_tf():
    import json
    import os
    import subprocess
    import sys

    from hyperspring.ros import live
    from hyperspring.scenario import load_scenario
    from hyperspring.shipped import resolve

    sc = load_scenario(resolve("doorway")).with_overrides(quick=True)
    start = np.asarray(sc.start, dtype=float)
    u = np.array([math.cos(start[2]), math.sin(start[2])])
    in_map = [np.array([*(start[:2] + s * u), start[2]]) for s in sc.supports]
    odom_in_map = np.array([0.4, -0.3, 0.2])  # map -> odom, as a localiser would publish it
    inv = tf_live.compose(np.array([0.0, 0.0, -odom_in_map[2]]), np.array([-odom_in_map[0], -odom_in_map[1], 0.0]))
    in_odom = [tf_live.compose(inv, p) for p in in_map]
    np.testing.assert_allclose(tf_live.compose(odom_in_map, in_odom[0]), in_map[0], atol=1e-12)
    dom = live.pick_domain_id(os.getpid() + 23)
    env = live.discovery_environment(dom)
    planner = subprocess.Popen([sys.executable, "-m", "hyperspring", "ros", "planner", "doorway", "--quick",
                                "--domain-id", str(dom), "--duration", "40", "--poses", "tf", "--base-frames",
                                "tb1/base_footprint", "tb2/base_footprint"], env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:
        client = subprocess.run([sys.executable, "-c", TF_CLIENT, json.dumps(odom_in_map.tolist()),
                                 json.dumps([p.tolist() for p in in_odom])], env=env, capture_output=True, text=True,
                                timeout=60)
    finally:
        planner.terminate()
        log = planner.communicate(timeout=20)[0].decode(errors="replace")
    assert client.returncode == 0, client.stderr + log
    out = json.loads(client.stdout.strip().splitlines()[-1])
    assert set(out) == {"p1", "p2"}, (out, log)
    # each robot's plan starts at its pose in map: the chain map -> tbN/odom -> tbN/base_footprint
    np.testing.assert_allclose(out["p1"], in_map[0][:2], atol=1e-6)
    np.testing.assert_allclose(out["p2"], in_map[1][:2], atol=0.3)
