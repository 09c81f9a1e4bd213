// Bindings for the simulator area: Scene and its settings (read/write fields,
// keyword construction), LaserScan, OdometryDrift, Simulator (step/run release
// the GIL; a Python callback re-acquires it only while it runs), SimulationResult
// (time series as NumPy arrays).
#include <string>

#include "bind_localization.hpp"
#include "common.hpp"
#include "declared.hpp"
#include "sim/result_fields.hpp"
#include "sim/scene_fields.hpp"
#include "cancellation.hpp"
#include "hyperspring/sim/laser_scan.hpp"
#include "hyperspring/sim/scene.hpp"
#include "hyperspring/sim/simulator.hpp"

namespace hyperspring::bindings {

namespace {

namespace {

void bind_workspace_and_obstacles(py::module_& m) {
  bind_declared<Workspace>(m, "Rectangular workspace [m]; with walls, four boxes just outside it are obstacles.");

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
  bind_declared<ObjectSpec>(m, "The carried L x H rectangle and its supports s1 < s2 on its x-axis [m].");
  bind_declared<DifferentialDriveSpec>(m, "drive='differential_offset': wheels on one axle, support e ahead of it.");
  bind_declared<RobotSpec>(m, "Both robots: omnidirectional discs or off-axle differential drives.");
}

void bind_sensor_and_control_settings(py::module_& m) {
  bind_declared<LaserSettings>(m, R"doc(
The laser at each robot's centre (ROS LaserScan conventions). Defaults: the paper's 360 deg,
1000 beams (0.36 deg), 4.0 m, no noise.
)doc");
  bind_localization_enums(m);
  bind_declared<LocalizationSettings>(
      m, "Odometry drift (random walk, std sigma*sqrt(distance); zero: exact) and map correction.");
  bind_declared<ControllerSettings>(m, "Tracking, replanning and goal tolerances (docs/simulator.md).");
  bind_declared<SimulationSettings>(m, "Physics rate, time limit, drop thresholds.");
}

void bind_scene_class(py::module_& m) {
  py::class_<PreplannedPath> preplanned(m, "PreplannedPath", "The preplanned path of a scene (read-only).");
  def_declared_fields(preplanned, false);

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
    optimizer.model: a registered obstacle model's name: hyperelliptic, compression_spring,
    none (track the preplanned path), adaptive or a plug-in's.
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
          "method", [](const Scene& s) { return s.optimizer.model; },
          [](Scene& s, ModelChoice model) { s.optimizer.model = std::move(model); }, "alias of optimizer.model")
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
  py::class_<SimulationEvent> event(m, "SimulationEvent", "An event: time [s], kind, position (2,) [m], robot (-1: none), value.");
  def_declared_fields(event, false);
  event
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

  py::class_<ReplanRecord> replan(m, "ReplanRecord", "One path correction.");
  def_declared_fields(replan, false);
  py::class_<SafetyRecord> safety(m, "SafetyRecord", "A fault that began or ended, or a reaction of the safety monitor.");
  def_declared_fields(safety, false);
  safety.def("__repr__", [](const SafetyRecord& r) {
    return "SafetyRecord(" + r.what + " at " + std::to_string(r.time) + " s: " + r.detail + ")";
  });
}

void bind_result(py::module_& m) {
  py::class_<SimulationResult> result(m, "SimulationResult", R"doc(
Result of a run. Time series have one row per control step (row 0: t = 0), float64:
t (T,) [s]; object_true, object_believed, object_reference, robot1_true, robot2_true,
robot1_believed, robot2_believed (T, 3) [m, m, rad]; clearance, robot_clearance (T,) [m]
(smallest exact clearance in each period); formation_error (T,) [m]; joint_force (T,) [N].
)doc");
  def_declared_fields(result, false);
  result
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
// control step; None (no return value) continues, any other false value (False, numpy.False_,
// 0) stops the run.
struct ObserverHint {
  static constexpr auto name = py::detail::const_name("collections.abc.Callable[[") +
                               py::detail::make_caster<SimulationState>::name + py::detail::const_name("], object] | None");
};
using Observer = Hinted<ObserverHint>;

void bind_simulator_class(py::module_& m) {
  const auto run = [](Simulator& sim, Observer callback) {
    if (callback.is_none()) return run_cancellable([&] { return sim.run(); });
    // The GIL is held only while the callback runs. Returning a false value other than None stops the run.
    const SimulationObserver observer = [&callback, &sim](const SimulationState& st) {
      py::gil_scoped_acquire gil;
      const py::object r = callback(st);
      if (!r.is_none() && !py::bool_(r)) sim.request_stop();
    };
    py::gil_scoped_release nogil;
    return sim.run(observer);
  };

  py::class_<Simulator>(m, "Simulator", R"doc(
The closed-loop simulator of one scene (validated: ValueError names the bad field).

step() advances one control period and returns False once finished; run(callback=None)
steps to the end, calling callback(state) after every control step (returning a false value other than None, e.g. False,
numpy.False_ or 0, stops).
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
      .def(
          "command_supports",
          [](Simulator& s, ArrayLike v1, ArrayLike v2) { s.command_supports(to_xy(v1, "v1"), to_xy(v2, "v2")); },
          py::arg("v1"), py::arg("v2"),
          "External control: no replanner or tracker from now on; supports driven at v1, v2 (2,) [m/s], world frame.")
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
