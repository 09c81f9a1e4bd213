"""The command line's ROS 2 bag options (hooked into hyperspring.cli): ``run --bag`` and
``optimize --bag --scan-topic --path-topic [--scan-pose X Y YAW]`` (docs/ros.md)."""
from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any, Dict, Optional, Tuple

import numpy as np
from .bag import ScanRecorder, require_mcap, write_run_bag
from .bag_read import BagError, read_path, read_scan_points

__all__ = ["add_run_args", "add_optimize_args", "recorder_for", "write_bag", "bag_inputs", "bag_topics"]


def add_run_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--bag", metavar="FILE.mcap", default=None,
                   help="also write the run as a ROS 2 bag (MCAP: the live nodes' topics, frames and QoS plus /tf, "
                   "/tf_static, /obstacles; docs/ros.md); needs hyperspring[ros]")


def add_optimize_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--bag", metavar="FILE.mcap", default=None,
                   help="optimise a recorded nav_msgs/Path against recorded sensor_msgs/LaserScans from a ROS 2 "
                   "bag (MCAP) instead of the scenario's path and points; the scenario gives the object, robots "
                   "and method (docs/ros.md)")
    p.add_argument("--scan-topic", default="/scan", metavar="TOPIC", help="LaserScan topic of --bag (default /scan)")
    p.add_argument("--path-topic", default="/plan", metavar="TOPIC",
                   help="nav_msgs/Path topic of --bag, object centre poses; its last message is used (default /plan)")
    p.add_argument("--scan-pose", type=float, nargs=3, default=None, metavar=("X", "Y", "YAW"),
                   help="pose [m, m, rad] of the scan frame in the path's frame for every scan (default: "
                   "looked up in the bag's /tf and /tf_static at each scan's stamp)")


def recorder_for(args: argparse.Namespace) -> Optional[Any]:
    """A ScanRecorder when ``--bag`` was given (checked before the run starts), else None."""
    if not getattr(args, "bag", None):
        return None

    _need_mcap()
    _check_target(args.bag)
    return ScanRecorder()


def _need_mcap() -> None:
    try:
        require_mcap()
    except ImportError:  # a usage error for the CLI (exit 2), not a traceback
        from .._optional import extra_hint

        raise ValueError(f"--bag needs mcap and mcap-ros2-support, which are not installed: "
                         f"{extra_hint('ros')}") from None


def _check_target(bag: str) -> None:
    p = Path(bag)
    if p.is_dir():
        raise ValueError(f"--bag {bag!r} is a folder; give a file name ending in .mcap")
    if p.suffix != ".mcap":
        raise ValueError(f"--bag {bag!r} must end in .mcap")


def write_bag(args: argparse.Namespace, sc: Any, result: Any, recorder: Any) -> Dict[str, int]:
    Path(args.bag).parent.mkdir(parents=True, exist_ok=True)
    return write_run_bag(args.bag, sc, result, recorder.scans, scan_period=recorder.period)


def bag_inputs(args: argparse.Namespace) -> Tuple[np.ndarray, np.ndarray, Dict[str, Any]]:
    """(object poses (N, 3), obstacle points (M, 2), a summary) read from ``--bag``."""
    _need_mcap()
    try:
        poses, frame = read_path(args.bag, args.path_topic)
        points, scans = read_scan_points(args.bag, args.scan_topic, frame, args.scan_pose)
    except BagError as e:
        if "no messages on" not in str(e):
            raise
        raise BagError(f"{e}; the bag's topics: {bag_topics(args.bag)} (--scan-topic, --path-topic)") from None
    raw = len(points)
    if raw and args.spacing > 0:  # one point per spacing-sized cell: repeated scans of a wall add nothing
        _, first = np.unique(np.floor(points / args.spacing).astype(np.int64), axis=0, return_index=True)
        points = np.ascontiguousarray(points[np.sort(first)])
    info = {"bag": str(args.bag), "path_topic": args.path_topic, "scan_topic": args.scan_topic, "frame": frame,
            "path_poses": int(len(poses)), "scans": int(scans), "scan_points": int(raw),
            "scan_points_kept": int(len(points)), "scan_pose": args.scan_pose or "from /tf"}
    return poses, points, info


def bag_topics(bag: str) -> str:
    """The topics of a bag with their message types and counts, for an error message ("none" when empty)."""
    from mcap.reader import make_reader

    with open(bag, "rb") as f:
        summary = make_reader(f).get_summary()
    if summary is None or not summary.channels:
        return "none"
    counts = summary.statistics.channel_message_counts if summary.statistics else {}
    names = []
    for cid, ch in sorted(summary.channels.items(), key=lambda kv: kv[1].topic):
        schema = summary.schemas.get(ch.schema_id)
        names.append(f"{ch.topic} ({schema.name if schema else '?'}, {counts.get(cid, 0)} messages)")
    return ", ".join(names)
