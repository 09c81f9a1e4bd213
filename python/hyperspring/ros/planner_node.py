"""``hyperspring ros planner``: the path-correction server as a ROS 2 node (docs/ros.md).

It keeps a path of the object's centre (the scenario's preplanned path, a ``/plan`` or a
straight line to a ``/goal_pose``), the robots' latest poses (``/robotN/odom``) and scans
(``/robotN/scan``), and at ``controller.replan_rate`` corrects the remaining path against the
scans' points with the chosen method. It publishes ``/robot1/plan``, ``/robot2/plan``,
``/object/plan``, the object's footprint, markers and a status. Parameters: the scenario
file's settings (:mod:`hyperspring.ros.params`).
"""
from __future__ import annotations

import math
import time
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from .. import _core
from ..correction import correct_path
from ..scenario import Scenario
from . import live, params, tf_live

__all__ = ["PlannerCore", "planner_groups", "run_planner"]


def planner_groups(sc: Scenario, method: str) -> Dict[str, Any]:
    """The settings objects whose fields are the planner's parameters, by group."""
    return {"potential": sc.potential_params(), "optimizer": sc.optimizer_settings(method),
            "controller": sc.scene(method).controller}


class PlannerCore:
    """The planner's state and one correction, without ROS (the node feeds it messages).

    A correction follows the simulator's replanner (docs/simulator.md, "Tracking", step 1):
    robot 1's believed position is located on the tracked path, the remaining path is the
    believed pose then the tracked points ahead (warm start: the last corrected path; cold:
    the given path's), with rest lengths from the given path's arc lengths; scan points that
    cannot reach a remaining pose are culled and the rest thinned to one per cell.
    """

    def __init__(self, sc: Scenario, method: str, groups: Dict[str, Any]) -> None:
        self.sc, self.method, self.groups = sc, method, groups
        self.s1, self.s2 = sc.supports
        self.robot: List[Optional[np.ndarray]] = [None, None]
        self.scans: List[Optional[np.ndarray]] = [None, None]
        self.scan_wall = 0.0  # wall time [s] of the newest scan
        self.points = int(sc.path["points"])
        self.given: Optional[np.ndarray] = None   # the path as given (object poses (N, 3))
        self.poses: Optional[np.ndarray] = None   # the tracked path (the last correction)
        self.pre_index = np.zeros(0)              # each tracked point's index on the given path
        self.s_robot = 0.0                        # robot 1's parameter on the tracked path

    def _support(self, poses: np.ndarray, s: float) -> np.ndarray:
        return poses[:, :2] + s * np.column_stack([np.cos(poses[:, 2]), np.sin(poses[:, 2])])

    def set_path(self, poses: np.ndarray) -> None:
        poses = np.asarray(poses, dtype=float)
        if poses.ndim != 2 or len(poses) < 2 or not np.all(np.isfinite(poses)):
            raise ValueError(f"a path needs >= 2 finite poses, got {len(poses)}")
        self.given, self.poses = poses.copy(), poses.copy()
        self.pre_index = np.arange(len(poses), dtype=float)
        self.s_robot = 0.0
        self.arc = [np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(self._support(poses, s), axis=0).T))])
                    for s in (self.s1, self.s2)]

    def set_goal(self, goal: np.ndarray, grid: Optional[Any] = None) -> None:
        """A path of ``path.points`` poses from the object's pose to ``goal``: planned on ``grid``
        (an OccupancyGrid, inflated by half the object's width; ValueError when no path) when given,
        else the straight line (headings interpolated)."""
        start = self.object_pose()
        if start is None:
            start = np.asarray(self.sc.start, dtype=float)
        if grid is not None:
            settings = _core.PlannerSettings(points=max(2, self.points), clearance=0.5 * self.sc.object["width"])
            res = _core.plan_path(grid, start[:2], goal[:2], settings, float(start[2]), float(goal[2]))
            self.set_path(np.column_stack([np.asarray(res.path, dtype=float), np.asarray(res.headings, dtype=float)]))
            return
        f = np.linspace(0.0, 1.0, max(2, self.points))[:, None]
        turn = math.remainder(float(goal[2] - start[2]), 2.0 * math.pi)
        xy = start[:2] + f * (goal[:2] - start[:2])
        self.set_path(np.column_stack([xy, start[2] + f[:, 0] * turn]))

    def object_pose(self) -> Optional[np.ndarray]:
        """The object's centre pose from both robots' positions (supports s1, s2 on its axis)."""
        if self.robot[0] is None or self.robot[1] is None:
            return None
        r1, r2 = self.robot[0][:2], self.robot[1][:2]
        axis = r2 - r1
        norm = float(np.hypot(*axis))
        if norm <= 1e-9:
            return None
        u = axis / norm
        return np.array([*(r1 - self.s1 * u), math.atan2(u[1], u[0])])

    def ready(self) -> bool:
        return self.poses is not None and self.object_pose() is not None

    def _arc(self, robot: int, x: float) -> float:
        a = self.arc[robot]
        return float(np.interp(x, np.arange(len(a)), a))

    def remaining(self) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(P (n, 2), theta (n,), rest lengths of P and Q (n - 1,)) of the path ahead of robot 1."""
        assert self.poses is not None and self.robot[0] is not None
        here = self.object_pose()
        assert here is not None
        P = self._support(self.poses, self.s1)
        m = len(P)
        r1 = self.robot[0][:2]
        best, s_robot = math.inf, self.s_robot
        for j in range(max(0, int(self.s_robot) - 2), min(m - 1, int(self.s_robot) + 40)):
            a, b = P[j], P[j + 1]
            e = b - a
            f = float(np.clip(np.dot(r1 - a, e) / max(float(np.dot(e, e)), 1e-300), 0.0, 1.0))
            d = float(np.hypot(*(a + f * e - r1)))
            if d < best:
                best, s_robot = d, j + f
        self.s_robot = s_robot
        j = min(m - 2, int(math.floor(s_robot)))
        f = s_robot - j
        pre_now = (1.0 - f) * self.pre_index[j] + f * self.pre_index[j + 1]
        K = min(m - 1, int(math.floor(s_robot)) + 1)
        if K < m - 1:  # nearly at point K: aim past it
            idx = int(round(self.pre_index[K]))
            whole = self.arc[0][idx] - self.arc[0][idx - 1] if idx > 0 else 0.0
            if self.arc[0][idx] - self._arc(0, pre_now) < 0.25 * whole:
                K += 1
        pre = np.concatenate([[pre_now], self.pre_index[K:]])
        warm = bool(self.groups["controller"].warm_start)
        src = self.poses if warm else self.given
        assert src is not None
        ahead = src[K:] if warm else src[np.round(pre[1:]).astype(int)]
        ref = float(self.poses[j, 2] + f * (self.poses[j + 1, 2] - self.poses[j, 2]))
        theta = np.concatenate([[ref + math.remainder(float(here[2]) - ref, 2 * math.pi)], ahead[:, 2]])
        Pn = np.vstack([r1, self._support(ahead, self.s1)])
        l0 = [np.diff([self._arc(r, x) for x in pre]) for r in (0, 1)]
        self._pre_next = pre
        return np.ascontiguousarray(Pn), np.ascontiguousarray(theta), l0[0], l0[1]

    def cull_radius(self, potential: Any) -> float:
        c = self.groups["controller"]
        if self.method == "baseline":
            return float(self.groups["optimizer"].baseline_radius + max(abs(self.s1), abs(self.s2)) + c.cull_margin)
        return float((1.0 + potential.d_min) * math.hypot(potential.a, potential.b) + c.cull_margin)

    def sensed(self, P: np.ndarray, theta: np.ndarray, radius: float) -> np.ndarray:
        """The scans' points within ``radius`` of a remaining pose's centre, one per point_spacing cell."""
        pts = [p for p in self.scans if p is not None and len(p)]
        if not pts:
            return np.zeros((0, 2))
        out = np.vstack(pts)
        centres = P - self.s1 * np.column_stack([np.cos(theta), np.sin(theta)])
        d2 = ((out[:, None, :] - centres[None, :, :]) ** 2).sum(axis=2).min(axis=1)
        out = out[d2 <= radius * radius]
        spacing = float(self.groups["controller"].point_spacing)
        if spacing > 0 and len(out):
            _, first = np.unique(np.floor(out / spacing).astype(np.int64), axis=0, return_index=True)
            out = out[np.sort(first)]
        return np.ascontiguousarray(out)

    def correct(self) -> Dict[str, Any]:
        """One correction of the remaining path; the corrected paths and the status."""
        t0 = time.perf_counter()
        q = self.groups["potential"]
        potential = _core.HyperellipticPotential(q.length, q.width, n=q.n, B=q.B, d_max=q.d_max, d_min=q.d_min,
                                                 s1=q.s1, s2=q.s2, normalization=q.normalization)
        P, theta, l0p, l0q = self.remaining()
        points = self.sensed(P, theta, self.cull_radius(potential))
        res = correct_path(potential, P, theta, points, self.method, self.groups["optimizer"],
                           rest_lengths_p=l0p, rest_lengths_q=l0q)
        poses = np.asarray(res.object_poses, dtype=float)
        self.poses, self.pre_index, self.s_robot = poses, self._pre_next, 0.0
        L, H = self.sc.object["length"], self.sc.object["width"]
        if len(points):
            cert = _core.certify_path(np.ascontiguousarray(poses), L, H, points=points)
            clearance = float(cert.clearance_lower_bound)
        else:
            clearance = math.inf
        margin = float(self.groups["optimizer"].adaptive.clearance_margin)
        latency = time.perf_counter() - t0
        status = {"method": self.method, "certified": bool(clearance > margin), "clearance": clearance,
                  "attempts": len(res.attempts), "latency": latency, "scan_points": int(len(points)),
                  "scan_to_plan": time.monotonic() - self.scan_wall if self.scan_wall else math.nan}
        return {"object": poses, "P": np.asarray(res.P, dtype=float), "Q": np.asarray(res.Q, dtype=float),
                "status": status}


# --------------------------------------------------------------------------- the node
def _markers(core: PlannerCore, out: Dict[str, Any], frame: str, t: Any) -> Any:
    from visualization_msgs.msg import Marker, MarkerArray

    arr = MarkerArray()
    here = core.object_pose()
    L, H = core.sc.object["length"], core.sc.object["width"]
    radius = float(core.sc.robots["radius"])
    specs = [("object", Marker.CUBE, here, (L, H, 0.1), (0.9, 0.6, 0.1, 0.8))]
    for i in (0, 1):
        specs.append((f"robot{i + 1}", Marker.CYLINDER, core.robot[i], (2 * radius, 2 * radius, 0.2),
                      (0.2, 0.4, 0.9, 0.9)))
    for k, (ns, kind, pose, scale, rgba) in enumerate(specs):
        if pose is None:
            continue
        m = Marker(ns=ns, id=k, type=kind, action=Marker.ADD)
        m.header.frame_id, m.header.stamp = frame, t
        m.pose = live.pose_stamped(pose[0], pose[1], pose[2], frame, t).pose
        m.scale.x, m.scale.y, m.scale.z = (float(v) for v in scale)
        m.color.r, m.color.g, m.color.b, m.color.a = rgba
        arr.markers.append(m)
    st = out["status"]
    line = Marker(ns="certified_clearance", id=10, type=Marker.LINE_STRIP, action=Marker.ADD)
    line.header.frame_id, line.header.stamp = frame, t
    line.pose.orientation.w = 1.0
    line.scale.x = 0.03
    line.color.g, line.color.r, line.color.a = (0.8, 0.1, 1.0) if st["certified"] else (0.1, 0.9, 1.0)
    line.points = [live.pose_stamped(p[0], p[1], 0.0, frame, t).pose.position for p in out["object"]]
    text = Marker(ns="certified_clearance", id=11, type=Marker.TEXT_VIEW_FACING, action=Marker.ADD)
    text.header.frame_id, text.header.stamp = frame, t
    p0 = out["object"][0]
    text.pose = live.pose_stamped(p0[0], p0[1], 0.0, frame, t).pose
    text.pose.position.z = 0.5
    text.scale.z = 0.2
    text.color.r = text.color.g = text.color.b = text.color.a = 1.0
    text.text = (f"{'certified' if st['certified'] else 'not certified'} clearance {st['clearance']:.3f} m"
                 if math.isfinite(st["clearance"]) else "no scan points")
    arr.markers.extend([line, text])
    return arr


def _footprint(core: PlannerCore, frame: str, t: Any) -> Optional[Any]:
    from geometry_msgs.msg import Point32, PolygonStamped

    here = core.object_pose()
    if here is None:
        return None
    L, H = core.sc.object["length"], core.sc.object["width"]
    c, s = math.cos(here[2]), math.sin(here[2])
    m = PolygonStamped()
    m.header.frame_id, m.header.stamp = frame, t
    m.polygon.points = [Point32(x=float(here[0] + c * u - s * v), y=float(here[1] + s * u + c * v), z=0.0)
                        for u, v in ((-L / 2, -H / 2), (L / 2, -H / 2), (L / 2, H / 2), (-L / 2, H / 2))]
    return m


def _status(out: Dict[str, Any], t: Any) -> Any:
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus

    st = out["status"]
    d = DiagnosticStatus(name="hyperspring planner", hardware_id="hyperspring")
    d.level = DiagnosticStatus.OK if st["certified"] else DiagnosticStatus.WARN
    d.message = "certified" if st["certified"] else "not certified"
    d.values = live.key_values(st)
    arr = DiagnosticArray(status=[d])
    arr.header.stamp = t
    return arr


class _Node:
    """The rclpy node around a :class:`PlannerCore` (publishers, subscriptions, timer)."""

    def __init__(self, core: PlannerCore, frame: str, params_list: List[params.Parameter], poses: str = "odom",
                 base_frames: Sequence[str] = ("robot1/base_link", "robot2/base_link")) -> None:
        import rclpy.node
        from diagnostic_msgs.msg import DiagnosticArray
        from geometry_msgs.msg import PolygonStamped, PoseStamped
        from nav_msgs.msg import OccupancyGrid, Odometry, Path
        from sensor_msgs.msg import LaserScan
        from visualization_msgs.msg import MarkerArray

        self.core, self.frame = core, frame
        self.node = rclpy.node.Node("hyperspring_planner")
        params.declare_all(self.node, params_list)
        self.node.add_on_set_parameters_callback(self._on_set)
        n, rel = self.node, live.qos("reliable")
        self.pub = {k: n.create_publisher(Path, k, rel) for k in ("/robot1/plan", "/robot2/plan", "/object/plan")}
        self.pub_footprint = n.create_publisher(PolygonStamped, "/object/footprint", live.qos("latched"))
        self.pub_markers = n.create_publisher(MarkerArray, "/hyperspring/markers", rel)
        self.pub_status = n.create_publisher(DiagnosticArray, "/diagnostics", rel)
        self.map_msg: Optional[Any] = None
        self.plans = 0
        n.create_subscription(OccupancyGrid, "/map", self._on_map, live.qos("latched"))
        for i in (0, 1):
            n.create_subscription(LaserScan, f"/robot{i + 1}/scan", lambda m, i=i: self._on_scan(i, m),
                                  live.qos("sensor"))
            if poses == "odom":
                n.create_subscription(Odometry, f"/robot{i + 1}/odom", lambda m, i=i: self._on_pose(i, m), rel)
        self.tf = tf_live.TfPoses(frame)
        self.base_frames = [f.lstrip("/") for f in base_frames]
        if poses == "tf":
            tf_type = tf_live.message_type()
            n.create_subscription(tf_type, "/tf", self._on_tf, live.qos("tf"))
            n.create_subscription(tf_type, "/tf_static", self._on_tf, live.qos("latched"))
        n.create_subscription(PoseStamped, "/goal_pose", self._on_goal, rel)
        n.create_subscription(Path, "/plan", self._on_plan, rel)
        self.scan_msgs: List[Optional[Any]] = [None, None]
        self.stamp: Optional[Any] = None  # the newest scan's stamp: the plans carry it
        self.history: List[Dict[Any, np.ndarray]] = [{}, {}]
        self.done: Optional[Tuple[int, int]] = None  # the stamp of the scans of the last correction
        self.sent: List[Tuple[Any, Any]] = []        # what it published: (publisher, message)
        self.waiting: Optional[List[Any]] = None     # both robots' scans, until their poses are in

    def _on_set(self, changes: List[Any]) -> Any:
        from rcl_interfaces.msg import SetParametersResult

        try:
            params.apply_values(self.core.groups, {p.name: p.value for p in changes})
        except (ValueError, TypeError) as e:
            return SetParametersResult(successful=False, reason=str(e))
        return SetParametersResult(successful=True)

    def _on_map(self, msg: Any) -> None:
        self.map_msg = msg

    def _on_scan(self, i: int, msg: Any) -> None:
        self.scan_msgs[i] = msg
        self.core.scan_wall = time.monotonic()
        if all(m is not None for m in self.scan_msgs):  # a new scan of each robot: correct
            force = self.waiting is not None  # newer scans while still waiting for poses: use the newest poses
            self.waiting, self.scan_msgs = list(self.scan_msgs), [None, None]
            self._try_correct(force)

    @staticmethod
    def _key(t: Any) -> Tuple[int, int]:
        return int(t.sec), int(t.nanosec)

    def _try_correct(self, force: bool = False) -> None:
        """Corrects against the waiting scans once each robot's pose has caught up with its scan's
        stamp (the odometry of that stamp when there is one: the simulator's poses of the scan)."""
        msgs = self.waiting
        if msgs is None:
            return
        keys = [self._key(m.header.stamp) for m in msgs]
        if not force and any(not self.history[r] or max(self.history[r]) < keys[r] for r in (0, 1)):
            return
        self.waiting = None
        if keys[0] == keys[1] == self.done:
            for pub, out in self.sent:  # the same scans again (a repeated start state): the same answer
                pub.publish(out)
            return
        newest = [self.core.robot[0], self.core.robot[1]]
        for r, m in enumerate(msgs):
            pose = self.history[r].get(keys[r], newest[r])
            if pose is not None:
                self.core.scans[r], self.core.robot[r] = live.scan_points(m, pose), pose
        self.stamp = msgs[1].header.stamp
        if self._tick():
            self.done = keys[1]
        self.core.robot = newest

    def _on_pose(self, i: int, msg: Any) -> None:
        if msg.header.frame_id.lstrip("/") != self.frame:
            self.node.get_logger().warn(f"robot{i + 1} pose in frame {msg.header.frame_id!r}, expected {self.frame!r}")
            return
        pose = live.odometry_pose(msg)
        if not np.all(np.isfinite(pose)):
            self.node.get_logger().warn(f"robot{i + 1} pose ignored: not finite {pose.tolist()}")
            return
        self._set_pose(i, pose, self._key(msg.header.stamp))

    def _on_tf(self, msg: Any) -> None:
        """Robot poses from tf: each base frame's chain up to the global frame, at its own link's stamp."""
        if not self.tf.add(msg):
            return
        for i, child in enumerate(self.base_frames):
            got = self.tf.lookup(child)
            if got is not None and (not self.history[i] or got[1] > max(self.history[i])):
                self._set_pose(i, got[0], got[1])

    def _set_pose(self, i: int, pose: np.ndarray, key: Tuple[int, int]) -> None:
        self.core.robot[i] = pose
        h = self.history[i]
        h[key] = pose
        while len(h) > 50:
            del h[min(h)]
        self._try_correct()

    def _on_goal(self, msg: Any) -> None:
        try:  # a /map whose data does not fit its size, or a bad goal: say so, keep serving
            grid = None
            if self.map_msg is not None:
                info = self.map_msg.info
                cells = np.asarray(self.map_msg.data, dtype=np.int8)
                if cells.size != int(info.width) * int(info.height):
                    raise ValueError(f"/map has {cells.size} cells, its info says {info.width} x {info.height}")
                grid = _core.OccupancyGrid(cells.reshape(info.height, info.width), info.resolution,
                                           [info.origin.position.x, info.origin.position.y])
            self.core.set_goal(live.odometry_pose(msg), grid)
        except ValueError as e:
            self.node.get_logger().error(f"/goal_pose ignored: {e}")

    def _on_plan(self, msg: Any) -> None:
        try:
            self.core.set_path(live.path_poses(msg))
        except ValueError as e:
            self.node.get_logger().error(f"/plan ignored: {e}")

    def _tick(self) -> bool:
        """One correction, published; False when there was none."""
        if not self.core.ready():
            return False
        try:
            out = self.core.correct()
        except ValueError as e:  # bad input (a path or scan the optimiser rejects): say so, keep serving
            self.node.get_logger().error(f"correction failed: {e}")
            return False
        t = self.stamp if self.stamp is not None else self.node.get_clock().now().to_msg()
        sent = [(self.pub[topic], live.path_message(np.column_stack([out[key], out["object"][:, 2]]), self.frame, t))
                for key, topic in (("P", "/robot1/plan"), ("Q", "/robot2/plan"))]
        sent.append((self.pub["/object/plan"], live.path_message(out["object"], self.frame, t)))
        fp = _footprint(self.core, self.frame, t)
        if fp is not None:
            sent.append((self.pub_footprint, fp))
        sent += [(self.pub_markers, _markers(self.core, out, self.frame, t)), (self.pub_status, _status(out, t))]
        for pub, m in sent:
            pub.publish(m)
        self.sent = sent
        self.plans += 1
        return True


def run_planner(sc: Scenario, method: str, *, params_file: Optional[str] = None, domain_id: Optional[int] = None,
                duration: float = 60.0, frame: str = "map", use_sim_time: bool = False,
                preplanned: bool = True, ros_args: Sequence[str] = (), poses: str = "odom",
                base_frames: Sequence[str] = ("robot1/base_link", "robot2/base_link")) -> int:
    """Runs the planner node for ``duration`` wall seconds (then stops by itself); returns plans published.

    ``poses``: where the robots' poses come from, ``odom`` (``/robotN/odom`` in ``frame``) or ``tf``
    (``/tf`` and ``/tf_static``: the chain from each of ``base_frames`` up to ``frame``)."""
    if poses not in ("odom", "tf"):
        raise ValueError(f"--poses must be odom or tf, got {poses!r}")
    if len(base_frames) != 2 or not all(base_frames):
        raise ValueError(f"--base-frames needs two frame names, got {list(base_frames)!r}")
    if not (duration > 0 and math.isfinite(duration)):
        raise ValueError(f"--duration must be a finite number of seconds > 0, got {duration!r}")
    groups = planner_groups(sc, method)
    plist = params.settings_parameters(groups)
    if params_file:
        params.apply_values(groups, params.load_params_file(params_file, "hyperspring_planner", plist))
        plist = params.settings_parameters(groups)
    live.require_rclpy()
    if poses == "tf":
        tf_live.message_type()  # ImportError naming the build step when tf2_msgs is missing
    live.apply_discovery(domain_id)
    import rclpy
    from rclpy.parameter import Parameter as RosParameter

    core = PlannerCore(sc, method, groups)
    if preplanned:
        core.set_path(sc.preplanned().object_poses)
    rclpy.init(args=["hyperspring", "--ros-args", *ros_args] if ros_args else [])
    try:
        node = _Node(core, frame, plist, poses, base_frames)
        node.node.set_parameters([RosParameter("use_sim_time", value=use_sim_time)])
        live.spin_for(node.node, duration)
        node.node.destroy_node()
        return node.plans
    finally:
        rclpy.try_shutdown()
