// Bindings for the simulator area: Scene and its settings (read/write fields,
// keyword construction), LaserScan, OdometryDrift, Simulator (step/run release
// the GIL; a Python callback re-acquires it only while it runs), SimulationResult
// (time series as NumPy arrays).
#include <string>

#include "bind_localization.hpp"
#include "common.hpp"
#include "cancellation.hpp"
#include "hyperspring/sim/laser_scan.hpp"
#include "hyperspring/sim/scene.hpp"
#include "hyperspring/sim/simulator.hpp"
#include "method/model_registry.hpp"
#include "named_choice.hpp"
#include "sim/localizer_registry.hpp"

namespace hyperspring::bindings {

namespace {

namespace {

void bind_workspace_and_obstacles(py::module_& m) {
  py::class_<Workspace>(m, "Workspace", "Rectangular workspace [m]; with walls, four boxes just outside it are obstacles.")
      .def(py::init([](const py::kwargs& kw) { return from_kwargs<Workspace>(kw, "Workspace"); }))
      .HS_XY(Workspace, lower, "(2,) lower-left corner [m]")
      .HS_XY(Workspace, upper, "(2,) upper-right corner [m], > lower")
      .HS_RW(Workspace, walls, "bool: add physical walls around the workspace")
      .HS_RW(Workspace, wall_thickness, "[m], >= 0.05")
      .def("__repr__", [](const Workspace& w) { return fields_repr(w, "Workspace", {"lower", "upper", "walls", "wall_thickness"}); });

  py::class_<BoxObstacle>(m, "BoxObstacle", "A box obstacle: centre (2,) [m], full sizes size_x, size_y [m] > 0, rotation theta [rad].")
      .def(py::init([](ArrayLike center, double size_x, double size_y, double theta) {
             return BoxObstacle{to_xy(center, "center"), size_x, size_y, theta};
           }),
           py::arg("center"), py::arg("size_x"), py::arg("size_y"), py::arg("theta") = 0.0)
      .HS_XY(BoxObstacle, center, "(2,) centre [m]")
      .HS_RW(BoxObstacle, size_x, "full size along the box's x-axis [m], > 0")
      .HS_RW(BoxObstacle, size_y, "full size along the box's y-axis [m], > 0")
      .HS_RW(BoxObstacle, theta, "rotation about the centre [rad]")
      .def("__repr__", [](const BoxObstacle& b) { return fields_repr(b, "BoxObstacle", {"center", "size_x", "size_y", "theta"}); });

  py::class_<ObstacleSet>(m, "ObstacleSet", R"doc(
One set of obstacles: boxes, circles, convex polygons and occupancy grids.

The list fields return copies: assign a whole list (``s.boxes = [...]``) or use the add_* methods.
Occupied grid cells are merged into boxes (merge_occupied_cells).
)doc")
      .def(py::init([](const py::kwargs& kw) { return from_kwargs<ObstacleSet>(kw, "ObstacleSet"); }))
      .HS_RW(ObstacleSet, boxes, "list[BoxObstacle]")
      .HS_RW(ObstacleSet, circles, "list[Circle]")
      .HS_RW(ObstacleSet, polygons, "list[ConvexPolygon] (convex, counter-clockwise; > 8 vertices are split into fans)")
      .HS_RW(ObstacleSet, grids, "list[OccupancyGrid]")
      .HS_RW(ObstacleSet, grid_unknown_is_occupied, "bool: unknown grid cells count as obstacles")
      .def(
          "add_box",
          [](ObstacleSet& s, ArrayLike center, double size_x, double size_y, double theta) {
            s.boxes.push_back(BoxObstacle{to_xy(center, "center"), size_x, size_y, theta});
          },
          py::arg("center"), py::arg("size_x"), py::arg("size_y"), py::arg("theta") = 0.0, "Appends a box [m, rad].")
      .def(
          "add_circle",
          [](ObstacleSet& s, ArrayLike center, double radius) {
            Circle c;
            c.center = to_xy(center, "center");
            c.radius = radius;
            s.circles.push_back(c);
          },
          py::arg("center"), py::arg("radius"), "Appends a circle [m].")
      .def(
          "add_polygon",
          [](ObstacleSet& s, ArrayLike vertices) {
            ConvexPolygon p;
            p.vertices = to_rows(vertices, "vertices");
            s.polygons.push_back(p);
          },
          py::arg("vertices"), "Appends a convex polygon, (K, 2) counter-clockwise vertices [m].")
      .def(
          "add_grid", [](ObstacleSet& s, const OccupancyGrid& g) { s.grids.push_back(g); }, py::arg("grid"),
          "Appends an occupancy grid (copied).")
      .def("__repr__", [](const ObstacleSet& s) {
        return "ObstacleSet(boxes=" + std::to_string(s.boxes.size()) + ", circles=" + std::to_string(s.circles.size()) +
               ", polygons=" + std::to_string(s.polygons.size()) + ", grids=" + std::to_string(s.grids.size()) + ")";
      });
}

void bind_object_and_robot(py::module_& m) {
  py::class_<ObjectSpec>(m, "ObjectSpec", "The carried L x H rectangle and its supports s1 < s2 on its x-axis [m].")
      .def(py::init([](const py::kwargs& kw) { return from_kwargs<ObjectSpec>(kw, "ObjectSpec"); }))
      .HS_RW(ObjectSpec, length, "L [m], > 0")
      .HS_RW(ObjectSpec, width, "H [m], > 0")
      .HS_RW(ObjectSpec, mass, "[kg], > 0")
      .HS_RW(ObjectSpec, s1, "support of robot 1 [m], in [-L/2, L/2]")
      .HS_RW(ObjectSpec, s2, "support of robot 2 [m], s1 < s2 <= L/2")
      .def("__repr__", [](const ObjectSpec& o) { return fields_repr(o, "ObjectSpec", {"length", "width", "mass", "s1", "s2"}); });

  using DD = DifferentialDriveSpec;
  py::class_<DD>(m, "DifferentialDriveSpec", "drive='differential_offset': wheels on one axle, support e ahead of it.")
      .def(py::init([](const py::kwargs& kw) { return from_kwargs<DD>(kw, "DifferentialDriveSpec"); }))
      .HS_RW(DD, wheel_base, "[m], > 0").HS_RW(DD, wheel_radius, "[m], > 0")
      .HS_RW(DD, max_wheel_speed, "[rad/s], > 0").HS_RW(DD, max_wheel_acceleration, "[rad/s^2], > 0")
      .HS_RW(DD, offset, "e: support ahead of the axle [m], > 0")
      .def("__repr__", [](const DD& d) {
        return fields_repr(d, "DifferentialDriveSpec",
                           {"wheel_base", "wheel_radius", "max_wheel_speed", "max_wheel_acceleration", "offset"});
      });
  py::class_<RobotSpec>(m, "RobotSpec", "Both robots: omnidirectional discs or off-axle differential drives.")
      .def(py::init([](const py::kwargs& kw) { return from_kwargs<RobotSpec>(kw, "RobotSpec"); }))
      .HS_RW(RobotSpec, radius, "footprint radius [m], > 0")
      .HS_RW(RobotSpec, mass, "[kg], > 0")
      .HS_RW(RobotSpec, max_speed, "[m/s], > 0")
      .HS_RW(RobotSpec, max_acceleration, "[m/s^2], > 0")
      .HS_RW(RobotSpec, drive, "robot model: 'omni' or 'differential_offset'")
      .HS_RW(RobotSpec, differential, "DifferentialDriveSpec (drive='differential_offset')")
      .def("__repr__", [](const RobotSpec& r) {
        return fields_repr(r, "RobotSpec", {"radius", "mass", "max_speed", "max_acceleration", "drive", "differential"});
      });
}

ChoiceValue<LocalizationModel> localizer_value(const LocalizationSettings& l) { return choice_value(l.model, detail::localizer_registry()); }
void set_localizer(LocalizationSettings& l, const ChoiceValue<LocalizationModel>& v) {
  l.model = choice_from<LocalizationModel>(v, detail::localizer_registry(), "localization.model");
}

void bind_sensor_and_control_settings(py::module_& m) {
  // Deliberately parallel (binding boilerplate, one field per line): every settings struct is bound
  // the same way -- keyword init from the struct's defaults, one HS_RW per field, a fields repr --
  // as PotentialParams in bind_potential.cpp and the settings in bind_optimizer.cpp.
  py::class_<LaserSettings>(m, "LaserSettings", R"doc(
The laser at each robot's centre (ROS LaserScan conventions). Defaults: the paper's 360 deg,
1000 beams (0.36 deg), 4.0 m, no noise.

Attributes: beams (>= 1); angle_min [rad]; angle_increment [rad] > 0; range_min [m] >= 0;
range_max [m] > range_min; noise_std [m] >= 0 (Gaussian); dropout_probability in [0, 1).
)doc")
      .def(py::init([](const py::kwargs& kw) { return from_kwargs<LaserSettings>(kw, "LaserSettings"); }))
      .HS_RW(LaserSettings, beams, "number of beams, >= 1")
      .HS_RW(LaserSettings, angle_min, "angle of beam 0, sensor frame [rad]")
      .HS_RW(LaserSettings, angle_increment, "[rad], > 0; (beams - 1) * angle_increment < 2 pi")
      .HS_RW(LaserSettings, range_min, "[m], >= 0; closer returns are -inf")
      .HS_RW(LaserSettings, range_max, "[m], > range_min; no return is +inf")
      .HS_RW(LaserSettings, noise_std, "Gaussian range noise [m], >= 0")
      .HS_RW(LaserSettings, dropout_probability, "chance of no return per beam, in [0, 1)")
      .def("__repr__", [](const LaserSettings& l) {
        return fields_repr(l, "LaserSettings",
                           {"beams", "angle_min", "angle_increment", "range_min", "range_max", "noise_std", "dropout_probability"});
      });

  bind_localization_enums(m);

  py::class_<LocalizationSettings>(m, "LocalizationSettings",
                                   "Odometry drift (random walk, std sigma*sqrt(distance); zero: exact) and map correction.")
      .def(py::init([](const py::kwargs& kw) { return from_kwargs<LocalizationSettings>(kw, "LocalizationSettings"); }))
      .HS_RW(LocalizationSettings, drift_xy, "sigma for x and y [m/sqrt(m)], >= 0")
      .HS_RW(LocalizationSettings, drift_theta, "sigma for theta [rad/sqrt(m)], >= 0")
      .def_property("model", &localizer_value, &set_localizer, "a LocalizationModel, or a plug-in's registered name (str)")
      .HS_RW(LocalizationSettings, correction_rate, "map registrations per second and robot [Hz], > 0, <= control_rate")
      .HS_RW(LocalizationSettings, correction_beam_stride, "registration scan uses every k-th beam, >= 1")
      .HS_RW(LocalizationSettings, correction_min_points, "fewer matched returns: odometry kept, >= 3")
      .HS_RW(LocalizationSettings, correction_max_distance, "correspondence gate to the prior map [m], > 0")
      .HS_RW(LocalizationSettings, correction_min_inlier_fraction, "matched/valid returns below this: map wrong here, in [0, 1]")
      .def("__repr__", [](const LocalizationSettings& l) {
        return fields_repr(l, "LocalizationSettings",
                           {"drift_xy", "drift_theta", "model", "correction_rate", "correction_beam_stride",
                            "correction_min_points", "correction_max_distance", "correction_min_inlier_fraction"});
      });

  py::class_<ControllerSettings>(m, "ControllerSettings", "Tracking, replanning and goal tolerances (docs/simulator.md).")
      .def(py::init([](const py::kwargs& kw) { return from_kwargs<ControllerSettings>(kw, "ControllerSettings"); }))
      .HS_RW(ControllerSettings, control_rate, "[Hz], > 0, <= simulation.physics_rate")
      .HS_RW(ControllerSettings, replan_rate, "scans + path corrections per second [Hz], <= control_rate")
      .HS_RW(ControllerSettings, cruise_speed, "reference speed at the faster robot [m/s], <= robot.max_speed")
      .HS_RW(ControllerSettings, kp, "position gain [1/s], > 0")
      .HS_RW(ControllerSettings, lookahead, "the reference waits while a robot lags more than this [m], > 0")
      .HS_RW(ControllerSettings, goal_tolerance, "[m], > 0")
      .HS_RW(ControllerSettings, goal_heading_tolerance, "[rad], > 0")
      .HS_RW(ControllerSettings, cull_margin, "extra reach when culling scan points [m], >= 0")
      .HS_RW(ControllerSettings, point_spacing, "thin scan points to one per cell of this size [m], >= 0 (0: all)")
      .HS_RW(ControllerSettings, warm_start, "replan from the last corrected path (True) or the preplanned one (False)")
      .HS_RW(ControllerSettings, formation, "FormationControl (default automatic)")
      .HS_RW(ControllerSettings, relative_heading_noise, "std of the supports' relative-heading reading [rad], >= 0")
      .HS_RW(ControllerSettings, compliance, "command += compliance * axial support force [m/(s N)], >= 0")
      .def("__repr__", [](const ControllerSettings& c) {
        return fields_repr(c, "ControllerSettings",
                           {"control_rate", "replan_rate", "cruise_speed", "kp", "lookahead", "goal_tolerance",
                            "goal_heading_tolerance", "cull_margin", "point_spacing", "warm_start", "formation",
                            "relative_heading_noise", "compliance"});
      });

  py::class_<SimulationSettings>(m, "SimulationSettings", "Physics rate, time limit, drop thresholds.")
      .def(py::init([](const py::kwargs& kw) { return from_kwargs<SimulationSettings>(kw, "SimulationSettings"); }))
      .HS_RW(SimulationSettings, physics_rate, "[Hz], >= controller.control_rate")
      .HS_RW(SimulationSettings, velocity_iterations, "Box2D solver iterations, >= 1")
      .HS_RW(SimulationSettings, position_iterations, ">= 1")
      .HS_RW(SimulationSettings, timeout, "simulated time limit [s], > 0")
      .HS_RW(SimulationSettings, max_formation_error, "drop threshold on | |r1 - r2| - C | [m], > 0")
      .HS_RW(SimulationSettings, max_joint_force, "drop threshold on a support's reaction force [N], > 0")
      .HS_RW(SimulationSettings, stop_on_collision, "bool: end the run at the first collision")
      .def("__repr__", [](const SimulationSettings& s) {
        return fields_repr(s, "SimulationSettings",
                           {"physics_rate", "velocity_iterations", "position_iterations", "timeout",
                            "max_formation_error", "max_joint_force", "stop_on_collision"});
      });
}

void bind_scene_class(py::module_& m) {
  py::class_<PreplannedPath>(m, "PreplannedPath", "The preplanned path of a scene (read-only).")
      .HS_RO(PreplannedPath, object_poses, "(N, 3) object centre and heading [m, rad]")
      .HS_RO(PreplannedPath, P, "(N, 2) robot 1's pathway points [m]")
      .HS_RO(PreplannedPath, Q, "(N, 2) robot 2's pathway points [m]")
      .HS_RO(PreplannedPath, theta, "(N,) headings [rad]");

  py::class_<Scene>(m, "Scene", R"doc(
A simulation scene. Every field is a keyword of the constructor and read/write.

Nested settings are returned by reference (``scene.object.length = 2.5`` works); list fields
of ObstacleSet are copies. ``method`` is an alias of ``optimizer.model``.

Attributes
----------
workspace : Workspace
obstacles : ObstacleSet
    The truth: what the robots hit and the laser sees.
prior_map : ObstacleSet
    What the planner believed.
object : ObjectSpec
robot : RobotSpec
start, goal : (3,) float64
    Object centre and heading (x [m], y [m], theta [rad]).
waypoints : (K, 2) float64
    Via-points of the object's centre [m]; empty: straight line start -> goal.
path_points : int
    N, points of the resampled preplanned path, >= 2 (paper: 30).
heading_rule : HeadingRule
potential : PotentialParams
    n, B, d_max, d_min, normalization (the object gives L, H, s1, s2).
optimizer : OptimizerSettings
    optimizer.model: hyperelliptic, compression_spring or none (track the preplanned path).
laser, localization, controller, simulation : settings
seed : int
    Seeds every random draw.
)doc")
      .def(py::init([](const py::kwargs& kw) {
        // "method" is a property too, so it is accepted as a keyword.
        return from_kwargs<Scene>(kw, "Scene");
      }))
      .HS_RW(Scene, workspace, "Workspace")
      .HS_RW(Scene, obstacles, "ObstacleSet: the true obstacles")
      .HS_RW(Scene, prior_map, "ObstacleSet: the prior map")
      .HS_RW(Scene, object, "ObjectSpec")
      .HS_RW(Scene, robot, "RobotSpec")
      .HS_POSE(Scene, start, "(3,) start pose of the object (x [m], y [m], theta [rad])")
      .HS_POSE(Scene, goal, "(3,) goal pose of the object")
      .def_property(
          "waypoints", [](const Scene& s) { return s.waypoints; },
          [](Scene& s, ArrayLike v) { s.waypoints = to_rows(v, "waypoints"); },
          "(K, 2) via-points of the object's centre [m]")
      .HS_RW(Scene, path_points, "N, >= 2")
      .HS_RW(Scene, heading_rule, "HeadingRule along the preplanned path")
      .HS_RW(Scene, potential, "PotentialParams")
      .HS_RW(Scene, optimizer, "OptimizerSettings (model chooses the method)")
      .def_property(
          "method", [](const Scene& s) { return choice_value(s.optimizer.model, detail::model_registry()); },
          [](Scene& s, const ChoiceValue<ObstacleModel>& v) {
            s.optimizer.model = choice_from<ObstacleModel>(v, detail::model_registry(), "model");
          },
          "alias of optimizer.model")
      .HS_RW(Scene, laser, "LaserSettings")
      .HS_RW(Scene, localization, "LocalizationSettings")
      .HS_RW(Scene, controller, "ControllerSettings")
      .HS_RW(Scene, simulation, "SimulationSettings")
      .HS_RW(Scene, seed, "int >= 0")
      .def("validate", &Scene::validate, "Raises ValueError naming the first bad field.")
      .def("preplanned_path", &Scene::preplanned_path, "The preplanned path (waypoints resampled to N points).")
      .def("__copy__", [](const Scene& s) { return Scene(s); })
      .def("__deepcopy__", [](const Scene& s, py::dict) { return Scene(s); }, py::arg("memo"))
      .def("__repr__", [](const Scene& s) {
        return fields_repr(s, "Scene", {"start", "goal", "method", "obstacles", "prior_map", "seed"});
      });
}

}  // namespace

void bind_scene(py::module_& m) {
  bind_workspace_and_obstacles(m);
  bind_object_and_robot(m);
  bind_sensor_and_control_settings(m);
  bind_scene_class(m);
}

namespace {

void bind_events_and_state(py::module_& m) {
  py::class_<SimulationEvent>(m, "SimulationEvent", "An event: time [s], kind, position (2,) [m], robot (-1: none), value.")
      .HS_RO(SimulationEvent, time, "[s]")
      .HS_RO(SimulationEvent, kind, "EventKind")
      .HS_RO(SimulationEvent, position, "(2,) witness point or object centre [m]")
      .HS_RO(SimulationEvent, robot, "0 or 1 for robot events, else -1")
      .HS_RO(SimulationEvent, value, "clearance [m], formation error [m] or force [N] that triggered it")
      .def("__repr__", [](const SimulationEvent& e) {
        return "SimulationEvent(time=" + std::to_string(e.time) + ", kind=" +
               py::repr(py::cast(e.kind)).cast<std::string>() + ", position=(" + std::to_string(e.position.x()) +
               ", " + std::to_string(e.position.y()) + "), robot=" + std::to_string(e.robot) +
               ", value=" + std::to_string(e.value) + ")";
      });

  py::class_<SimulationState>(m, "SimulationState", "Snapshot after a control step (poses (3,) as x [m], y [m], theta [rad]).")
      .HS_RO(SimulationState, time, "[s]")
      .HS_RO(SimulationState, step, "control steps done")
      .HS_RO(SimulationState, object_true, "(3,)")
      .HS_RO(SimulationState, object_believed, "(3,)")
      .HS_RO(SimulationState, object_reference, "(3,) the carrot")
      .HS_RO(SimulationState, robot1_true, "(3,)")
      .HS_RO(SimulationState, robot2_true, "(3,)")
      .HS_RO(SimulationState, robot1_believed, "(3,)")
      .HS_RO(SimulationState, robot2_believed, "(3,)")
      .HS_RO(SimulationState, clearance, "smallest exact object clearance in the period [m]")
      .HS_RO(SimulationState, robot_clearance, "[m]")
      .HS_RO(SimulationState, formation_error, "[m]")
      .HS_RO(SimulationState, joint_force, "[N]")
      .HS_RO(SimulationState, progress, "carrot position on the current path, in points")
      .HS_RO(SimulationState, replans, "")
      .HS_RO(SimulationState, finished, "")
      .HS_RO(SimulationState, reached_goal, "")
      .HS_RO(SimulationState, collided, "")
      .HS_RO(SimulationState, dropped, "")
      .HS_RO(SimulationState, localization_rejected, "robots whose map registration was rejected this period");

  py::class_<ReplanRecord>(m, "ReplanRecord", "One path correction.")
      .HS_RO(ReplanRecord, time, "[s]")
      .HS_RO(ReplanRecord, P, "(M, 2) robot 1's pathway points [m]")
      .HS_RO(ReplanRecord, Q, "(M, 2) robot 2's pathway points [m]")
      .HS_RO(ReplanRecord, theta, "(M,) headings [rad]")
      .HS_RO(ReplanRecord, obstacle_points, "scan points given to the optimiser")
      .HS_RO(ReplanRecord, active_points, "points with a push on the final path")
      .HS_RO(ReplanRecord, wall_time, "optimiser wall time [s]")
      .HS_RO(ReplanRecord, uncertified, "adaptive: nothing certified; followed slowly up to stop_parameter")
      .HS_RO(ReplanRecord, unclear_parameter, "path parameter [points] where the clearance vs the scan is first <= 0 (inf: nowhere)")
      .HS_RO(ReplanRecord, stop_parameter, "path parameter [points] the carrot stops at (inf: no stop)");
}

void bind_result(py::module_& m) {
  py::class_<SimulationResult> result(m, "SimulationResult", R"doc(
Result of a run. Time series have one row per control step (row 0: t = 0), float64:
t (T,) [s]; object_true, object_believed, object_reference, robot1_true, robot2_true,
robot1_believed, robot2_believed (T, 3) [m, m, rad]; clearance, robot_clearance (T,) [m]
(smallest exact clearance in each period); formation_error (T,) [m]; joint_force (T,) [N].
)doc");
  bind_localization_result(result);
  result
      .HS_RO(SimulationResult, t, "(T,) [s]")
      .HS_RO(SimulationResult, object_true, "(T, 3)")
      .HS_RO(SimulationResult, object_believed, "(T, 3)")
      .HS_RO(SimulationResult, object_reference, "(T, 3)")
      .HS_RO(SimulationResult, robot1_true, "(T, 3)")
      .HS_RO(SimulationResult, robot2_true, "(T, 3)")
      .HS_RO(SimulationResult, robot1_believed, "(T, 3)")
      .HS_RO(SimulationResult, robot2_believed, "(T, 3)")
      .HS_RO(SimulationResult, clearance, "(T,) [m]")
      .HS_RO(SimulationResult, robot_clearance, "(T,) [m]")
      .HS_RO(SimulationResult, formation_error, "(T,) [m]")
      .HS_RO(SimulationResult, joint_force, "(T,) [N]")
      .HS_RO(SimulationResult, preplanned, "PreplannedPath")
      .HS_RO(SimulationResult, replans_log, "list[ReplanRecord]")
      .HS_RO(SimulationResult, events, "list[SimulationEvent]")
      .def_property_readonly(
          "replan_paths",
          [](const SimulationResult& r) {
            py::list out;
            for (const ReplanRecord& rec : r.replans_log) out.append(py::cast(rec.P));
            return out;
          },
          "list of (M, 2) arrays: robot 1's pathway points in use after each replan [m]")
      .def_property_readonly(
          "replan_times",
          [](const SimulationResult& r) {
            VectorXd t(static_cast<Eigen::Index>(r.replans_log.size()));
            for (std::size_t i = 0; i < r.replans_log.size(); ++i) t[static_cast<Eigen::Index>(i)] = r.replans_log[i].time;
            return t;
          },
          "(R,) time of each replan [s]")
      .def_property_readonly("replan_wall_times", &SimulationResult::replan_wall_times, "(R,) optimiser wall time [s]")
      .HS_RO(SimulationResult, reached_goal, "the true object pose ended within the goal tolerances")
      .HS_RO(SimulationResult, collided, "any exact clearance <= 0 (object or robot)")
      .HS_RO(SimulationResult, object_collided, "")
      .HS_RO(SimulationResult, robot_collided, "")
      .HS_RO(SimulationResult, dropped, "")
      .HS_RO(SimulationResult, timed_out, "")
      .HS_RO(SimulationResult, stopped, "")
      .HS_RO(SimulationResult, time, "simulated duration [s]")
      .HS_RO(SimulationResult, path_length, "length travelled by the object's centre [m]")
      .HS_RO(SimulationResult, min_clearance, "[m]")
      .HS_RO(SimulationResult, min_robot_clearance, "[m]")
      .HS_RO(SimulationResult, max_formation_error, "[m]")
      .HS_RO(SimulationResult, max_joint_force, "[N]")
      .HS_RO(SimulationResult, goal_position_error, "[m]")
      .HS_RO(SimulationResult, goal_heading_error, "[rad]")
      .HS_RO(SimulationResult, preplanned_clearance_prior, "certified clearance of the preplanned path, prior map [m]")
      .HS_RO(SimulationResult, preplanned_clearance_true, "... against the truth [m]")
      .HS_RO(SimulationResult, replans, "")
      .HS_RO(SimulationResult, uncertified_replans, "adaptive: replans that certified nothing")
      .HS_RO(SimulationResult, uncertified_stops, "adaptive: uncertified_stop events")
      .HS_RO(SimulationResult, object_robot_contacts, "Box2D contacts object-robots (filtered: 0)")
      .HS_RO(SimulationResult, wall_time, "[s]")
      .HS_RO(SimulationResult, optimizer_wall_time, "[s]")
      .HS_RO(SimulationResult, real_time_factor, "simulated time / wall time")
      .def("hash", &SimulationResult::hash, "FNV-1a 64-bit over the time series, replans and events (wall times excluded).")
      .def("summary", [](const SimulationResult& r) {
        py::dict d;
        d["reached_goal"] = r.reached_goal;
        d["collided"] = r.collided;
        d["dropped"] = r.dropped;
        d["time"] = r.time;
        d["path_length"] = r.path_length;
        d["min_clearance"] = r.min_clearance;
        d["max_formation_error"] = r.max_formation_error;
        d["replans"] = r.replans;
        d["real_time_factor"] = r.real_time_factor;
        return d;
      }, "dict of the summary metrics");
}

// The run/simulate callback as a typed handle (common.hpp): called with the state after every
// control step; its return value is ignored unless it is False, which stops the run.
struct ObserverHint {
  static constexpr auto name = py::detail::const_name("collections.abc.Callable[[") +
                               py::detail::make_caster<SimulationState>::name + py::detail::const_name("], object] | None");
};
using Observer = Hinted<ObserverHint>;

void bind_simulator_class(py::module_& m) {
  const auto run = [](Simulator& sim, Observer callback) {
    if (callback.is_none()) return run_cancellable([&] { return sim.run(); });
    // The GIL is held only while the callback runs. Returning False stops the run.
    const SimulationObserver observer = [&callback, &sim](const SimulationState& st) {
      py::gil_scoped_acquire gil;
      const py::object r = callback(st);
      if (r.is(py::bool_(false))) sim.request_stop();
    };
    py::gil_scoped_release nogil;
    return sim.run(observer);
  };

  py::class_<Simulator>(m, "Simulator", R"doc(
The closed-loop simulator of one scene (validated: ValueError names the bad field).

step() advances one control period and returns False once finished; run(callback=None)
steps to the end, calling callback(state) after every control step (returning False stops).
Both release the GIL.
)doc")
      .def(py::init<const Scene&>(), py::arg("scene"))
      .def("step", &Simulator::step, py::call_guard<py::gil_scoped_release>(), "One control period; False once finished.")
      .def("run", run, py::arg("callback") = py::none(), "Runs to the end; returns SimulationResult.")
      .def("scan", &Simulator::scan, py::arg("robot"), "LaserScan of robot 0 or 1 now (does not change the run).")
      .def("state", &Simulator::state, "SimulationState after the last step")
      .def("request_stop", &Simulator::request_stop, "End the run at the next step (thread-safe).")
      .def_property_readonly("finished", &Simulator::finished)
      .def("result", &Simulator::result, "SimulationResult so far")
      .def_property_readonly("scene", [](const Simulator& s) { return s.scene(); }, "a copy of the scene")
      .def("set_formation_offset", &Simulator::set_formation_offset, py::arg("offset"),
           "Test hook: command the robots `offset` [m] further apart than C.");

  m.def(
      "simulate",
      [run](const Scene& scene, Observer callback) {
        Simulator sim(scene);
        return run(sim, std::move(callback));
      },
      py::arg("scene"), py::arg("callback") = py::none(), "Simulator(scene).run(callback).");
}

}  // namespace

void bind_run(py::module_& m) {
  bind_sensing_types(m);
  bind_events_and_state(m);
  bind_result(m);
  bind_simulator_class(m);
}

}  // namespace

void bind_simulator(py::module_& m) {
  bind_scene(m);
  bind_run(m);
}

}  // namespace hyperspring::bindings
