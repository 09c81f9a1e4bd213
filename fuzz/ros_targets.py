"""Fuzz targets for the ROS 2 planner node's message handlers and the params-file loader
(docs/reliability.md, "Fuzzing").

``ros_planner`` builds a sequence of ROS messages (``nav_msgs/OccupancyGrid`` on ``/map``,
``sensor_msgs/LaserScan`` on ``/robotN/scan``, ``nav_msgs/Odometry`` on ``/robotN/odom``,
``geometry_msgs/PoseStamped`` on ``/goal_pose``, ``nav_msgs/Path`` on ``/plan``) from the
fuzzer's bytes and hands each to the planner node's own callback, in the order the bytes say.
The node object is the real one (:class:`hyperspring.ros.planner_node._Node`) with its ROS
side replaced: no DDS participant, publishers that keep what they are given, a logger that
keeps what it is told. The invariant: a callback returns (it may log an error or a warning
and ignore the message); it never raises (in rclpy an exception leaving a callback ends the
node's spin), never hangs (the runner's per-input timeout) and never publishes a message
with a non-finite number.

``ros_params`` writes the bytes as a Nav2-style params file and reads it with
``params.load_params_file`` for the planner's parameters, then applies the values to the
settings objects: ValueError (naming the file) or values that are all finite.

Without the ``ros2`` extra (rclpy and the message packages) both targets return at once;
:data:`ROS_MISSING` says why, and ``fuzz/run.py`` prints it.
"""
from __future__ import annotations

import math
from typing import Any, Dict, List, Optional

import numpy as np

from fuzz_common import FuzzFinding, Reader

try:
    from builtin_interfaces.msg import Time
    from geometry_msgs.msg import PoseStamped
    from nav_msgs.msg import OccupancyGrid, Odometry, Path
    from sensor_msgs.msg import LaserScan

    from hyperspring.ros import params, planner_node
    ROS_MISSING: Optional[str] = None
except ImportError as e:  # the ros2 extra is not installed
    ROS_MISSING = f"the ROS targets need the ros2 extra (pip install 'hyperspring[ros2]'): {e}"

_cache: Dict[str, Any] = {}
MAX_MESSAGES = 8


def _scenario() -> Any:
    if "sc" not in _cache:
        from hyperspring.scenario import load_scenario
        from hyperspring.shipped import resolve

        sc = load_scenario(resolve("doorway")).with_overrides(quick=True)
        _cache["sc"] = sc
        _cache["preplanned"] = np.asarray(sc.preplanned().object_poses, dtype=float)
    return _cache["sc"]


class _Publisher:
    def __init__(self, sink: List[Any]) -> None:
        self.sink = sink

    def publish(self, msg: Any) -> None:
        self.sink.append(msg)


class _Logger:
    def __init__(self) -> None:
        self.lines: List[str] = []

    def error(self, text: str) -> None:
        self.lines.append(text)

    warn = warning = info = error


class _Clock:
    def now(self) -> Any:
        return self

    def to_msg(self) -> Any:
        return Time(sec=1, nanosec=0)


class _RosSide:
    """What the handlers use of an rclpy node: a logger and a clock."""

    def __init__(self) -> None:
        self.logger = _Logger()

    def get_logger(self) -> _Logger:
        return self.logger

    def get_clock(self) -> _Clock:
        return _Clock()


def _node(published: List[Any]) -> Any:
    """The planner node around a fresh core, its ROS side replaced (no DDS)."""
    sc = _scenario()
    groups = planner_node.planner_groups(sc, "hyperelliptic")
    core = planner_node.PlannerCore(sc, "hyperelliptic", groups)
    core.set_path(_cache["preplanned"])
    node = object.__new__(planner_node._Node)
    node.core, node.frame, node.node = core, "map", _RosSide()
    node.pub = {k: _Publisher(published) for k in ("/robot1/plan", "/robot2/plan", "/object/plan")}
    node.pub_footprint = node.pub_markers = node.pub_status = _Publisher(published)
    node.map_msg, node.plans = None, 0
    node.scan_msgs, node.stamp, node.history = [None, None], None, [{}, {}]
    node.done, node.sent, node.waiting = None, [], None
    node.base_frames = ["robot1/base_link", "robot2/base_link"]
    return node


def _f32(v: float) -> float:
    """A float32 field's value: beyond float32's range it is infinite (as a sender would make it)."""
    return v if not math.isfinite(v) or abs(v) < 3.4e38 else math.copysign(math.inf, v)


def _stamp(r: Reader) -> Any:
    return Time(sec=r.count(3), nanosec=r.count(2) * 250_000_000)


def _pose(r: Reader, target: Any) -> None:
    target.position.x, target.position.y = r.real(-1, 8), r.real(-1, 5)
    yaw = r.real(-4, 4)
    target.orientation.z, target.orientation.w = float(np.sin(0.5 * yaw)), float(np.cos(0.5 * yaw))  # NaN for inf
    if r.byte() % 8 == 0:  # a quaternion nobody normalised (or NaN)
        target.orientation.w = r.real(-2, 2)


def _map(r: Reader) -> Any:
    m = OccupancyGrid()
    m.header.frame_id = "map"
    w, h = 1 + r.count(40), 1 + r.count(30)
    m.info.width, m.info.height = w if r.byte() % 8 else w + 1, h  # 1 in 8: data of the wrong size
    m.info.resolution = _f32(r.real(0.01, 0.5))
    m.info.origin.position.x, m.info.origin.position.y = r.real(-2, 2), r.real(-2, 2)
    m.data = [100 if r.byte() % 6 == 0 else (-1 if r.byte() % 9 == 0 else 0) for _ in range(w * h)]
    return m


def _scan(r: Reader) -> Any:
    m = LaserScan()
    m.header.frame_id, m.header.stamp = "map", _stamp(r)
    m.angle_min, m.angle_increment = _f32(r.real(-3.2, 0)), _f32(r.real(0, 0.2))
    m.range_min, m.range_max = _f32(r.real(0, 0.5)), _f32(r.real(0.5, 12))
    m.ranges = [_f32(r.real(0, 6)) for _ in range(r.count(24))]
    return m


def _odom(r: Reader) -> Any:
    m = Odometry()
    m.header.frame_id = "map" if r.byte() % 8 else "odom"
    m.header.stamp = _stamp(r)
    _pose(r, m.pose.pose)
    return m


def _goal(r: Reader) -> Any:
    m = PoseStamped()
    m.header.frame_id = "map"
    _pose(r, m.pose)
    return m


def _path(r: Reader) -> Any:
    m = Path()
    m.header.frame_id = "map"
    for _ in range(r.count(12)):
        p = PoseStamped()
        _pose(r, p.pose)
        m.poses.append(p)
    return m


def _numbers(msg: Any, where: str) -> None:
    """Every float of a published message (recursively through its fields and lists) is finite."""
    if isinstance(msg, float):
        if not math.isfinite(msg):
            raise FuzzFinding(f"ros_planner: published a non-finite value at {where}: {msg}")
        return
    if isinstance(msg, (list, tuple)) or (isinstance(msg, np.ndarray) and msg.dtype.kind == "f"):
        for k, v in enumerate(msg):
            _numbers(float(v) if isinstance(v, np.floating) else v, f"{where}[{k}]")
        return
    fields = getattr(msg, "get_fields_and_field_types", None)
    if fields is None:
        return
    for name in fields():
        _numbers(getattr(msg, name), f"{where}.{name}")


def ros_planner(data: bytes) -> None:
    """A sequence of map / scan / odometry / goal / path messages through the planner node's callbacks."""
    if ROS_MISSING:
        return
    r = Reader(data)
    published: List[Any] = []
    node = _node(published)
    for _ in range(MAX_MESSAGES):
        if r.pos >= len(r.data):
            break
        kind, robot = r.byte() % 5, r.byte() % 2
        msg = (_map, _scan, _odom, _goal, _path)[kind](r)
        try:
            if kind == 0:
                node._on_map(msg)
            elif kind == 1:
                node._on_scan(robot, msg)
            elif kind == 2:
                node._on_pose(robot, msg)
            elif kind == 3:
                node._on_goal(msg)
            else:
                node._on_plan(msg)
        except Exception as e:  # noqa: BLE001 - any exception leaving a callback is a finding
            raise FuzzFinding(f"ros_planner: callback {('map', 'scan', 'odom', 'goal', 'plan')[kind]} raised "
                              f"{type(e).__name__}: {e}") from e
    for k, msg in enumerate(published):
        _numbers(msg, f"message {k} ({type(msg).__name__})")


def ros_params(data: bytes) -> None:
    """The bytes as a params file through ``params.load_params_file`` and ``apply_values``."""
    if ROS_MISSING:
        return
    import os
    import tempfile

    sc = _scenario()
    groups = planner_node.planner_groups(sc, "hyperelliptic")
    known = params.settings_parameters(groups)
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "params.yaml")
        with open(path, "wb") as f:
            f.write(data)
        try:
            values = params.load_params_file(path, "hyperspring_planner", known)
            params.apply_values(groups, values)
        except ValueError as e:
            if path not in str(e) and "parameter" not in str(e):
                raise FuzzFinding(f"ros_params: ValueError that names neither the file nor a parameter: {e}") from e
            return
    for q in params.settings_parameters(groups):
        if isinstance(q.value, float) and not math.isfinite(q.value):
            raise FuzzFinding(f"ros_params: {q.name} became {q.value}")


TARGETS = {f.__name__: f for f in (ros_planner, ros_params)}
