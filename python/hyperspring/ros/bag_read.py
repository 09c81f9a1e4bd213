"""Reading a user's ROS 2 bag (MCAP): a recorded nav_msgs/Path and sensor_msgs/LaserScans.

:func:`read_path` takes one Path message (object centre poses, x, y, yaw from the quaternion);
:func:`read_scan_points` places every LaserScan's valid returns (REP 117) in the path's frame,
with the scan frame's pose looked up in /tf and /tf_static (:class:`TfBuffer`: 2-D transforms,
chains of frames composed, linear interpolation in time) or, when given, a fixed
``scan_pose``. Used by ``hyperspring optimize SCENARIO --bag FILE.mcap`` (docs/ros.md).
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Dict, Iterator, List, Optional, Sequence, Tuple, Union

import numpy as np

from .. import _core
from .bag import require_mcap
from .._optional import optional_module

__all__ = ["read_path", "read_scan_points", "TfBuffer", "yaw_of", "iter_messages", "BagError"]

PathLike = Union[str, Path]


class BagError(ValueError):
    """A bag that lacks what was asked for, or holds invalid messages (the message names the topic)."""


def yaw_of(q: Any) -> float:
    """Yaw [rad] of a geometry_msgs/Quaternion (rotation about z; roll and pitch ignored)."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def iter_messages(path: PathLike, topics: Sequence[str]) -> Iterator[Tuple[str, str, int, Any]]:
    """(topic, schema name, log_time [ns], decoded message) of the bag's messages on ``topics``."""
    require_mcap()
    make_reader = optional_module("mcap.reader").make_reader
    DecoderFactory = optional_module("mcap_ros2.decoder").DecoderFactory

    p = Path(path)
    if not p.is_file():
        raise FileNotFoundError(f"bag {str(p)!r} does not exist")
    with open(p, "rb") as f:
        try:
            reader = make_reader(f, validate_crcs=True, decoder_factories=[DecoderFactory()])  # damage is an error
            for schema, channel, message, decoded in reader.iter_decoded_messages(topics=list(topics)):
                yield channel.topic, schema.name if schema else "", message.log_time, decoded
        except BagError:
            raise
        except Exception as e:  # the mcap readers raise several types for a damaged file
            raise BagError(f"{p}: cannot read the bag ({type(e).__name__}: {e})") from None


def _stamp(h: Any) -> float:
    return float(h.stamp.sec) + 1e-9 * float(h.stamp.nanosec)


class TfBuffer:
    """2-D transforms parent -> child over time, from tf2_msgs/TFMessage messages."""

    def __init__(self) -> None:
        self.links: Dict[str, Tuple[str, List[Tuple[float, float, float, float]]]] = {}

    def add(self, msg: Any, static: bool = False) -> None:
        for tr in msg.transforms:
            child, parent = tr.child_frame_id.lstrip("/"), tr.header.frame_id.lstrip("/")
            t = -math.inf if static else _stamp(tr.header)
            v = tr.transform.translation
            entry = self.links.setdefault(child, (parent, []))
            if entry[0] != parent:
                raise BagError(f"/tf: frame {child!r} has two parents, {entry[0]!r} and {parent!r}")
            entry[1].append((t, float(v.x), float(v.y), yaw_of(tr.transform.rotation)))

    def _link(self, child: str, t: float, tolerance: float) -> np.ndarray:
        parent, samples = self.links[child]
        samples.sort()
        times = np.array([s[0] for s in samples])
        if np.isneginf(times[0]):
            return np.array(samples[0][1:])
        k = int(np.searchsorted(times, t))
        if k == 0 or k == len(samples):
            near = samples[0] if k == 0 else samples[-1]
            if abs(near[0] - t) > tolerance:
                raise BagError(f"/tf: no transform {parent} -> {child} within {tolerance} s of t = {t:.3f} s "
                               f"(recorded {times[0]:.3f} .. {times[-1]:.3f} s)")
            return np.array(near[1:])
        (ta, *a), (tb, *b) = samples[k - 1], samples[k]
        w = 0.0 if tb == ta else (t - ta) / (tb - ta)
        dyaw = math.atan2(math.sin(b[2] - a[2]), math.cos(b[2] - a[2]))
        return np.array([a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1]), a[2] + w * dyaw])

    def lookup(self, target: str, frame: str, t: float, tolerance: float = 0.5) -> np.ndarray:
        """Pose (x, y, yaw) of ``frame`` in ``target`` at time ``t`` [s] (target must be an ancestor)."""
        pose = np.zeros(3)
        f = frame.lstrip("/")
        target = target.lstrip("/")
        seen = set()
        while f != target:
            if f not in self.links or f in seen:
                raise BagError(f"/tf: frame {frame!r} is not connected to {target!r} (give --scan-pose)")
            seen.add(f)
            link = self._link(f, t, tolerance)
            c, s = math.cos(link[2]), math.sin(link[2])
            pose = np.array([link[0] + c * pose[0] - s * pose[1], link[1] + s * pose[0] + c * pose[1],
                             link[2] + pose[2]])
            f = self.links[f][0]
        return pose


def read_path(path: PathLike, topic: str, index: int = -1) -> Tuple[np.ndarray, str]:
    """Object poses (N, 3) [m, m, rad] and frame of the ``index``-th nav_msgs/Path on ``topic`` (default the last)."""
    msgs = [(ty, m) for _, ty, _, m in iter_messages(path, [topic])]
    if not msgs:
        raise BagError(f"{path}: no messages on path topic {topic!r}")
    ty, m = msgs[index] if -len(msgs) <= index < len(msgs) else (None, None)
    if m is None:
        raise BagError(f"{path}: path topic {topic!r} has {len(msgs)} messages, no index {index}")
    if ty != "nav_msgs/msg/Path":
        raise BagError(f"{path}: topic {topic!r} holds {ty}, expected nav_msgs/msg/Path")
    try:
        poses = np.array([[p.pose.position.x, p.pose.position.y, yaw_of(p.pose.orientation)] for p in m.poses],
                         dtype=float).reshape(-1, 3)
        frame = str(m.header.frame_id or "map")
    except (AttributeError, TypeError, ValueError) as e:  # the bag's own schema for the type lacks a field
        raise BagError(f"{path}: the message on {topic!r} does not decode as a nav_msgs/msg/Path ({e})") from None
    if len(poses) < 2 or not np.all(np.isfinite(poses)):
        raise BagError(f"{path}: the Path on {topic!r} needs at least 2 finite poses, got {len(poses)}")
    poses[:, 2] = np.unwrap(poses[:, 2])
    return poses, frame.lstrip("/")


def _scan_from_msg(m: Any) -> Any:
    return _core.LaserScan(angle_min=float(m.angle_min), angle_max=float(m.angle_max),
                           angle_increment=float(m.angle_increment), range_min=float(m.range_min),
                           range_max=float(m.range_max), ranges=np.asarray(m.ranges, dtype=np.float64),
                           intensities=np.asarray(m.intensities, dtype=np.float64) if len(m.intensities) else None,
                           time=_stamp(m.header))


def read_scan_points(path: PathLike, topic: str, frame: str, scan_pose: Optional[Sequence[float]] = None,
                     tolerance: float = 0.5) -> Tuple[np.ndarray, int]:
    """World points (M, 2) [m] in ``frame`` of every LaserScan on ``topic``, and the number of scans.

    The scan frame's pose comes from /tf and /tf_static at each scan's stamp, or is ``scan_pose``
    (x, y, yaw in ``frame``) for every scan when given.
    """
    tf = TfBuffer()
    if scan_pose is None:
        for top, _, _, m in iter_messages(path, ["/tf", "/tf_static"]):
            tf.add(m, static=top == "/tf_static")
    pts: List[np.ndarray] = []
    n = 0
    for _, ty, _, m in iter_messages(path, [topic]):
        if ty != "sensor_msgs/msg/LaserScan":
            raise BagError(f"{path}: topic {topic!r} holds {ty}, expected sensor_msgs/msg/LaserScan")
        try:
            scan = _scan_from_msg(m)
            scan_frame = str(m.header.frame_id)
        except (AttributeError, TypeError, ValueError) as e:  # a bad value, or the bag's schema lacks a field
            raise BagError(f"{path}: {topic} message {n}: {e}") from None
        pose = (np.asarray(scan_pose, dtype=float) if scan_pose is not None
                else tf.lookup(frame, scan_frame, scan.time, tolerance))
        pts.append(np.asarray(scan.to_points(pose)))
        n += 1
    if n == 0:
        raise BagError(f"{path}: no messages on scan topic {topic!r}")
    return np.vstack(pts).reshape(-1, 2), n
