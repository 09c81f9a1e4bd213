"""``hyperspring ros controller``: path tracking and formation control for both robots.

From ``/robot1/plan``, ``/robot2/plan`` and ``/object/plan`` (one correction: the same stamp
on all three) and the robots' odometry it commands ``/robot1/cmd_vel`` and ``/robot2/cmd_vel``
(geometry_msgs/Twist in each robot's ``base_link``). The tracking law is the simulator's
(docs/simulator.md, "Tracking"): a carrot moves along the object's path at the cruise speed,
braking toward the end and waiting while a robot lags more than the lookahead; each robot's
setpoint is its support point of the carrot pose (the rigid formation s1, s2 on the object's
axis) and its command is the setpoint's feed-forward velocity plus kp times the position error
on the believed pose. One command pair per odometry pair (the same stamp on both robots).
"""
from __future__ import annotations

import math
import time
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from ..scenario import Scenario
from . import live

__all__ = ["Tracker", "run_controller"]


class Tracker:
    """The carrot tracker (the simulator's tracking law, in Python)."""

    def __init__(self, sc: Scenario, dt: float) -> None:
        c = sc.controller
        self.s = sc.supports
        self.cruise, self.kp, self.lookahead = float(c["cruise_speed"]), float(c["kp"]), float(c["lookahead"])
        self.max_acceleration = float(sc.robots["max_acceleration"])
        self.dt = dt
        self.poses = np.zeros((0, 3))
        self.sigma = 0.0
        self.seg = np.zeros(0)

    def set_path(self, poses: np.ndarray) -> None:
        """Tracks ``poses`` (N, 3) from its start."""
        self.poses = np.asarray(poses, dtype=float)
        P, Q = self.support(self.poses, 0), self.support(self.poses, 1)
        self.seg = np.maximum(np.hypot(*np.diff(P, axis=0).T), np.hypot(*np.diff(Q, axis=0).T))
        self.sigma = 0.0

    def support(self, poses: np.ndarray, robot: int) -> np.ndarray:
        p = np.atleast_2d(poses)
        return p[:, :2] + self.s[robot] * np.column_stack([np.cos(p[:, 2]), np.sin(p[:, 2])])

    def reference(self, s: float) -> np.ndarray:
        m = len(self.poses)
        if s >= m - 1:
            return self.poses[-1]
        j = int(math.floor(max(s, 0.0)))
        f = max(s, 0.0) - j
        return (1.0 - f) * self.poses[j] + f * self.poses[j + 1]

    def _advance(self, believed: List[np.ndarray]) -> None:
        ref = self.reference(self.sigma)
        lag = max(float(np.hypot(*(self.support(ref, i)[0] - believed[i][:2]))) for i in (0, 1))
        if lag > self.lookahead:
            return
        j0 = int(math.floor(self.sigma))
        remaining = float(self.seg[j0:].sum() - self.seg[j0] * (self.sigma - j0)) if j0 < len(self.seg) else 0.0
        budget = min(self.cruise, max(math.sqrt(self.max_acceleration * max(remaining, 0.0)), 0.02)) * self.dt
        m = len(self.poses)
        while budget > 0.0 and self.sigma < m - 1:
            j = int(math.floor(self.sigma))
            length = float(self.seg[j])
            rest = (1.0 - (self.sigma - j)) * length
            if length <= 1e-12 or budget >= rest:
                budget -= max(rest, 0.0)
                self.sigma = float(j + 1)
            else:
                self.sigma += budget / length
                budget = 0.0

    def step(self, believed: List[np.ndarray]) -> Tuple[np.ndarray, np.ndarray]:
        """World-frame support velocities [m/s] of both robots for one control period."""
        if len(self.poses) < 2:
            return np.zeros(2), np.zeros(2)
        old = self.reference(self.sigma)
        self._advance(believed)
        new = self.reference(self.sigma)
        out = []
        for i in (0, 1):
            sp_new, sp_old = self.support(new, i)[0], self.support(old, i)[0]
            out.append((sp_new - sp_old) / self.dt + self.kp * (sp_new - believed[i][:2]))
        return out[0], out[1]


class _ControllerNode:
    def __init__(self, sc: Scenario, tracker: Tracker, lockstep: bool = False) -> None:
        import rclpy.node
        from geometry_msgs.msg import Twist
        from nav_msgs.msg import Odometry, Path

        self.tracker = tracker
        self.node = n = rclpy.node.Node("hyperspring_controller")
        rel = live.qos("reliable")
        self.pub = [n.create_publisher(Twist, f"/robot{i + 1}/cmd_vel", rel) for i in (0, 1)]
        self.odom: List[Dict[int, np.ndarray]] = [{}, {}]
        self.plans: Dict[int, Dict[str, np.ndarray]] = {}
        self.plan_key = -1          # stamp [ns] of the correction being tracked
        self.sent: Optional[Tuple[int, List[Any]]] = None  # the last odometry stamp answered, and the answer
        self.pending: Optional[Tuple[int, List[np.ndarray], float]] = None  # waiting for its stamp's plan
        self.lockstep = lockstep
        self.dt_ns = int(round(tracker.dt * 1e9))
        c = sc.controller
        self.replan_every = max(1, round(float(c["control_rate"]) / float(c["replan_rate"])))
        self.plan_wait = 1.5  # [s] wall: lockstep gives up waiting for a scan period's plan after this
        self.commands = 0
        for i in (0, 1):
            n.create_subscription(Odometry, f"/robot{i + 1}/odom", lambda m, i=i: self._on_odom(i, m), rel)
        for topic in ("/object/plan", "/robot1/plan", "/robot2/plan"):
            n.create_subscription(Path, topic, lambda m, k=topic: self._on_plan(k, m), rel)
        if lockstep:
            n.create_timer(0.02, self._on_timer)
        if sc.path is not None:
            tracker.set_path(sc.preplanned().object_poses)

    @staticmethod
    def _key(t: Any) -> int:
        return int(t.sec) * 1_000_000_000 + int(t.nanosec)

    def _on_plan(self, topic: str, msg: Any) -> None:
        k = self._key(msg.header.stamp)
        if k <= self.plan_key:  # a correction already tracked (sent again) or an older one
            return
        got = self.plans.setdefault(k, {})
        got[topic] = live.path_poses(msg)
        if len(got) == 3:
            obj = got["/object/plan"]
            if len(obj) >= 2 and np.all(np.isfinite(obj)):
                self.tracker.set_path(obj)
                self.plan_key = k
            self.plans = {kk: v for kk, v in self.plans.items() if kk > k}
            if self.pending is not None and self.pending[0] <= k:
                self._command(*self.pending[:2])

    def _on_timer(self) -> None:
        if self.pending is not None and time.monotonic() - self.pending[2] > self.plan_wait:
            self.node.get_logger().warn(f"no plan for the scans of stamp {self.pending[0]} ns within "
                                        f"{self.plan_wait:g} s: commanding on the previous one")
            self._command(*self.pending[:2])

    def _scan_period(self, k: int) -> bool:
        """Whether the odometry stamp ``k`` [ns] is one of the simulator's scan periods (lockstep)."""
        step = round((k - live.SIM_EPOCH * 1_000_000_000) / self.dt_ns)
        return step >= 0 and step % self.replan_every == 0

    def _on_odom(self, i: int, msg: Any) -> None:
        k = self._key(msg.header.stamp)
        self.odom[i][k] = live.odometry_pose(msg)
        if k not in self.odom[1 - i]:
            return
        believed = [self.odom[0].pop(k), self.odom[1].pop(k)]
        for d in self.odom:
            for old in [kk for kk in d if kk < k]:
                del d[old]
        if self.sent is not None and self.sent[0] == k:  # the same state again: the same answer
            for r in (0, 1):
                self.pub[r].publish(self.sent[1][r])
            return
        if self.pending is not None:
            if self.pending[0] == k:  # the same state again: still waiting for its plan
                return
            self._command(*self.pending[:2])  # a newer state came first: answer the waiting one now
        if self.lockstep and self._scan_period(k) and self.plan_key < k:
            self.pending = (k, believed, time.monotonic())
            return
        self._command(k, believed)

    def _command(self, k: int, believed: List[np.ndarray]) -> None:
        from geometry_msgs.msg import Twist

        self.pending = None
        v = self.tracker.step(believed)
        out = []
        for r in (0, 1):
            c, s = math.cos(believed[r][2]), math.sin(believed[r][2])
            tw = Twist()
            tw.linear.x, tw.linear.y = float(c * v[r][0] + s * v[r][1]), float(-s * v[r][0] + c * v[r][1])
            self.pub[r].publish(tw)
            out.append(tw)
        self.sent = (k, out)
        self.commands += 1


def run_controller(sc: Scenario, *, domain_id: Optional[int] = None, duration: float = 120.0,
                   ros_args: Sequence[str] = (), lockstep: bool = False) -> int:
    """Runs the controller node for ``duration`` wall seconds (then it stops); returns the commands sent.

    ``lockstep`` (with ``hyperspring ros sim`` in lockstep): the odometry of a scan period (the
    simulator's replan steps, from the stamp) is answered once the planner's correction of that
    stamp arrived (at most 1.5 s later), as the in-process simulator replans before it tracks."""
    if not (duration > 0 and math.isfinite(duration)):
        raise ValueError(f"--duration must be a finite number of seconds > 0, got {duration!r}")
    live.require_rclpy()
    live.apply_discovery(domain_id)
    import rclpy

    rclpy.init(args=["hyperspring", "--ros-args", *ros_args] if ros_args else [])
    try:
        c = _ControllerNode(sc, Tracker(sc, 1.0 / float(sc.controller["control_rate"])), lockstep)
        live.spin_for(c.node, duration)
        c.node.destroy_node()
        return c.commands
    finally:
        rclpy.try_shutdown()
