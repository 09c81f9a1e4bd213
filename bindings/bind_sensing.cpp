// Bindings for what the simulator's sensors produce: LaserScan (ROS conventions) and
// OdometryDrift. Registered by bind_simulator before the types that return them.
#include "common.hpp"
#include "declared.hpp"
#include "sim/result_fields.hpp"
#include "hyperspring/sim/laser_scan.hpp"
#include "hyperspring/sim/path_scans.hpp"
#include "hyperspring/sim/simulator.hpp"

namespace hyperspring::bindings {

void bind_sensing_types(py::module_& m) {
  py::class_<LaserScan>(m, "LaserScan", R"doc(
One scan in ROS sensor_msgs/LaserScan conventions (REP 117): beam k at angle_min + k*angle_increment
in the sensor frame; ranges [m] +inf no return, -inf too close, NaN invalid; valid returns are finite
with range_min <= r <= range_max. The simulator returns these (Simulator.scan); construct one to hand
in your own scan: LaserScan(angle_min, angle_max, angle_increment, range_min, range_max, ranges,
intensities=None, time=0.0, robot=0). angle_max is the last beam's angle, so
len(ranges) = (angle_max - angle_min) / angle_increment + 1. Bad values raise ValueError naming the field.
)doc")
      .def(py::init([](double angle_min, double angle_max, double angle_increment, double range_min, double range_max,
                       ArrayLike ranges, OptionalArrayLike intensities, double time, int robot) {
             LaserScan s;
             s.angle_min = angle_min;
             s.angle_max = angle_max;
             s.angle_increment = angle_increment;
             s.range_min = range_min;
             s.range_max = range_max;
             s.ranges = vector_view(to_vector(ranges, "ranges"));
             if (!intensities.is_none()) s.intensities = vector_view(to_vector(intensities, "intensities"));
             s.time = time;
             if (robot != 0 && robot != 1) throw py::value_error("scan.robot must be 0 or 1, got " + std::to_string(robot));
             s.robot = robot;
             validate(s);
             return s;
           }),
           py::arg("angle_min"), py::arg("angle_max"), py::arg("angle_increment"), py::arg("range_min"),
           py::arg("range_max"), py::arg("ranges"), py::arg("intensities") = py::none(), py::arg("time") = 0.0,
           py::arg("robot") = 0)
      .HS_RO(LaserScan, time, "[s]")
      .HS_RO(LaserScan, robot, "0: robot 1, 1: robot 2")
      .HS_RO(LaserScan, angle_min, "[rad]")
      .HS_RO(LaserScan, angle_max, "[rad]")
      .HS_RO(LaserScan, angle_increment, "[rad]")
      .HS_RO(LaserScan, range_min, "[m]")
      .HS_RO(LaserScan, range_max, "[m]")
      .HS_RO(LaserScan, ranges, "(beams,) float64 [m]")
      .HS_RO(LaserScan, intensities, "(beams,) or (0,) float64, device units")
      .HS_RO(LaserScan, pose_true, "(3,) sensor pose the beams were cast from")
      .HS_RO(LaserScan, pose_believed, "(3,) sensor pose the robot believes")
      .def(
          "points_world", [](const LaserScan& s, ArrayLike pose) { return s.points_world(to_pose(pose, "pose")); },
          py::arg("pose"), "(K, 2) finite returns placed in the world with the sensor pose (x, y, theta) [m].")
      .def(
          "to_points", [](const LaserScan& s, ArrayLike pose) { return s.points_world(to_pose(pose, "pose")); },
          py::arg("pose"), "(K, 2) world points [m] of the valid returns, beam order, for the sensor pose (x, y, theta).")
      .def("points_believed", &LaserScan::points_believed, "(K, 2) returns placed with pose_believed [m].")
      .def("valid_returns", &LaserScan::valid_returns, "number of valid returns (finite, range_min <= r <= range_max)");

  py::class_<OdometryDrift>(m, "OdometryDrift", "Random-walk drift of one believed pose (std sigma*sqrt(distance)).")
      .def(py::init<const LocalizationSettings&, std::uint64_t>(), py::arg("settings"), py::arg("seed"))
      .def("advance", &OdometryDrift::advance, py::arg("distance"),
           "Adds the drift for a travelled distance [m] >= 0; returns the error (dx, dy, dtheta).")
      .def(
          "believed", [](const OdometryDrift& d, ArrayLike pose) { return d.believed(to_pose(pose, "pose")); },
          py::arg("true_pose"), "true pose + accumulated error")
      .def_property_readonly("error", &OdometryDrift::error, "(3,) accumulated error");

  bind_enum<EventKind>(m);

  m.def(
      "sensed_points_along",
      [](const Scene& scene, ArrayLike poses, std::uint64_t seed, double spacing) {
        const CArray a = to_array(poses, "object_poses");
        if (a.ndim() != 2 || a.shape(1) != 3) throw py::value_error("object_poses must be an (N, 3) array, got " + shape_string(a));
        const PoseMatrix p = Eigen::Map<const PoseMatrix>(a.data(), a.shape(0), 3);
        py::gil_scoped_release release;
        return sensed_points_along(scene, p, seed, spacing);
      },
      py::arg("scene"), py::arg("object_poses"), py::arg("seed"), py::arg("spacing") = 0.02,
      "(M, 2) returns [m] of laser scans of both robots (robot 1 first) at each object pose (N, 3), cast like "
      "the simulator's lasers (true obstacles and walls, occlusion, range limit, the scene's laser noise and "
      "dropouts drawn from seed), thinned to one per spacing x spacing cell [m] (0: all).");
}

}  // namespace hyperspring::bindings
