"""Live ``/tf`` and ``/tf_static`` (tf2_msgs/TFMessage): the simulator's frames (REP 105) and
planar poses read back from them. ``tf2_msgs`` has no wheel; ``python -m
hyperspring.ros.tf2_build`` (run by scripts/setup.sh) builds it. Without it the nodes publish
no tf (:func:`available` is False) and poses travel as ``nav_msgs/Odometry`` only.

Frames (the same as a bag of ``hyperspring run --bag``): ``map`` → ``object`` (the true object),
per robot ``map`` → ``robotN/odom`` (the localisation's correction: true ∘ believed⁻¹) →
``robotN/base_link`` (the believed pose, odometry drift included), so ``map`` → ``base_link``
is the true pose; static ``robotN/base_link`` → ``robotN/laser`` (identity).
"""
from __future__ import annotations

import importlib
import importlib.util
import math
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from . import live

__all__ = ["available", "message_type", "compose", "transform", "planar", "robot_transforms", "sim_transforms", "static_transforms", "TfPoses"]


def available() -> bool:
    """Whether ``tf2_msgs`` is importable (built into this environment)."""
    return importlib.util.find_spec("tf2_msgs") is not None


def message_type() -> Any:
    """The tf2_msgs/msg/TFMessage class (ImportError naming the build step when it is not built)."""
    try:
        return importlib.import_module("tf2_msgs.msg").TFMessage
    except ImportError as e:
        raise ImportError(f"tf2_msgs is not built: python -m hyperspring.ros.tf2_build ({e})") from None


def transform(parent: str, child: str, x: float, y: float, yaw: float, t: Any) -> Any:
    """geometry_msgs/TransformStamped of a planar pose (x, y [m], yaw [rad]) of ``child`` in ``parent``."""
    from geometry_msgs.msg import TransformStamped

    m = TransformStamped()
    m.header.frame_id, m.header.stamp, m.child_frame_id = parent, t, child
    m.transform.translation.x, m.transform.translation.y = float(x), float(y)
    r = m.transform.rotation
    r.x, r.y, r.z, r.w = live.yaw_quaternion(float(yaw))
    return m


def planar(tf: Any) -> np.ndarray:
    """(x, y, yaw) of a geometry_msgs/TransformStamped (the planar part)."""
    return np.array([tf.transform.translation.x, tf.transform.translation.y, live.quaternion_yaw(tf.transform.rotation)])


def compose(a: "np.ndarray", b: "np.ndarray") -> np.ndarray:
    """The planar pose ``a ∘ b`` (b expressed in a's frame)."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return np.array([a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], math.remainder(a[2] + b[2], 2 * math.pi)])


def robot_transforms(robot: int, true: "np.ndarray", believed: "np.ndarray", t: Any) -> List[Any]:
    """REP 105 for robot ``robot`` (1 or 2): map → robotN/odom (true ∘ believed⁻¹) and
    robotN/odom → robotN/base_link (the believed pose)."""
    dth = float(true[2]) - float(believed[2])
    c, s = math.cos(dth), math.sin(dth)
    tx = float(true[0]) - (c * float(believed[0]) - s * float(believed[1]))
    ty = float(true[1]) - (s * float(believed[0]) + c * float(believed[1]))
    odom = f"robot{robot}/odom"
    return [transform("map", odom, tx, ty, dth, t), transform(odom, f"robot{robot}/base_link", believed[0], believed[1], believed[2], t)]


def sim_transforms(state: Any, t: Any) -> Any:
    """The simulator's /tf message of one state: map → object, and each robot's chain."""
    obj = np.asarray(state.object_true, dtype=float)
    out = [transform("map", "object", obj[0], obj[1], obj[2], t)]
    for i, (true, bel) in enumerate(((state.robot1_true, state.robot1_believed),
                                     (state.robot2_true, state.robot2_believed))):
        out += robot_transforms(i + 1, np.asarray(true, dtype=float), np.asarray(bel, dtype=float), t)
    return message_type()(transforms=out)


def static_transforms(t: Any) -> Any:
    """/tf_static: each laser at its robot's base_link (identity)."""
    return message_type()(transforms=[transform(f"robot{i}/base_link", f"robot{i}/laser", 0.0, 0.0, 0.0, t) for i in (1, 2)])


class TfPoses:
    """Planar poses of frames in a global frame from the /tf and /tf_static messages received:
    the newest sample of each link, composed along the parents up to the global frame."""

    def __init__(self, frame: str = "map") -> None:
        self.frame = frame
        self.links: Dict[str, Tuple[str, np.ndarray, Tuple[int, int]]] = {}  # child -> (parent, pose, stamp)

    def add(self, msg: Any) -> List[str]:
        """Takes a TFMessage; returns the child frames it updated."""
        out = []
        for tf in msg.transforms:
            child, parent = tf.child_frame_id.lstrip("/"), tf.header.frame_id.lstrip("/")
            pose = planar(tf)
            if child and parent and np.all(np.isfinite(pose)):
                self.links[child] = (parent, pose, (int(tf.header.stamp.sec), int(tf.header.stamp.nanosec)))
                out.append(child)
        return out

    def lookup(self, child: str) -> Optional[Tuple[np.ndarray, Tuple[int, int]]]:
        """(pose of ``child`` in the global frame, the stamp of its own link), or None when its chain
        does not reach the global frame. Each link is its newest sample (no interpolation)."""
        pose, frame = np.zeros(3), child.lstrip("/")
        first: Optional[Tuple[int, int]] = None
        for _ in range(32):  # a chain longer than this is a loop
            if frame == self.frame:
                return (pose, first) if first is not None else None
            link = self.links.get(frame)
            if link is None:
                return None
            parent, p, st = link
            first = st if first is None else first
            pose, frame = compose(p, pose), parent
        return None
