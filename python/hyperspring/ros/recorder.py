"""Recording live ROS 2 topics to an MCAP bag (rosbag2's layout: ``ros2msg`` schemas from the
installed interface packages, CDR messages as received, each channel's offered QoS in its
metadata, log times in simulated time from ``/clock``)."""
from __future__ import annotations

import json
import math
import os
import signal
import sys
import threading
import time
from pathlib import Path
from typing import Any, Dict, List, Optional, Set, Tuple

from . import live, tf_live

__all__ = ["LIVE_TOPICS", "READY_TOPIC", "RECORD_DEPTH", "ros2msg_schema", "qos_metadata", "record_qos", "BagRecorder",
           "run_recorder"]

#: every topic of a launch: name -> (ROS 2 type, QoS kind of live.qos)
LIVE_TOPICS: Dict[str, Tuple[str, str]] = {
    "/clock": ("rosgraph_msgs/msg/Clock", "clock"),
    "/map": ("nav_msgs/msg/OccupancyGrid", "latched"),
    "/robot1/scan": ("sensor_msgs/msg/LaserScan", "sensor"),
    "/robot2/scan": ("sensor_msgs/msg/LaserScan", "sensor"),
    "/robot1/odom": ("nav_msgs/msg/Odometry", "reliable"),
    "/robot2/odom": ("nav_msgs/msg/Odometry", "reliable"),
    "/sim/truth": ("geometry_msgs/msg/PoseArray", "reliable"),
    "/robot1/cmd_vel": ("geometry_msgs/msg/Twist", "reliable"),
    "/robot2/cmd_vel": ("geometry_msgs/msg/Twist", "reliable"),
    "/robot1/plan": ("nav_msgs/msg/Path", "reliable"),
    "/robot2/plan": ("nav_msgs/msg/Path", "reliable"),
    "/object/plan": ("nav_msgs/msg/Path", "reliable"),
    "/object/footprint": ("geometry_msgs/msg/PolygonStamped", "latched"),
    "/hyperspring/markers": ("visualization_msgs/msg/MarkerArray", "reliable"),
    "/diagnostics": ("diagnostic_msgs/msg/DiagnosticArray", "reliable"),
}
if tf_live.available():  # built by python -m hyperspring.ros.tf2_build
    LIVE_TOPICS.update({"/tf": ("tf2_msgs/msg/TFMessage", "tf"), "/tf_static": ("tf2_msgs/msg/TFMessage", "latched")})

_PRIMITIVES = {"bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32", "uint32",
               "int64", "uint64", "string", "wstring"}


def _msg_file(pkg: str, name: str) -> Path:
    """The installed interface file: under a prefix of AMENT_PREFIX_PATH or this environment's (the wheels')."""
    prefixes = [p for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p] + [sys.prefix]
    for prefix in prefixes:
        f = Path(prefix) / "share" / pkg / "msg" / f"{name}.msg"
        if f.is_file():
            return f
    raise FileNotFoundError(f"no interface definition {pkg}/msg/{name}.msg under {', '.join(prefixes)}")


def _deps(pkg: str, text: str) -> List[str]:
    out = []
    for line in text.splitlines():
        parts = line.split("#", 1)[0].split()
        if len(parts) < 2 or "=" in parts[1] or (len(parts) > 2 and parts[2].startswith("=")):
            continue  # blank, comment or constant
        ty = parts[0].split("[", 1)[0].split("<=", 1)[0]
        if ty in _PRIMITIVES:
            continue
        out.append(ty if "/" in ty else ("std_msgs/Header" if ty == "Header" else f"{pkg}/{ty}"))
    return out


def ros2msg_schema(type_name: str) -> str:
    """The ``ros2msg`` schema text of a type (``pkg/msg/Name``): its .msg file, then each dependency's."""
    pkg, _, name = type_name.replace("/msg/", "/").partition("/")
    main = _msg_file(pkg, name).read_text()
    seen: Set[str] = set()
    parts: List[str] = []
    todo = _deps(pkg, main)
    while todo:
        dep = todo.pop(0)
        if dep in seen:
            continue
        seen.add(dep)
        dpkg, _, dname = dep.partition("/")
        text = _msg_file(dpkg, dname).read_text()
        parts.append("=" * 80 + f"\nMSG: {dpkg}/{dname}\n{text}")
        todo.extend(_deps(dpkg, text))
    return "\n".join([main] + parts)


def qos_metadata(kind: str) -> str:
    """rosbag2's ``offered_qos_profiles`` YAML for a QoS kind of :data:`live.QOS_SPEC` (no ROS 2 needed)."""
    rel, dur, depth = live.QOS_SPEC[kind]
    forever = "{sec: 9223372036, nsec: 854775807}"
    return (f"- history: 1\n  depth: {depth}\n  reliability: {rel}\n  durability: {dur}\n  deadline: {forever}\n"
            f"  lifespan: {forever}\n  liveliness: 1\n  liveliness_lease_duration: {forever}\n"
            "  avoid_ros_namespace_conventions: false\n")


#: where the recorder says that every one of its subscriptions is matched (std_msgs/String, latched)
READY_TOPIC = "/hyperspring/recorder_ready"
#: history of each recording subscription: deep enough that a burst waits in the reader, not lost
RECORD_DEPTH = 1000


def record_qos(kind: str) -> Any:
    """The recorder's QoS for a kind of topic: the publisher's reliability and durability (so a
    reliable publisher resends what the recorder missed and a latched one hands over its sample),
    keep last :data:`RECORD_DEPTH`."""
    q = live.qos(kind)
    q.depth = RECORD_DEPTH
    return q


class BagRecorder:
    """Subscribes to :data:`LIVE_TOPICS` (raw CDR) and writes them to an MCAP file (atomically)."""

    def __init__(self, node: Any, path: str) -> None:
        from importlib import import_module

        from mcap.writer import Writer

        self.path = Path(path)
        self.tmp = self.path.with_name(f".{self.path.name}.{os.getpid()}.tmp")
        self.file = open(self.tmp, "wb")
        self.writer = Writer(self.file)
        self.writer.start(profile="ros2", library="hyperspring")
        self.channels: Dict[str, int] = {}
        self.counts: Dict[str, int] = {t: 0 for t in LIVE_TOPICS}
        self.received = 0  # messages so far (all topics)
        self.clock_ns = live.SIM_EPOCH * 1_000_000_000
        self.lock = threading.Lock()
        self.closed = False
        self.subs: Dict[str, Any] = {}
        for topic, (ty, kind) in LIVE_TOPICS.items():
            pkg, _, name = ty.replace("/msg/", "/").partition("/")
            cls = getattr(import_module(f"{pkg}.msg"), name)
            schema = self.writer.register_schema(name=ty, encoding="ros2msg", data=ros2msg_schema(ty).encode())
            self.channels[topic] = self.writer.register_channel(
                topic=topic, message_encoding="cdr", schema_id=schema,
                metadata={"offered_qos_profiles": qos_metadata(kind)})
            self.subs[topic] = node.create_subscription(cls, topic, lambda b, t=topic: self._on(t, b),
                                                        record_qos(kind), raw=True)

    def unmatched(self) -> List[str]:
        """The topics with no matched publisher yet."""
        return [t for t, s in self.subs.items() if s.get_publisher_count() < 1]

    def _on(self, topic: str, data: bytes) -> None:
        with self.lock:
            if self.closed:
                return
            if topic == "/clock" and len(data) >= 12:  # CDR: 4-byte header, int32 sec, uint32 nanosec
                sec = int.from_bytes(data[4:8], "little", signed=True)
                self.clock_ns = max(self.clock_ns, sec * 1_000_000_000 + int.from_bytes(data[8:12], "little"))
            self.writer.add_message(channel_id=self.channels[topic], log_time=self.clock_ns, data=bytes(data),
                                    publish_time=self.clock_ns, sequence=self.counts[topic])
            self.counts[topic] += 1
            self.received += 1

    def close(self) -> Dict[str, int]:
        """Finishes the file (renamed into place); returns the message count per topic."""
        with self.lock:
            self.closed = True
            self.writer.finish()
            self.file.close()
            os.replace(self.tmp, self.path)
            return dict(self.counts)


def run_recorder(path: str, *, domain_id: Optional[int] = None, duration: float = 600.0,
                 counts_path: Optional[str] = None, quiet: float = 0.5, drain: float = 5.0) -> Dict[str, int]:
    """The recorder process (``hyperspring ros record``): records :data:`LIVE_TOPICS` to ``path``
    until SIGINT / SIGTERM or ``duration`` wall seconds, then drains (keeps recording until no
    message came for ``quiet`` s, at most ``drain`` s) and closes the bag.

    Its executor spins in a thread of its own; once every subscription is matched to a
    publisher it publishes a latched message on :data:`READY_TOPIC` (the simulator of a launch
    waits for it before its first period). Returns the message count per topic (also written
    as JSON to ``counts_path``, atomically, when given).
    """
    if not (duration > 0 and math.isfinite(duration)):
        raise ValueError(f"--duration must be a finite number of seconds > 0, got {duration!r}")
    if Path(path).suffix != ".mcap":
        raise ValueError(f"the bag {path!r} must end in .mcap")
    live.require_rclpy()
    live.apply_discovery(domain_id)
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.signals import SignalHandlerOptions
    from std_msgs.msg import String

    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.set())
    rclpy.init(args=[], signal_handler_options=SignalHandlerOptions.NO)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    try:
        node = rclpy.create_node("hyperspring_recorder")
        rec = BagRecorder(node, path)
        ready_pub = node.create_publisher(String, READY_TOPIC, live.qos("latched"))
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        spinner = threading.Thread(target=executor.spin, name="recorder-executor", daemon=True)
        spinner.start()
        end = time.monotonic() + duration
        ready = False
        while not stop.wait(0.02) and time.monotonic() < end:
            if not ready and not rec.unmatched():
                ready_pub.publish(String(data=f"recording {len(rec.subs)} topics"))
                print(f"recorder: every topic matched, recording to {path}", file=sys.stderr, flush=True)
                ready = True
        last, quiet_since, drain_end = rec.received, time.monotonic(), time.monotonic() + drain
        while time.monotonic() < drain_end and time.monotonic() - quiet_since < quiet:
            time.sleep(0.05)
            if rec.received != last:
                last, quiet_since = rec.received, time.monotonic()
        executor.shutdown(timeout_sec=2.0)
        counts = rec.close()
        if not ready:
            print(f"recorder: never matched {', '.join(rec.unmatched())}", file=sys.stderr, flush=True)
        node.destroy_node()
    finally:
        rclpy.try_shutdown()
    if counts_path:
        tmp = Path(counts_path).with_name(f".{Path(counts_path).name}.{os.getpid()}.tmp")
        tmp.write_text(json.dumps(counts, indent=2))
        os.replace(tmp, counts_path)
    print(f"recorder: {sum(counts.values())} messages on {sum(1 for v in counts.values() if v)} topics",
          file=sys.stderr, flush=True)
    return counts
