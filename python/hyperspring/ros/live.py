"""Live ROS 2 plumbing shared by the nodes: localhost-only discovery on a private domain,
the QoS profiles of every topic, message conversions (poses, paths, scans) and simulated
time. Needs the ``hyperspring[ros2]`` extra (rclpy and the message packages from the
package index); importing this module without it raises ImportError naming the extra.

Discovery: every node and launch runs with ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST``,
``ROS_LOCALHOST_ONLY=1`` and a domain id of its own (:func:`discovery_environment`), so
traffic stays on the loopback interface and separate runs never see each other.
"""
from __future__ import annotations

import math
import os
import sys
from typing import Any, Dict, Iterable, List, Mapping, Optional, Tuple

import numpy as np

#: the environment every ROS 2 process of hyperspring runs with (besides ROS_DOMAIN_ID): discovery on
#: localhost only, and Fast DDS's UDP transport alone (no shared-memory segments: every message crosses
#: the loopback interface, and a process that dies leaves nothing mapped in the others)
DISCOVERY = {"ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST", "ROS_LOCALHOST_ONLY": "1",
             "FASTDDS_BUILTIN_TRANSPORTS": "UDPv4"}
#: ROS_DOMAIN_ID values hyperspring picks from (the localhost-safe range of the DDS port mapping)
DOMAIN_RANGE = (1, 101)
#: the epoch of simulated time [s]: stamps = EPOCH + simulated seconds (not 1970: tools show a real date)
SIM_EPOCH = 1_767_225_600  # 2026-01-01T00:00:00Z

__all__ = ["DISCOVERY", "DOMAIN_RANGE", "SIM_EPOCH", "QOS_SPEC", "require_rclpy", "pick_domain_id", "discovery_environment",
           "apply_discovery", "check_discovery", "qos", "stamp", "stamp_seconds", "yaw_quaternion", "quaternion_yaw",
           "pose_stamped", "path_message", "path_poses", "scan_points", "odometry_pose", "spin_for", "key_values"]


def require_rclpy() -> None:
    """Raises ImportError naming the extra when rclpy or a message package is missing."""
    try:
        import diagnostic_msgs.msg  # noqa: F401
        import geometry_msgs.msg  # noqa: F401
        import nav_msgs.msg  # noqa: F401
        import rclpy  # noqa: F401
        import rosgraph_msgs.msg  # noqa: F401
        import sensor_msgs.msg  # noqa: F401
        import visualization_msgs.msg  # noqa: F401
    except ImportError as e:
        raise ImportError(f"the ROS 2 nodes need the ros2 extra: pip install 'hyperspring[ros2]' ({e})") from None


def pick_domain_id(seed: Optional[int] = None) -> int:
    """A domain id in :data:`DOMAIN_RANGE` derived from ``seed`` (default: this process's id)."""
    lo, hi = DOMAIN_RANGE
    return lo + (os.getpid() if seed is None else int(seed)) % (hi - lo)


def discovery_environment(domain_id: int, base: Optional[Mapping[str, str]] = None) -> Dict[str, str]:
    """``base`` (default ``os.environ``) with localhost-only discovery and ``ROS_DOMAIN_ID = domain_id``."""
    lo, hi = DOMAIN_RANGE
    if isinstance(domain_id, bool) or not isinstance(domain_id, int) or not lo <= domain_id < hi:
        raise ValueError(f"domain id must be an integer in [{lo}, {hi - 1}], got {domain_id!r}")
    env = dict(os.environ if base is None else base)
    env.update(DISCOVERY)
    env["ROS_DOMAIN_ID"] = str(domain_id)
    env.setdefault("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")
    return env


def apply_discovery(domain_id: Optional[int]) -> int:
    """Sets this process's discovery environment (before ``rclpy.init``); returns the domain id.

    ``None`` keeps a ROS_DOMAIN_ID already set (a launch gives its children one), else picks one.
    """
    if domain_id is None:
        raw = os.environ.get("ROS_DOMAIN_ID", "")
        domain_id = int(raw) if raw.isdigit() else pick_domain_id()
    os.environ.update(discovery_environment(domain_id, {}))
    check_discovery()
    print(f"discovery: ROS_DOMAIN_ID={domain_id} " + " ".join(f"{k}={os.environ[k]}" for k in DISCOVERY),
          file=sys.stderr, flush=True)
    return domain_id


def check_discovery() -> None:
    """Raises RuntimeError unless this process is set to discover on localhost only."""
    bad = {k: os.environ.get(k) for k, v in DISCOVERY.items() if os.environ.get(k) != v}
    if bad or not os.environ.get("ROS_DOMAIN_ID", "").isdigit():
        raise RuntimeError(f"ROS 2 discovery must be localhost-only with a private domain id; found {bad}, "
                           f"ROS_DOMAIN_ID={os.environ.get('ROS_DOMAIN_ID')!r}")


#: the QoS of each kind of topic as (reliability, durability, depth) in ROS 2's numbering
#: (reliability 1 reliable, 2 best effort; durability 1 transient local, 2 volatile; history keep last)
QOS_SPEC: Dict[str, Tuple[int, int, int]] = {"sensor": (2, 2, 5), "latched": (1, 1, 1), "reliable": (1, 2, 10),
                                             "clock": (1, 2, 1), "tf": (1, 2, 100)}


def qos(kind: str) -> Any:
    """The rclpy QoS profile of a kind of topic (:data:`QOS_SPEC`): ``sensor`` (scans: best effort,
    keep last 5, volatile, as ``qos_profile_sensor_data``), ``latched`` (/map, footprint: reliable,
    transient local, depth 1), ``reliable`` (plans, poses, commands, status: reliable, volatile,
    keep last 10), ``clock`` (reliable, volatile, keep last 1), ``tf`` (/tf: reliable, volatile,
    keep last 100, as tf2's broadcasters)."""
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

    if kind not in QOS_SPEC:
        raise ValueError(f"unknown QoS kind {kind!r} ({', '.join(QOS_SPEC)})")
    rel, dur, depth = QOS_SPEC[kind]
    return QoSProfile(depth=depth, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy(rel),
                      durability=DurabilityPolicy(dur))


def spin_for(node: Any, seconds: float) -> None:
    """Serves ``node``'s callbacks for ``seconds`` wall seconds, or until SIGINT / SIGTERM / shutdown."""
    import time

    import rclpy
    from rclpy.executors import ExternalShutdownException

    end = time.monotonic() + seconds
    try:
        while rclpy.ok() and time.monotonic() < end:
            rclpy.spin_once(node, timeout_sec=min(0.1, max(0.0, end - time.monotonic())))
    except (KeyboardInterrupt, ExternalShutdownException):
        pass


# --------------------------------------------------------------------------- conversions
def stamp(seconds: float) -> Any:
    """A builtin_interfaces/Time of ``seconds`` [s] since 1970."""
    from builtin_interfaces.msg import Time

    ns = int(round(seconds * 1e9))
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def stamp_seconds(t: Any) -> float:
    """Seconds [s] of a builtin_interfaces/Time."""
    return float(t.sec) + 1e-9 * float(t.nanosec)


def yaw_quaternion(yaw: float) -> Tuple[float, float, float, float]:
    """(x, y, z, w) of a rotation by ``yaw`` [rad] about z."""
    return 0.0, 0.0, math.sin(0.5 * yaw), math.cos(0.5 * yaw)


def quaternion_yaw(q: Any) -> float:
    """Yaw [rad] of a geometry_msgs/Quaternion (rotation about z; roll and pitch ignored)."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def pose_stamped(x: float, y: float, yaw: float, frame: str, t: Any) -> Any:
    from geometry_msgs.msg import PoseStamped

    m = PoseStamped()
    m.header.frame_id, m.header.stamp = frame, t
    m.pose.position.x, m.pose.position.y = float(x), float(y)
    q = yaw_quaternion(float(yaw))
    m.pose.orientation.x, m.pose.orientation.y, m.pose.orientation.z, m.pose.orientation.w = q
    return m


def path_message(poses: Iterable[Iterable[float]], frame: str, t: Any) -> Any:
    """nav_msgs/Path of (x [m], y [m], yaw [rad]) rows, every pose stamped ``t`` in ``frame``."""
    from nav_msgs.msg import Path

    m = Path()
    m.header.frame_id, m.header.stamp = frame, t
    m.poses = [pose_stamped(p[0], p[1], p[2], frame, t) for p in (list(r) for r in poses)]
    return m


def path_poses(msg: Any) -> "np.ndarray":
    """(N, 3) poses (x [m], y [m], yaw [rad]) of a nav_msgs/Path."""
    rows = [(p.pose.position.x, p.pose.position.y, quaternion_yaw(p.pose.orientation)) for p in msg.poses]
    return np.asarray(rows, dtype=float).reshape(-1, 3)


def odometry_pose(msg: Any) -> "np.ndarray":
    """(3,) pose (x [m], y [m], yaw [rad]) of a nav_msgs/Odometry (or geometry_msgs/PoseStamped)."""
    pose = msg.pose.pose if hasattr(msg.pose, "pose") else msg.pose
    return np.array([pose.position.x, pose.position.y, quaternion_yaw(pose.orientation)], dtype=float)


def scan_points(msg: Any, pose: "np.ndarray") -> "np.ndarray":
    """(M, 2) world points [m] of a LaserScan's finite returns within [range_min, range_max],
    the sensor at ``pose`` (x, y, yaw) in the world."""
    r = np.asarray(msg.ranges, dtype=float)
    a = msg.angle_min + msg.angle_increment * np.arange(len(r))
    keep = np.isfinite(r) & (r >= msg.range_min) & (r <= msg.range_max)
    c, s = math.cos(pose[2]), math.sin(pose[2])
    lx, ly = r[keep] * np.cos(a[keep]), r[keep] * np.sin(a[keep])
    return np.column_stack([pose[0] + c * lx - s * ly, pose[1] + s * lx + c * ly])


def key_values(values: Mapping[str, Any]) -> List[Any]:
    """diagnostic_msgs/KeyValue list of a mapping (floats with 6 significant digits)."""
    from diagnostic_msgs.msg import KeyValue

    def text(v: Any) -> str:
        return f"{v:.6g}" if isinstance(v, float) else str(v)

    return [KeyValue(key=str(k), value=text(v)) for k, v in values.items()]
