"""``hyperspring ros sim``: the Box2D simulator of a scenario as a ROS 2 node on simulated time.

The simulator runs under external control (``Simulator.command_supports``: its own replanner
and tracker are off); the robots are driven by ``/robot1/cmd_vel`` and ``/robot2/cmd_vel``
(geometry_msgs/Twist in each robot's ``base_link``: linear x, y [m/s]). Every control period
it publishes ``/clock``, both robots' odometry (the believed poses: drift and map correction
as the scenario sets them), the true state (``/sim/truth``) and ``/tf`` (REP 105, when
tf2_msgs is built: :mod:`hyperspring.ros.tf_live`); at the replan rate both scans; once, the
prior map and ``/tf_static`` (latched). In lockstep (the default) each period waits for a
command from each robot, and each scan period for the planner's ``/object/plan``, up to a
wall-clock timeout, so the closed loop runs in simulated time at whatever speed DDS allows.
"""
from __future__ import annotations

import json
import math
import sys
import time
from pathlib import Path
from typing import Any, Dict, List, Optional

import numpy as np

from .. import _core
from ..planning import rasterize
from ..scenario import Scenario
from . import live, tf_live
from .recorder import READY_TOPIC

__all__ = ["run_sim", "SimStats"]


class SimStats:
    """What a sim run counted: steps, late commands and plans, wall time [s]."""

    def __init__(self) -> None:
        self.steps = 0
        self.late_commands = 0
        self.late_plans = 0
        self.plans = 0
        self.wall = 0.0


def _grid_message(sc: Scenario, resolution: float, t: Any) -> Any:
    from nav_msgs.msg import OccupancyGrid

    grid = rasterize(sc.prior_map, sc.workspace, resolution)
    cells = np.asarray(grid.cells, dtype=np.int8)
    m = OccupancyGrid()
    m.header.frame_id, m.header.stamp = "map", t
    m.info.map_load_time = t
    m.info.resolution = float(grid.resolution)
    m.info.height, m.info.width = int(cells.shape[0]), int(cells.shape[1])
    m.info.origin.position.x, m.info.origin.position.y = float(grid.origin[0]), float(grid.origin[1])
    m.info.origin.orientation.w = 1.0
    m.data = cells.ravel().tolist()
    return m


def _scan_message(s: Any, robot: int, period: float, t: Any) -> Any:
    from sensor_msgs.msg import LaserScan

    m = LaserScan()
    m.header.frame_id, m.header.stamp = f"robot{robot + 1}/laser", t  # at base_link (identity)
    m.angle_min, m.angle_max, m.angle_increment = float(s.angle_min), float(s.angle_max), float(s.angle_increment)
    m.time_increment, m.scan_time = 0.0, float(period)
    m.range_min, m.range_max = float(s.range_min), float(s.range_max)
    m.ranges = np.asarray(s.ranges, dtype=np.float32).tolist()
    return m


def _odometry(pose: np.ndarray, twist: np.ndarray, robot: int, t: Any) -> Any:
    from nav_msgs.msg import Odometry

    m = Odometry()
    m.header.frame_id, m.header.stamp = "map", t
    m.child_frame_id = f"robot{robot + 1}/base_link"
    m.pose.pose = live.pose_stamped(pose[0], pose[1], pose[2], "map", t).pose
    c, s = math.cos(pose[2]), math.sin(pose[2])
    m.twist.twist.linear.x = float(c * twist[0] + s * twist[1])
    m.twist.twist.linear.y = float(-s * twist[0] + c * twist[1])
    return m


def _truth(st: Any, t: Any) -> Any:
    from geometry_msgs.msg import PoseArray

    m = PoseArray()
    m.header.frame_id, m.header.stamp = "map", t
    m.poses = [live.pose_stamped(p[0], p[1], p[2], "map", t).pose
               for p in (np.asarray(x, dtype=float) for x in (st.object_true, st.robot1_true, st.robot2_true))]
    return m


class _SimNode:
    def __init__(self, sc: Scenario, method: str) -> None:
        import rclpy.node
        from geometry_msgs.msg import PoseArray, Twist
        from nav_msgs.msg import OccupancyGrid, Odometry, Path
        from rosgraph_msgs.msg import Clock
        from sensor_msgs.msg import LaserScan

        self.sc = sc
        self.sim = _core.Simulator(sc.scene(method))
        self.sim.command_supports([0.0, 0.0], [0.0, 0.0])
        self.dt = 1.0 / float(sc.controller["control_rate"])
        self.replan_every = max(1, round(float(sc.controller["control_rate"]) / float(sc.controller["replan_rate"])))
        self.node = n = rclpy.node.Node("hyperspring_sim")
        rel = live.qos("reliable")
        self.pub_clock = n.create_publisher(Clock, "/clock", live.qos("clock"))
        self.pub_map = n.create_publisher(OccupancyGrid, "/map", live.qos("latched"))
        self.pub_odom = [n.create_publisher(Odometry, f"/robot{i + 1}/odom", rel) for i in (0, 1)]
        self.pub_scan = [n.create_publisher(LaserScan, f"/robot{i + 1}/scan", live.qos("sensor")) for i in (0, 1)]
        self.pub_truth = n.create_publisher(PoseArray, "/sim/truth", rel)
        self.pub_tf: Optional[Any] = None
        self.pub_tf_static: Optional[Any] = None
        if tf_live.available():
            tf_type = tf_live.message_type()
            self.pub_tf = n.create_publisher(tf_type, "/tf", live.qos("tf"))
            self.pub_tf_static = n.create_publisher(tf_type, "/tf_static", live.qos("latched"))
        else:
            n.get_logger().warn("tf2_msgs is not built (python -m hyperspring.ros.tf2_build): no /tf, /tf_static")
        self.cmd: List[np.ndarray] = [np.zeros(2), np.zeros(2)]  # world-frame support velocities [m/s]
        self.cmd_count = [0, 0]
        self.plan_count = 0
        self.last_pose: List[np.ndarray] = [np.zeros(3), np.zeros(3)]
        for i in (0, 1):
            n.create_subscription(Twist, f"/robot{i + 1}/cmd_vel", lambda m, i=i: self._on_cmd(i, m), rel)
        n.create_subscription(Path, "/object/plan", self._on_plan, rel)
        self.recorder_ready = False
        self.published: Dict[str, int] = {}

    def watch_recorder(self) -> None:
        """Listens for the recorder's ready message (``hyperspring ros record``)."""
        from std_msgs.msg import String

        def on_ready(_msg: Any) -> None:
            self.recorder_ready = True

        self.node.create_subscription(String, READY_TOPIC, on_ready, live.qos("latched"))

    def publishers(self) -> Dict[str, Any]:
        """Every publisher by topic."""
        out: Dict[str, Any] = {"/clock": self.pub_clock, "/map": self.pub_map, "/sim/truth": self.pub_truth}
        if self.pub_tf is not None:
            out["/tf"], out["/tf_static"] = self.pub_tf, self.pub_tf_static
        for i in (0, 1):
            out[f"/robot{i + 1}/odom"], out[f"/robot{i + 1}/scan"] = self.pub_odom[i], self.pub_scan[i]
        return out

    def count(self, topic: str) -> None:
        self.published[topic] = self.published.get(topic, 0) + 1

    def _on_cmd(self, i: int, msg: Any) -> None:
        yaw = float(self.last_pose[i][2])
        vx, vy = float(msg.linear.x), float(msg.linear.y)
        if not (math.isfinite(vx) and math.isfinite(vy)):
            self.node.get_logger().error(f"robot{i + 1}/cmd_vel ignored: not finite ({vx}, {vy})")
            return
        c, s = math.cos(yaw), math.sin(yaw)
        self.cmd[i] = np.array([c * vx - s * vy, s * vx + c * vy])
        self.cmd_count[i] += 1

    def _on_plan(self, _msg: Any) -> None:
        self.plan_count += 1

    def stamp(self, t: float) -> Any:
        return live.stamp(live.SIM_EPOCH + t)

    def publish_state(self, scans: bool) -> None:
        from rosgraph_msgs.msg import Clock

        st = self.sim.state()
        t = self.stamp(float(st.time))
        self.pub_clock.publish(Clock(clock=t))
        self.count("/clock")
        for i, key in enumerate(("robot1_believed", "robot2_believed")):
            self.last_pose[i] = np.asarray(getattr(st, key), dtype=float)
            self.pub_odom[i].publish(_odometry(self.last_pose[i], self.cmd[i], i, t))
            self.count(f"/robot{i + 1}/odom")
        self.pub_truth.publish(_truth(st, t))
        self.count("/sim/truth")
        if self.pub_tf is not None:
            self.pub_tf.publish(tf_live.sim_transforms(st, t))
            self.count("/tf")
        if scans:
            period = self.replan_every * self.dt
            for i in (0, 1):
                self.pub_scan[i].publish(_scan_message(self.sim.scan(i), i, period, t))
                self.count(f"/robot{i + 1}/scan")

    def flush(self, timeout: float = 5.0) -> None:
        """Waits (up to ``timeout`` s) until every reliable subscriber acknowledged what was published."""
        from rclpy.duration import Duration

        end = time.monotonic() + timeout
        for topic, pub in self.publishers().items():
            if "scan" not in topic:  # best effort: nothing to acknowledge
                pub.wait_for_all_acked(Duration(seconds=max(0.01, end - time.monotonic())))


def _wait(node: Any, done: Any, timeout: float) -> bool:
    import rclpy

    end = time.monotonic() + timeout
    while not done():
        left = end - time.monotonic()
        if left <= 0:
            return False
        rclpy.spin_once(node, timeout_sec=min(0.05, left))
    return True


def run_sim(sc: Scenario, method: str, *, result_path: Optional[str] = None, domain_id: Optional[int] = None,
            duration: float = 120.0, step_timeout: float = 2.0, lockstep: bool = True,
            startup: float = 10.0, wait_recorder: bool = False) -> SimStats:
    """Runs the simulator node until the run finishes or ``duration`` wall seconds pass (then it
    is stopped); writes the result (``runs.save_result``) to ``result_path`` when given.

    ``wait_recorder``: before anything is published, wait (``startup`` s, else RuntimeError) until
    the recorder says it is matched to every topic and each of this node's publishers is matched
    to it too; at the end, wait until the reliable subscribers acknowledged the last messages."""
    for name, v in (("--duration", duration), ("--step-timeout", step_timeout), ("--startup", startup)):
        if not (v > 0 and math.isfinite(v)):
            raise ValueError(f"{name} must be a finite number of seconds > 0, got {v!r}")
    if result_path and Path(result_path).suffix != ".npz":
        raise ValueError(f"--result {result_path!r} must end in .npz")
    live.require_rclpy()
    live.apply_discovery(domain_id)
    import rclpy
    from rclpy.executors import ExternalShutdownException

    from ..runs import from_simulation, save_result

    rclpy.init(args=[])
    stats = SimStats()
    try:
        s = _SimNode(sc, method)
        if wait_recorder:
            _wait_recorder(s, startup)
        s.pub_map.publish(_grid_message(sc, 0.05, s.stamp(0.0)))
        s.count("/map")
        if s.pub_tf_static is not None:
            s.pub_tf_static.publish(tf_live.static_transforms(s.stamp(0.0)))
            s.count("/tf_static")
        t0 = time.monotonic()
        if lockstep:
            _start(s, startup)
        end = time.monotonic() + duration
        try:
            while not s.sim.finished and time.monotonic() < end:
                _period(s, stats, lockstep, step_timeout)
        except (KeyboardInterrupt, ExternalShutdownException):
            pass  # stopped from outside: the run so far is the result
        if not s.sim.finished:
            s.sim.request_stop()
            s.sim.step()
        stats.wall, stats.plans = time.monotonic() - t0, s.plan_count
        if rclpy.ok():
            s.publish_state(scans=False)
            s.flush()
        print(f"sim: published {json.dumps(s.published, sort_keys=True)}", file=sys.stderr, flush=True)
        if result_path:
            saved = from_simulation(s.sim.result(), sc, method)
            saved.meta.update(transport="ros2", late_commands=stats.late_commands, late_plans=stats.late_plans)
            Path(result_path).parent.mkdir(parents=True, exist_ok=True)
            save_result(result_path, saved)
        s.node.destroy_node()
    finally:
        rclpy.try_shutdown()
    return stats


def _wait_recorder(s: _SimNode, startup: float) -> None:
    """Waits until the recorder is ready and matched to each publisher (RuntimeError after ``startup`` s)."""
    s.watch_recorder()
    pubs = s.publishers()

    def missing() -> List[str]:
        # planner (with use_sim_time) + recorder on /clock, /map, scans; controller + recorder on odometry
        want = {"/clock": 2, "/map": 2, "/sim/truth": 1, "/robot1/odom": 2, "/robot2/odom": 2, "/robot1/scan": 2,
                "/robot2/scan": 2, "/tf": 1, "/tf_static": 1}
        out = [f"{t} ({p.get_subscription_count()} of {want[t]} subscribers)" for t, p in pubs.items()
               if p.get_subscription_count() < want[t]]
        return out + ([] if s.recorder_ready else ["the recorder's ready message"])

    if not _wait(s.node, lambda: not missing(), startup):
        raise RuntimeError(f"not matched within {startup:g} s: {', '.join(missing())}")


def _start(s: _SimNode, startup: float) -> None:
    """Lockstep's first period: waits (up to ``startup`` s) for the planner and the controller to
    be matched, then publishes the start state until both answer."""
    n = s.node

    def matched() -> bool:
        return (all(p.get_subscription_count() >= 2 for p in s.pub_odom) and s.pub_scan[1].get_subscription_count() >= 1
                and n.count_publishers("/object/plan") >= 1
                and all(n.count_publishers(f"/robot{i + 1}/cmd_vel") >= 1 for i in (0, 1)))

    end = time.monotonic() + startup
    _wait(n, matched, startup)
    while time.monotonic() < end and not (min(s.cmd_count) > 0 and s.plan_count > 0):
        s.publish_state(scans=True)
        _wait(n, lambda: min(s.cmd_count) > 0 and s.plan_count > 0, min(1.0, max(0.01, end - time.monotonic())))
    if not (min(s.cmd_count) > 0 and s.plan_count > 0):
        raise RuntimeError(f"no {'plan' if min(s.cmd_count) > 0 else 'command'} within {startup:g} s of the start "
                           "(are the planner and the controller running on this domain?)")
    _wait(n, lambda: False, 0.3)  # answers to repeated start states arrive now, not during the run


def _period(s: _SimNode, stats: SimStats, lockstep: bool, step_timeout: float) -> None:
    """One control period: publish the state, wait for the commands (and a plan), step."""
    scans = stats.steps % s.replan_every == 0
    if stats.steps > 0:
        s.publish_state(scans)
    if lockstep:
        want_cmd = [c + 1 for c in s.cmd_count] if stats.steps > 0 else list(s.cmd_count)
        want_plan = s.plan_count + 1 if scans and stats.steps > 0 else s.plan_count
        if not _wait(s.node, lambda: all(c >= w for c, w in zip(s.cmd_count, want_cmd)), step_timeout):
            stats.late_commands += 1
        if not _wait(s.node, lambda: s.plan_count >= want_plan, step_timeout):
            stats.late_plans += 1
    else:
        import rclpy

        rclpy.spin_once(s.node, timeout_sec=0.0)
    s.sim.command_supports(s.cmd[0], s.cmd[1])
    s.sim.step()
    stats.steps += 1
