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
