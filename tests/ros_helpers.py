"""Shared by the ROS 2 node tests: the skip when the ros2 extra is missing."""
import importlib.util

import pytest

MISSING = [m for m in ("rclpy", "nav_msgs", "sensor_msgs", "geometry_msgs", "visualization_msgs", "diagnostic_msgs",
                       "rosgraph_msgs") if importlib.util.find_spec(m) is None]
needs_ros2 = pytest.mark.skipif(bool(MISSING), reason=f"the ros2 extra is not installed (missing {', '.join(MISSING)}): "
                                "pip install 'hyperspring[ros2]'")
