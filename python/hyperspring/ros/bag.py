"""Writing a run as a ROS 2 bag (MCAP, ``ros2msg`` schemas, CDR), without ROS 2 installed.

:class:`ScanRecorder` keeps both robots' laser scans during :func:`hyperspring.runs.run_scenario`
(its ``on_step`` hook); :func:`write_run_bag` then writes the run: topics, frames and types in
docs/ros.md. Stamps are simulated time from :data:`SIM_EPOCH` (2026-01-01), so a bag is
deterministic. Needs the ``mcap`` and ``mcap-ros2-support`` packages
(``pip install hyperspring[ros]``).
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any, Dict, List, Optional, Sequence, Union

import numpy as np

from .. import _core
from .live import SIM_EPOCH
from ..safe_io import atomic_path
from .msgdefs import schema_text
from ..planning import rasterize
from .._optional import optional_module

if TYPE_CHECKING:
    from ..runs import ResultLike
    from ..scenario import Scenario

__all__ = ["ScanRecorder", "write_run_bag", "TOPICS", "QOS_KIND", "SIM_EPOCH", "stamp", "quaternion", "require_mcap"]

#: topic -> ROS 2 type of everything write_run_bag writes (robot topics for robot1 and robot2); the
#: topics, frames and QoS of the live nodes (docs/ros.md) plus /tf, /tf_static and /obstacles
TOPICS: Dict[str, str] = {
    "/clock": "rosgraph_msgs/msg/Clock",
    "/tf": "tf2_msgs/msg/TFMessage",
    "/tf_static": "tf2_msgs/msg/TFMessage",
    "/map": "nav_msgs/msg/OccupancyGrid",
    "/obstacles": "visualization_msgs/msg/MarkerArray",
    "/plan": "nav_msgs/msg/Path",
    "/object/plan": "nav_msgs/msg/Path",
    "/object/footprint": "geometry_msgs/msg/PolygonStamped",
    "/hyperspring/markers": "visualization_msgs/msg/MarkerArray",
    "/sim/truth": "geometry_msgs/msg/PoseArray",
    "/robot1/odom": "nav_msgs/msg/Odometry",
    "/robot2/odom": "nav_msgs/msg/Odometry",
    "/robot1/scan": "sensor_msgs/msg/LaserScan",
    "/robot2/scan": "sensor_msgs/msg/LaserScan",
}
#: each topic's QoS kind (hyperspring.ros.live.qos; written as rosbag2's offered_qos_profiles)
QOS_KIND: Dict[str, str] = {"/clock": "clock", "/tf": "tf", "/tf_static": "latched", "/map": "latched",
                            "/obstacles": "latched", "/object/footprint": "latched", "/robot1/scan": "sensor",
                            "/robot2/scan": "sensor"}
MAP_FRAME = "map"


def require_mcap() -> None:
    """Raise a clear ImportError when the optional ROS bag dependencies are missing."""
    try:
        import mcap  # noqa: F401
        import mcap_ros2  # noqa: F401
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError(f"ROS 2 bags need the mcap and mcap-ros2-support packages "
                          f"(pip install 'hyperspring[ros]'): {e}") from None


def stamp(t: float) -> Dict[str, int]:
    """builtin_interfaces/Time of a simulated time [s] >= 0 (from :data:`SIM_EPOCH`)."""
    ns = int(round(t * 1e9)) + SIM_EPOCH * 1_000_000_000
    return {"sec": ns // 1_000_000_000, "nanosec": ns % 1_000_000_000}


def quaternion(yaw: float) -> Dict[str, float]:
    """geometry_msgs/Quaternion of a rotation by ``yaw`` [rad] about z."""
    return {"x": 0.0, "y": 0.0, "z": math.sin(yaw / 2.0), "w": math.cos(yaw / 2.0)}


def _header(t: float, frame: str) -> Dict[str, Any]:
    return {"stamp": stamp(t), "frame_id": frame}


def _pose(x: float, y: float, yaw: float) -> Dict[str, Any]:
    return {"position": {"x": float(x), "y": float(y), "z": 0.0}, "orientation": quaternion(float(yaw))}


class ScanRecorder:
    """Keeps both robots' scans every ``period`` [s] of simulated time (``run_scenario(on_step=...)``)."""

    def __init__(self, period: float = 0.1) -> None:
        if not (period > 0 and math.isfinite(period)):
            raise ValueError(f"scan period must be a finite number > 0 [s], got {period!r}")
        self.period = float(period)
        self.scans: List[Any] = []
        self._next = 0.0

    def __call__(self, sim: Any, state: Any) -> None:
        if state.time + 1e-9 < self._next:
            return
        self._next = state.time + self.period
        self.scans.extend(sim.scan(r) for r in (0, 1))


def _scan_msg(s: Any, period: float) -> Dict[str, Any]:
    n = len(s.ranges)
    return {"header": _header(float(s.time), f"robot{s.robot + 1}/laser"),
            "angle_min": float(s.angle_min), "angle_max": float(s.angle_max),
            "angle_increment": float(s.angle_increment), "time_increment": 0.0, "scan_time": float(period),
            "range_min": float(s.range_min), "range_max": float(s.range_max),
            "ranges": np.asarray(s.ranges, dtype=np.float32).tolist(),
            "intensities": np.asarray(s.intensities, dtype=np.float32).tolist() if len(s.intensities) == n else []}


def _transform(t: float, parent: str, child: str, x: float, y: float, yaw: float) -> Dict[str, Any]:
    q = quaternion(float(yaw))
    return {"header": _header(t, parent), "child_frame_id": child,
            "transform": {"translation": {"x": float(x), "y": float(y), "z": 0.0}, "rotation": q}}


def _path_msg(t: float, poses: "np.ndarray") -> Dict[str, Any]:
    return {"header": _header(t, MAP_FRAME),
            "poses": [{"header": _header(t, MAP_FRAME), "pose": _pose(p[0], p[1], p[2])} for p in poses]}


def _grid_msg(t: float, grid: Any) -> Dict[str, Any]:
    cells = np.asarray(grid.cells, dtype=np.int8)
    return {"header": _header(t, MAP_FRAME),
            "info": {"map_load_time": stamp(t), "resolution": float(grid.resolution), "width": int(cells.shape[1]),
                     "height": int(cells.shape[0]),
                     "origin": _pose(float(grid.origin[0]), float(grid.origin[1]), 0.0)},
            "data": cells.ravel().tolist()}


def _marker(i: int, kind: int, t: float, pose: Sequence[float], scale: Sequence[float], color: Sequence[float],
            points: Optional["np.ndarray"] = None, ns: str = "obstacles") -> Dict[str, Any]:
    zero = {"sec": 0, "nanosec": 0}
    return {"header": _header(t, MAP_FRAME), "ns": ns, "id": i, "type": kind, "action": 0,
            "pose": _pose(*pose), "scale": {"x": float(scale[0]), "y": float(scale[1]), "z": float(scale[2])},
            "color": dict(zip("rgba", (float(c) for c in color))), "lifetime": zero, "frame_locked": False,
            "points": [{"x": float(p[0]), "y": float(p[1]), "z": 0.0} for p in (points if points is not None else [])],
            "colors": [], "texture_resource": "",
            "texture": {"header": _header(0.0, ""), "format": "", "data": b""}, "uv_coordinates": [],
            "text": "", "mesh_resource": "", "mesh_file": {"filename": "", "data": b""},
            "mesh_use_embedded_materials": False}


CUBE, CYLINDER, LINE_STRIP = 1, 3, 4
_GREY, _WALL = (0.45, 0.45, 0.5, 0.9), (0.2, 0.2, 0.2, 1.0)
_HEIGHT = 0.5  # drawn height of obstacles [m] (the scene is 2-D)


def obstacle_markers(sc: "Scenario", t: float = 0.0, max_map_boxes: int = 5000) -> Dict[str, Any]:
    """visualization_msgs/MarkerArray of the true obstacles: boxes (CUBE), circles (CYLINDER),
    polygons (closed LINE_STRIP), maps' occupied cells merged into boxes (CUBE, at most
    ``max_map_boxes`` per map) and the workspace walls (LINE_STRIP)."""
    ms: List[Dict[str, Any]] = []
    obs = sc.obstacles
    for b in obs.boxes:
        ms.append(_marker(len(ms), CUBE, t, (b["center"][0], b["center"][1], b["theta"]),
                          (b["size_x"], b["size_y"], _HEIGHT), _GREY))
    for c in obs.circles:
        ms.append(_marker(len(ms), CYLINDER, t, (c["center"][0], c["center"][1], 0.0),
                          (2 * c["radius"], 2 * c["radius"], _HEIGHT), _GREY))
    for p in obs.polygons:
        ms.append(_marker(len(ms), LINE_STRIP, t, (0, 0, 0), (0.03, 0, 0), _GREY, np.vstack([p, p[:1]])))
    for m in obs.maps:
        boxes = np.asarray(_core.merge_occupied_boxes(m["grid"], obs.unknown_is_occupied))[:max_map_boxes]
        for x0, y0, x1, y1 in boxes:
            ms.append(_marker(len(ms), CUBE, t, ((x0 + x1) / 2, (y0 + y1) / 2, 0.0), (x1 - x0, y1 - y0, _HEIGHT), _GREY))
    ws = sc.workspace
    if ws.get("walls", False):
        (x0, y0), (x1, y1) = ws["lower"], ws["upper"]
        ring = np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]], dtype=float)
        ms.append(_marker(len(ms), LINE_STRIP, t, (0, 0, 0), (0.05, 0, 0), _WALL, ring, ns="walls"))
    return {"markers": ms}


def _object_corners(sc: "Scenario", pose: Sequence[float]) -> List[Dict[str, float]]:
    L, H = sc.object["length"], sc.object["width"]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    pts = [(-L / 2, -H / 2), (L / 2, -H / 2), (L / 2, H / 2), (-L / 2, H / 2)]
    return [{"x": pose[0] + c * u - s * v, "y": pose[1] + s * u + c * v, "z": 0.0} for u, v in pts]


def _centre_poses(sc: "Scenario", P: "np.ndarray", Q: "np.ndarray", theta: "np.ndarray") -> "np.ndarray":
    """Object centre poses (N, 3) of pathway points P (robot 1, at s1) and Q (robot 2, at s2)."""
    s1, s2 = sc.supports
    w = -s1 / (s2 - s1)
    xy = np.asarray(P) + w * (np.asarray(Q) - np.asarray(P))
    return np.column_stack([xy, np.asarray(theta)])


def write_run_bag(path: Union[str, Path], sc: "Scenario", result: "ResultLike", scans: Sequence[Any] = (),
                  rate: float = 20.0, scan_period: float = 0.1, map_resolution: float = 0.05) -> Dict[str, int]:
    """Write a run as a ROS 2 bag (MCAP). Returns the message count per topic.

    Parameters
    ----------
    path : str or Path
        The ``.mcap`` file to write (replaced if it exists).
    sc : Scenario
        The scenario that was run (obstacles, prior map, object size, supports).
    result : SimulationResult or SavedResult
        The run (time series, preplanned path, replans).
    scans : sequence of LaserScan
        Scans to write (e.g. ``ScanRecorder.scans``); robot 0 goes to /robot1/scan, 1 to /robot2/scan.
    rate : float
        Rate [Hz] of /clock, /tf, odometry, truth, footprint and markers, from the control-rate series.
    scan_period : float
        The scans' period [s] (sensor_msgs/LaserScan ``scan_time``).
    map_resolution : float
        Cell size [m] of the prior map written to /map.
    """
    require_mcap()
    Writer = optional_module("mcap_ros2.writer").Writer

    from .recorder import qos_metadata

    if not (rate > 0 and math.isfinite(rate)):
        raise ValueError(f"bag rate must be a finite number > 0 [Hz], got {rate!r}")
    counts = {k: 0 for k in TOPICS}
    with atomic_path(path) as tmp, open(tmp, "wb") as f:  # the bag appears complete or not at all
        w = Writer(f)
        schemas = {ty: w.register_msgdef(ty, schema_text(ty)) for ty in sorted(set(TOPICS.values()))}
        for topic, ty in TOPICS.items():  # channels with their QoS first (mcap_ros2 would add them bare)
            w._channel_ids[topic] = w._writer.register_channel(
                topic=topic, message_encoding="cdr", schema_id=schemas[ty].id,
                metadata={"offered_qos_profiles": qos_metadata(QOS_KIND.get(topic, "reliable"))})

        def put(topic: str, msg: Dict[str, Any], t: float) -> None:
            w.write_message(topic, schemas[TOPICS[topic]], msg,
                            log_time=int(round(t * 1e9)) + SIM_EPOCH * 1_000_000_000, sequence=counts[topic])
            counts[topic] += 1

        t_series = np.asarray(result.t, dtype=float)
        t0 = float(t_series[0]) if len(t_series) else 0.0
        statics = [_transform(t0, f"robot{i}/base_link", f"robot{i}/laser", 0.0, 0.0, 0.0) for i in (1, 2)]
        put("/tf_static", {"transforms": statics}, t0)
        put("/map", _grid_msg(t0, _prior_grid(sc, map_resolution)), t0)
        put("/obstacles", obstacle_markers(sc, t0), t0)
        pre = result.preplanned
        put("/plan", _path_msg(t0, np.asarray(pre.object_poses)), t0)
        _write_series(put, sc, result, scans, rate, scan_period)
        w.finish()
    return counts


def _prior_grid(sc: "Scenario", resolution: float) -> Any:
    return rasterize(sc.prior_map, sc.workspace, resolution)


def _robot_tf(t: float, robot: int, true: Sequence[float], believed: Sequence[float]) -> List[Dict[str, Any]]:
    """REP 105 per robot: map -> robotN/odom (the localisation's correction: true pose composed with
    the inverse of the believed one) and robotN/odom -> robotN/base_link (the believed pose)."""
    dth = float(true[2]) - float(believed[2])
    c, s = math.cos(dth), math.sin(dth)
    tx = float(true[0]) - (c * float(believed[0]) - s * float(believed[1]))
    ty = float(true[1]) - (s * float(believed[0]) + c * float(believed[1]))
    odom = f"robot{robot}/odom"
    return [_transform(t, MAP_FRAME, odom, tx, ty, dth), _transform(t, odom, f"robot{robot}/base_link", *believed)]


def _odometry_msg(t: float, robot: int, believed: Sequence[float]) -> Dict[str, Any]:
    zero3 = {"x": 0.0, "y": 0.0, "z": 0.0}
    return {"header": _header(t, MAP_FRAME), "child_frame_id": f"robot{robot}/base_link",
            "pose": {"pose": _pose(*believed), "covariance": [0.0] * 36},
            "twist": {"twist": {"linear": zero3, "angular": zero3}, "covariance": [0.0] * 36}}


def _state_markers(sc: "Scenario", t: float, obj: Sequence[float], r1: Sequence[float],
                   r2: Sequence[float], movers: Sequence[Any] = (), mover_poses: Any = ()) -> Dict[str, Any]:
    """The object, both robots and the movers (people: cylinders, carts and forklifts: boxes) at t."""
    L, H, d = sc.object["length"], sc.object["width"], 2.0 * float(sc.robots["radius"])
    out = [_marker(0, CUBE, t, obj, (L, H, 0.1), (0.9, 0.6, 0.1, 0.8), ns="object"),
           _marker(1, CYLINDER, t, r1, (d, d, 0.2), (0.2, 0.4, 0.9, 0.9), ns="robot1"),
           _marker(2, CYLINDER, t, r2, (d, d, 0.2), (0.2, 0.4, 0.9, 0.9), ns="robot2")]
    for j, (m, pose) in enumerate(zip(movers, mover_poses)):
        if m.kind.name == "person":
            out.append(_marker(j, CYLINDER, t, pose, (2 * m.radius, 2 * m.radius, 1.7), (0.6, 0.2, 0.7, 0.9), ns="movers"))
        else:
            out.append(_marker(j, CUBE, t, pose, (m.length, m.width, 1.0), (0.95, 0.5, 0.1, 0.9), ns="movers"))
    return {"markers": out}


def _write_series(put: Any, sc: "Scenario", result: "ResultLike", scans: Sequence[Any], rate: float,
                  scan_period: float) -> None:
    """The time-ordered part at ``rate``: /clock, /tf, odometry, truth, footprint, markers; scans
    (with /tf at their stamps); corrected paths."""
    t = np.asarray(result.t, dtype=float)
    events: List[tuple] = []
    if len(t):
        keep = np.unique(np.concatenate([np.searchsorted(t, np.arange(t[0], t[-1], 1.0 / rate)), [len(t) - 1]]))
        obj, r1, r2, b1, b2 = (np.asarray(getattr(result, k), dtype=float) for k in (
            "object_true", "robot1_true", "robot2_true", "robot1_believed", "robot2_believed"))
        movers = list(sc.scene().movers)
        mp = np.asarray(getattr(result, "movers", np.zeros((0, 3))), dtype=float).reshape(len(t), len(movers), 3)
        for i in keep:
            ti = float(t[i])
            events.append((ti, 0, "/clock", {"clock": stamp(ti)}))
            tf = [_transform(ti, MAP_FRAME, "object", *obj[i])] + _robot_tf(ti, 1, r1[i], b1[i]) + _robot_tf(
                ti, 2, r2[i], b2[i])
            events.append((ti, 1, "/tf", {"transforms": tf}))
            events.append((ti, 2, "/robot1/odom", _odometry_msg(ti, 1, b1[i])))
            events.append((ti, 2, "/robot2/odom", _odometry_msg(ti, 2, b2[i])))
            events.append((ti, 2, "/sim/truth", {"header": _header(ti, MAP_FRAME),
                                                 "poses": [_pose(*p) for p in (obj[i], r1[i], r2[i])]}))
            events.append((ti, 2, "/object/footprint",
                           {"header": _header(ti, MAP_FRAME), "polygon": {"points": _object_corners(sc, obj[i])}}))
            events.append((ti, 2, "/hyperspring/markers", _state_markers(sc, ti, obj[i], r1[i], r2[i], movers, mp[i])))
    for s in scans:
        robot = int(s.robot) + 1
        events.append((float(s.time), 1, "/tf", {"transforms": _robot_tf(float(s.time), robot, s.pose_true,
                                                                        s.pose_believed)}))
        events.append((float(s.time), 3, f"/robot{robot}/scan", _scan_msg(s, scan_period)))
    for r in result.replans_log:
        poses = _centre_poses(sc, np.asarray(r.P), np.asarray(r.Q), np.asarray(r.theta))
        events.append((float(r.time), 4, "/object/plan", _path_msg(float(r.time), poses)))
    events.sort(key=lambda e: (e[0], e[1]))
    for time_s, _, topic, msg in events:
        put(topic, msg, time_s)
