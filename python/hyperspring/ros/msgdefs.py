"""ROS 2 message definitions (``ros2msg`` schema text) for the types hyperspring's bags use.

Each schema is the message's own fields followed by its dependencies, each after a line of
80 ``=`` and ``MSG: <package>/<Name>``, as rosbag2's MCAP storage writes them. The field
lists are those of the ROS 2 interface packages (builtin_interfaces, std_msgs, geometry_msgs,
sensor_msgs, nav_msgs, tf2_msgs, visualization_msgs, rosgraph_msgs as of Humble and later), so the CDR bytes
written with them are what a ROS 2 node publishing these types sends. Comments and constants
are left out: they do not change the wire format.
"""
from __future__ import annotations

from typing import Dict, List

__all__ = ["FIELDS", "schema_text"]

#: each type's own fields, in order (the wire order)
FIELDS: Dict[str, str] = {
    "builtin_interfaces/Time": "int32 sec\nuint32 nanosec",
    "builtin_interfaces/Duration": "int32 sec\nuint32 nanosec",
    "std_msgs/Header": "builtin_interfaces/Time stamp\nstring frame_id",
    "std_msgs/ColorRGBA": "float32 r\nfloat32 g\nfloat32 b\nfloat32 a",
    "geometry_msgs/Vector3": "float64 x\nfloat64 y\nfloat64 z",
    "geometry_msgs/Point": "float64 x\nfloat64 y\nfloat64 z",
    "geometry_msgs/Point32": "float32 x\nfloat32 y\nfloat32 z",
    "geometry_msgs/Quaternion": "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1",
    "geometry_msgs/Pose": "Point position\nQuaternion orientation",
    "geometry_msgs/PoseStamped": "std_msgs/Header header\nPose pose",
    "geometry_msgs/Transform": "Vector3 translation\nQuaternion rotation",
    "geometry_msgs/TransformStamped": "std_msgs/Header header\nstring child_frame_id\nTransform transform",
    "geometry_msgs/Polygon": "Point32[] points",
    "geometry_msgs/PolygonStamped": "std_msgs/Header header\nPolygon polygon",
    "sensor_msgs/LaserScan": ("std_msgs/Header header\nfloat32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\n"
                              "float32 time_increment\nfloat32 scan_time\nfloat32 range_min\nfloat32 range_max\n"
                              "float32[] ranges\nfloat32[] intensities"),
    "sensor_msgs/CompressedImage": "std_msgs/Header header\nstring format\nuint8[] data",
    "nav_msgs/Path": "std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses",
    "nav_msgs/MapMetaData": ("builtin_interfaces/Time map_load_time\nfloat32 resolution\nuint32 width\nuint32 height\n"
                             "geometry_msgs/Pose origin"),
    "nav_msgs/OccupancyGrid": "std_msgs/Header header\nMapMetaData info\nint8[] data",
    "tf2_msgs/TFMessage": "geometry_msgs/TransformStamped[] transforms",
    "rosgraph_msgs/Clock": "builtin_interfaces/Time clock",
    "geometry_msgs/Twist": "Vector3 linear\nVector3 angular",
    "geometry_msgs/PoseWithCovariance": "Pose pose\nfloat64[36] covariance",
    "geometry_msgs/TwistWithCovariance": "Twist twist\nfloat64[36] covariance",
    "geometry_msgs/PoseArray": "std_msgs/Header header\nPose[] poses",
    "nav_msgs/Odometry": ("std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
                          "geometry_msgs/TwistWithCovariance twist"),
    "visualization_msgs/UVCoordinate": "float32 u\nfloat32 v",
    "visualization_msgs/MeshFile": "string filename\nuint8[] data",
    "visualization_msgs/Marker": (
        "int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\nint32 LINE_STRIP=4\nint32 LINE_LIST=5\n"
        "int32 CUBE_LIST=6\nint32 SPHERE_LIST=7\nint32 POINTS=8\nint32 ADD=0\nint32 DELETE=2\nint32 DELETEALL=3\n"
        "std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\ngeometry_msgs/Pose pose\n"
        "geometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\nbuiltin_interfaces/Duration lifetime\n"
        "bool frame_locked\ngeometry_msgs/Point[] points\nstd_msgs/ColorRGBA[] colors\nstring texture_resource\n"
        "sensor_msgs/CompressedImage texture\nUVCoordinate[] uv_coordinates\nstring text\nstring mesh_resource\n"
        "MeshFile mesh_file\nbool mesh_use_embedded_materials"),
    "visualization_msgs/MarkerArray": "Marker[] markers",
}

_PRIMITIVES = {"bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32", "uint32",
               "int64", "uint64", "string", "wstring"}


def _deps(name: str) -> List[str]:
    """Full names of the types ``name``'s fields use (relative names resolve in its package)."""
    pkg = name.split("/")[0]
    out = []
    for line in FIELDS[name].splitlines():
        t = line.split()[0].split("[")[0]
        if t in _PRIMITIVES or "=" in line.split()[1]:
            continue
        out.append(t if "/" in t else f"{pkg}/{t}")
    return out


def schema_text(ros2_name: str) -> str:
    """The ros2msg schema of e.g. ``"sensor_msgs/msg/LaserScan"``: its fields, then every dependency once."""
    name = ros2_name.replace("/msg/", "/")
    if name not in FIELDS:
        raise ValueError(f"no message definition for {ros2_name!r} (known: {', '.join(sorted(FIELDS))})")
    order: List[str] = []
    todo = _deps(name)
    while todo:
        d = todo.pop(0)
        if d not in order:
            order.append(d)
            todo.extend(_deps(d))
    parts = [FIELDS[name]] + [f"{'=' * 80}\nMSG: {d}\n{FIELDS[d]}" for d in order]
    return "\n".join(parts) + "\n"
