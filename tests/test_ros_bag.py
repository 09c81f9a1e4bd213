"""ROS 2 bags without ROS 2: a run written as MCAP and read back with an
independent reader (mcap's reader and mcap_ros2's CDR decoder), checking schemas, topics,
counts and values; a user's bag (path + scans + a tf chain) corrected by `optimize --bag`."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

mcap_reader = pytest.importorskip("mcap.reader", reason="ROS bags need the mcap packages (hyperspring[ros])")
mcap_decoder = pytest.importorskip("mcap_ros2.decoder", reason="ROS bags need mcap-ros2-support (hyperspring[ros])")

import hyperspring as hs  # noqa: E402
from hyperspring import cli  # noqa: E402
from hyperspring.ros import TOPICS, ScanRecorder, read_path, read_scan_points, write_run_bag  # noqa: E402
from hyperspring.ros.bag import QOS_KIND, SIM_EPOCH  # noqa: E402
from hyperspring.ros.bag_read import BagError, yaw_of  # noqa: E402
from hyperspring.ros.msgdefs import schema_text  # noqa: E402
from hyperspring.runs import run_scenario  # noqa: E402
from hyperspring.planning import rasterize  # noqa: E402
from hyperspring.scenario import load_scenario, obstacle_boundary_points, parse_scenario  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]

TINY = """format: hyperspring-scenario/1
name: tiny
workspace: {lower: [-1.0, -1.0], upper: [3.5, 3.0], walls: true}
obstacles:
  boxes: [{center: [1.2, 0.55], size: [0.3, 0.3]}]
  circles: [{center: [2.5, 2.2], radius: 0.2}]
object: {length: 1.0, width: 0.2, mass: 5.0}
supports: {robot_distance: 0.8}
robots: {radius: 0.12}
start: [0.0, 1.0, 0deg]
goal: [2.4, 1.0, 0deg]
path: {points: 12, heading_rule: interpolate, waypoints: []}
sensor:
  laser: {beams: 90, angle_increment: 4deg, range_max: 2.0}
simulation: {timeout: 30}
"""


def read_back(path):
    """{topic: [(schema name, schema encoding, message encoding, log_time, decoded)]} with an independent reader."""
    out: dict = {}
    with open(path, "rb") as f:
        reader = mcap_reader.make_reader(f, decoder_factories=[mcap_decoder.DecoderFactory()])
        for schema, channel, message, decoded in reader.iter_decoded_messages():
            out.setdefault(channel.topic, []).append(
                (schema.name, schema.encoding, channel.message_encoding, message.log_time, decoded))
    return out


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    sc = parse_scenario(TINY)
    rec = ScanRecorder(period=0.5)
    res = run_scenario(sc, "hyperelliptic", on_step=rec)
    bag = tmp_path_factory.mktemp("bag") / "run.mcap"
    counts = write_run_bag(bag, sc, res, rec.scans, rate=5.0, scan_period=rec.period)
    return sc, res, rec, bag, counts


def test_schemas_topics_and_counts(tiny_run):
    sc, res, rec, bag, counts = tiny_run
    got = read_back(bag)
    assert set(got) == set(TOPICS)
    for topic, msgs in got.items():
        assert {m[0] for m in msgs} == {TOPICS[topic]}, topic
        assert {(m[1], m[2]) for m in msgs} == {("ros2msg", "cdr")}
        assert len(msgs) == counts[topic]
        times = [m[3] for m in msgs]
        assert times == sorted(times)
    n_scans = len(rec.scans) // 2
    assert n_scans >= 3 and len(got["/robot1/scan"]) == len(got["/robot2/scan"]) == n_scans
    assert len(got["/object/plan"]) == len(res.replans_log) >= 1
    assert len(got["/map"]) == len(got["/obstacles"]) == len(got["/plan"]) == len(got["/tf_static"]) == 1
    # /tf: one message per 0.2 s of the series (plus the last sample) plus one per scan
    assert len(got["/tf"]) == len(got["/object/footprint"]) + len(rec.scans)
    assert len(got["/clock"]) == len(got["/robot1/odom"]) == len(got["/hyperspring/markers"]) == len(
        got["/object/footprint"])
    first = min(m[3] for msgs in got.values() for m in msgs)
    assert first >= SIM_EPOCH * 10**9  # simulated time from 2026, not 1970


def test_values_read_back(tiny_run):
    sc, res, rec, bag, _ = tiny_run
    got = read_back(bag)
    s0 = rec.scans[0]
    m = got["/robot1/scan"][0][4]
    assert m.header.frame_id == "robot1/laser"
    assert m.angle_min == pytest.approx(s0.angle_min, abs=1e-6) and m.range_max == pytest.approx(2.0)
    np.testing.assert_array_equal(np.asarray(m.ranges), np.asarray(s0.ranges, dtype=np.float32))
    plan = got["/plan"][0][4]
    poses = np.array([[p.pose.position.x, p.pose.position.y, yaw_of(p.pose.orientation)] for p in plan.poses])
    np.testing.assert_allclose(poses, res.preplanned.object_poses, atol=1e-12)
    grid = got["/map"][0][4]
    want = rasterize(sc.prior_map, sc.workspace, 0.05)
    assert (grid.info.width, grid.info.height) == (want.cols, want.rows)
    np.testing.assert_array_equal(np.asarray(grid.data, dtype=np.int8).reshape(want.rows, want.cols), want.cells)
    assert grid.info.origin.position.x == pytest.approx(want.origin[0])
    markers = got["/obstacles"][0][4].markers
    assert [mk.type for mk in markers] == [1, 3, 4]  # box CUBE, circle CYLINDER, walls LINE_STRIP
    assert (markers[0].pose.position.x, markers[0].scale.x, markers[1].scale.x) == (1.2, pytest.approx(0.3), 0.4)
    tf = got["/tf"][0][4].transforms
    assert [(t.header.frame_id, t.child_frame_id) for t in tf] == [
        ("map", "object"), ("map", "robot1/odom"), ("robot1/odom", "robot1/base_link"),
        ("map", "robot2/odom"), ("robot2/odom", "robot2/base_link")]  # REP 105 per robot
    np.testing.assert_allclose([tf[0].transform.translation.x, tf[0].transform.translation.y,
                                yaw_of(tf[0].transform.rotation)], res.object_true[0], atol=1e-12)
    static = got["/tf_static"][0][4].transforms
    assert [(t.header.frame_id, t.child_frame_id) for t in static] == [("robot1/base_link", "robot1/laser"),
                                                                       ("robot2/base_link", "robot2/laser")]
    odom = got["/robot1/odom"][0][4]
    assert (odom.header.frame_id, odom.child_frame_id) == ("map", "robot1/base_link")
    np.testing.assert_allclose([odom.pose.pose.position.x, odom.pose.pose.position.y], res.robot1_believed[0][:2])
    assert {mk.ns for mk in got["/hyperspring/markers"][0][4].markers} == {"object", "robot1", "robot2"}
    poly = got["/object/footprint"][0][4].polygon.points
    corners = np.array([[p.x, p.y] for p in poly])
    np.testing.assert_allclose(corners.mean(axis=0), res.object_true[0][:2], atol=1e-5)
    np.testing.assert_allclose(np.linalg.norm(corners[1] - corners[0]), 1.0, atol=1e-5)
    corrected = got["/object/plan"][0][4]
    r0 = res.replans_log[0]
    assert corrected.header.stamp.sec - SIM_EPOCH + 1e-9 * corrected.header.stamp.nanosec == pytest.approx(r0.time)
    assert len(corrected.poses) == len(r0.theta)


def test_our_reader_recovers_the_run(tiny_run):
    sc, res, rec, bag, _ = tiny_run
    poses, frame = read_path(bag, "/plan")
    assert frame == "map"
    np.testing.assert_allclose(poses, res.preplanned.object_poses, atol=1e-12)
    pts, n = read_scan_points(bag, "/robot1/scan", "map")  # poses from /tf (map -> robot1/laser)
    want = np.vstack([np.asarray(s.to_points(s.pose_true)) for s in rec.scans if s.robot == 0])
    assert n == len(rec.scans) // 2
    np.testing.assert_allclose(pts, want, atol=1e-5)  # float32 ranges in the bag


def test_channels_carry_the_live_nodes_qos(tiny_run):
    from mcap.reader import make_reader

    bag = tiny_run[3]
    with open(bag, "rb") as f:
        channels = {c.topic: c for c in make_reader(f).get_summary().channels.values()}
    assert set(channels) == set(TOPICS)
    for topic, c in channels.items():
        meta = c.metadata["offered_qos_profiles"]
        kind = QOS_KIND.get(topic, "reliable")
        assert ("durability: 1" in meta) == (kind == "latched"), topic  # transient local: /map, /tf_static, ...
        assert ("reliability: 2" in meta) == (kind == "sensor"), topic  # best effort: the scans


def test_schema_text_lists_each_dependency_once():
    text = schema_text("visualization_msgs/msg/MarkerArray")
    assert text.startswith("Marker[] markers\n")
    for dep in ("visualization_msgs/Marker", "std_msgs/Header", "geometry_msgs/Pose", "sensor_msgs/CompressedImage",
                "visualization_msgs/MeshFile", "builtin_interfaces/Duration"):
        assert text.count(f"MSG: {dep}\n") == 1, dep
    with pytest.raises(ValueError, match="no message definition"):
        schema_text("foo_msgs/msg/Bar")


# ---- a user's bag: path + scans in a sensor frame, tf chain map -> odom -> base_scan --------

def _cast(pose, points, beams=360, range_max=4.0):
    """A scan of ``points`` from ``pose``: per beam the nearest point within half a beam."""
    inc = 2 * math.pi / beams
    d = points - pose[:2]
    r = np.hypot(d[:, 0], d[:, 1])
    a = np.mod(np.arctan2(d[:, 1], d[:, 0]) - pose[2] + math.pi, 2 * math.pi) - math.pi
    k = np.clip(np.rint((a + math.pi) / inc).astype(int), 0, beams - 1)
    ranges = np.full(beams, np.inf)
    near = r <= range_max
    np.minimum.at(ranges, k[near], r[near])
    return -math.pi, -math.pi + (beams - 1) * inc, inc, ranges


def write_user_bag(path, sc, with_tf=True):
    from mcap_ros2.writer import Writer

    from hyperspring.ros.bag import quaternion, stamp

    pre = sc.preplanned()
    pts = obstacle_boundary_points(sc.obstacles, sc.workspace, 0.01)
    odom = np.array([0.5, -0.25, 0.3])  # map -> odom, static
    with open(path, "wb") as f:
        w = Writer(f)
        sch = {t: w.register_msgdef(t, schema_text(t)) for t in
               ("nav_msgs/msg/Path", "sensor_msgs/msg/LaserScan", "tf2_msgs/msg/TFMessage")}
        hdr = lambda t, fr: {"stamp": stamp(t), "frame_id": fr}  # noqa: E731

        def tr(t, parent, child, x, y, yaw):
            return {"header": hdr(t, parent), "child_frame_id": child,
                    "transform": {"translation": {"x": x, "y": y, "z": 0.0}, "rotation": quaternion(yaw)}}

        if with_tf:
            w.write_message("/tf_static", sch["tf2_msgs/msg/TFMessage"],
                            {"transforms": [tr(0.0, "map", "odom", *odom)]}, log_time=0)
        w.write_message("/plan", sch["nav_msgs/msg/Path"], {"header": hdr(0.0, "map"), "poses": [
            {"header": hdr(0.0, "map"), "pose": {"position": {"x": p[0], "y": p[1], "z": 0.0},
                                                 "orientation": quaternion(p[2])}} for p in pre.object_poses]},
                        log_time=0)
        for i, sensor in enumerate(np.vstack([pre.P, pre.Q])[::3]):
            t = 0.5 * (i + 1)
            pose = np.array([sensor[0], sensor[1], 0.2 * i])  # in map
            # the same pose expressed in odom: odom^-1 * pose
            c, s = math.cos(odom[2]), math.sin(odom[2])
            dx, dy = pose[0] - odom[0], pose[1] - odom[1]
            in_odom = (c * dx + s * dy, -s * dx + c * dy, pose[2] - odom[2])
            if with_tf:  # bracket the scan's stamp so the lookup interpolates
                for dt in (-0.1, 0.1):
                    w.write_message("/tf", sch["tf2_msgs/msg/TFMessage"],
                                    {"transforms": [tr(t + dt, "odom", "base_scan", *in_odom)]},
                                    log_time=int((t + dt) * 1e9))
            amin, amax, inc, ranges = _cast(pose, pts)
            w.write_message("/scan", sch["sensor_msgs/msg/LaserScan"], {
                "header": hdr(t, "base_scan"), "angle_min": amin, "angle_max": amax, "angle_increment": inc,
                "time_increment": 0.0, "scan_time": 0.1, "range_min": 0.05, "range_max": 4.0,
                "ranges": ranges.astype(np.float32).tolist(), "intensities": []}, log_time=int(t * 1e9))
        w.finish()
    return pts


def test_optimize_corrects_a_recorded_path_against_recorded_scans(tmp_path):
    doorway = ROOT / "scenarios" / "doorway.yaml"
    sc = load_scenario(doorway)
    truth = write_user_bag(tmp_path / "user.mcap", sc)
    pts, n = read_scan_points(tmp_path / "user.mcap", "/scan", "map")
    assert n >= 5 and len(pts) > 100
    # every scan point lies on the true boundary, to the beam binning of _cast (half a beam, 1/720
    # turn, at up to 4 m: 0.035 m) and float32 ranges; a wrong tf chain would miss by decimetres
    d = np.min(np.linalg.norm(pts[:, None, :] - truth[None, ::2, :], axis=2), axis=1)
    assert d.max() < 4.0 * math.pi / 360 + 0.01
    out = tmp_path / "out"
    rc = cli.main(["optimize", str(doorway), "--bag", str(tmp_path / "user.mcap"), "--scan-topic", "/scan",
                   "--path-topic", "/plan", "--out", str(out)])
    report = json.loads((out / "certificate.json").read_text())
    assert report["bag"]["scans"] == n and report["bag"]["frame"] == "map"
    assert report["certificate_preplanned"]["collision_free"] is False
    assert report["certificate"]["collision_free"] is True and rc == 0


def test_bag_errors(tmp_path):
    sc = load_scenario(ROOT / "scenarios" / "doorway.yaml")
    write_user_bag(tmp_path / "notf.mcap", sc, with_tf=False)
    with pytest.raises(BagError, match="frame 'base_scan' is not connected to 'map'"):
        read_scan_points(tmp_path / "notf.mcap", "/scan", "map")
    # a fixed pose instead of /tf works
    pts, n = read_scan_points(tmp_path / "notf.mcap", "/scan", "map", scan_pose=(0.0, 2.0, 0.0))
    assert n >= 5 and len(pts) > 0
    with pytest.raises(BagError, match="no messages on path topic '/nothing'"):
        read_path(tmp_path / "notf.mcap", "/nothing")
    with pytest.raises(BagError, match="holds sensor_msgs/msg/LaserScan, expected nav_msgs/msg/Path"):
        read_path(tmp_path / "notf.mcap", "/scan")
    assert cli.main(["optimize", str(ROOT / "scenarios" / "doorway.yaml"), "--bag", str(tmp_path / "none.mcap"),
                     "--out", str(tmp_path / "o")]) == 2
    assert cli.main(["run", str(ROOT / "scenarios" / "doorway.yaml"), "--bag", str(tmp_path / "x.bag"),
                     "--out", str(tmp_path / "o")]) == 2


@pytest.mark.skipif(not hasattr(hs, "Simulator"), reason="built without the simulator")
def test_run_bag_from_the_cli(tmp_path):
    (tmp_path / "tiny.yaml").write_text(TINY)
    rc = cli.main(["run", str(tmp_path / "tiny.yaml"), "--out", str(tmp_path / "o"), "--bag", str(tmp_path / "r.mcap")])
    assert rc == 0
    got = read_back(tmp_path / "r.mcap")
    assert set(got) == set(TOPICS) and len(got["/robot1/scan"]) >= 10


def test_bag_bytes_are_deterministic(tiny_run, tmp_path):
    sc, res, rec, bag, _ = tiny_run
    again = tmp_path / "again.mcap"
    write_run_bag(again, sc, res, rec.scans, rate=5.0, scan_period=rec.period)
    assert again.read_bytes() == bag.read_bytes()  # stamps are simulated time, no wall clock
