"""The ROS planner node's message handlers and its params files: bad messages are logged and
ignored (a callback that raised would end the node's spin), nothing non-finite is published,
and a params file goes through the bounded YAML reader (a key twice, an alias bomb, a device:
a ValueError naming the file). The handlers are driven through the fuzz target's harness
(fuzz/ros_targets.py: the real node object, its DDS side replaced)."""
from __future__ import annotations

import sys
from pathlib import Path

import pytest
import yaml

pytest.importorskip("rclpy", reason="the ROS node tests need the ros2 extra (pip install 'hyperspring[ros2]')")
pytest.importorskip("nav_msgs.msg", reason="the ROS node tests need the ros2 extra (pip install 'hyperspring[ros2]')")

FUZZ = Path(__file__).resolve().parent.parent / "fuzz"
sys.path.insert(0, str(FUZZ))
import ros_targets  # noqa: E402

from hyperspring.ros import params, planner_node  # noqa: E402

CORPUS = FUZZ / "corpus"


def drive(seed: str):
    """The planner node after the messages of a committed seed; (node, published messages)."""
    made = []
    build = ros_targets._node

    def spy(published):
        node = build(published)
        made.append((node, published))
        return node

    ros_targets._node = spy
    try:
        ros_targets.ros_planner((CORPUS / "ros_planner" / seed).read_bytes())
    finally:
        ros_targets._node = build
    return made[0]


def test_ros_targets_are_active():
    assert ros_targets.ROS_MISSING is None


def test_a_correction_from_scans_and_odometry_publishes_finite_plans():
    node, published = drive("correction")
    assert node.plans == 1 and node.node.logger.lines == []
    kinds = sorted(type(m).__name__ for m in published)
    assert kinds == ["DiagnosticArray", "MarkerArray", "Path", "Path", "Path", "PolygonStamped"], kinds
    for k, msg in enumerate(published):
        ros_targets._numbers(msg, str(k))


def test_a_map_whose_data_does_not_fit_its_size_is_logged_not_raised():
    node, published = drive("map_wrong_size")  # 8 x 12 cells of data, info says 8 x 13
    assert any("/goal_pose ignored: /map has 96 cells, its info says 13 x 8" in line for line in node.node.logger.lines), \
        node.node.logger.lines
    assert published == []


def test_a_non_finite_odometry_pose_is_ignored_with_a_warning():
    node, published = drive("nan_odometry")
    assert any("robot2 pose ignored: not finite" in line for line in node.node.logger.lines), node.node.logger.lines
    assert node.core.robot[1] is None and published == []


def test_finding_check_catches_a_nan_in_a_published_path():
    from hyperspring.ros import live

    msg = live.path_message([[0.0, 0.0, 0.0], [1.0, float("nan"), 0.0]], "map", live.stamp(1.0))
    with pytest.raises(ros_targets.FuzzFinding, match="non-finite"):
        ros_targets._numbers(msg, "path")


@pytest.fixture()
def known():
    sc = ros_targets._scenario()
    return params.settings_parameters(planner_node.planner_groups(sc, "hyperelliptic"))


@pytest.mark.parametrize("name,message", [
    ("duplicate_key.yaml", r"duplicate key 'optimizer.k' at line 4 \(first given at line 3\)"),
    ("laughs.yaml", "billion laughs"),
    ("nan_value.yaml", r"optimizer.k: nan is outside"),
    ("unknown_key.yaml", "unknown parameter 'optimizer.not_a_field'"),
])
def test_params_file_problems_name_the_file(known, name, message):
    path = CORPUS / "ros_params" / name
    with pytest.raises(ValueError, match=message) as e:
        params.load_params_file(str(path), "hyperspring_planner", known)
    assert str(path) in str(e.value)


def test_params_file_that_is_a_device_is_refused(known):
    with pytest.raises(ValueError, match=r"not a regular file \(a device\)"):
        params.load_params_file("/dev/zero", "hyperspring_planner", known)


def _params_text(known) -> str:
    tree: dict = {}
    for q in known:
        group, field = q.name.split(".", 1)
        tree.setdefault(group, {})[field] = q.value
    return yaml.safe_dump({"hyperspring_planner": {"ros__parameters": tree}}, sort_keys=False)


def test_the_corpus_params_file_names_every_parameter(known):
    # The fuzzer's seed: regenerate it with the text below when a settings field is added.
    assert (CORPUS / "ros_params" / "all_parameters.yaml").read_text() == _params_text(known)


def test_every_parameter_round_trips_through_a_params_file(known, tmp_path):
    path = tmp_path / "all_parameters.yaml"
    path.write_text(_params_text(known))
    values = params.load_params_file(str(path), "hyperspring_planner", known)
    assert set(values) == {q.name for q in known}
