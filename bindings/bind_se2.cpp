// Bindings for the SE(2) planner of the carried system (OMPL) and the feasibility oracle.
#include "common.hpp"
#include "declared.hpp"
#include "hyperspring/sim/feasibility.hpp"
#include "planning/se2_fields.hpp"
#include "hyperspring/planning/se2_planner.hpp"

// The settings classes come from their field declarations (planning/se2_fields.hpp).
namespace hyperspring::bindings {

namespace {

void bind_se2_types(py::module_& m) {
  bind_declared<Se2System>(m, "The carried system: L x H rectangle and two robot discs at s1 < s2.");

  bind_declared<Se2PlannerSettings>(m, R"doc(
Settings of plan_se2 (keyword arguments set the fields).

planner: 'rrt_connect' (first solution) or 'rrt_star' (spends every iteration, keeps the shortest);
margin [m] >= 0: clearance of every pose (motions: margin - motion_tolerance/2);
motion_tolerance [m] > 0; iterations >= 1: the deterministic budget (OMPL termination-condition
evaluations); time_limit [s] >= 0: optional wall-clock cap (0: none; makes results machine-dependent);
range [m] >= 0 (0: OMPL's default); goal_tolerance [m] > 0; seed; simplify; points >= 2;
lower, upper: (2,) bounds of the object's centre [m].
)doc");

  py::class_<Se2PlanResult>(m, "Se2PlanResult", "Outcome of plan_se2 (read-only).")
      .HS_RO(Se2PlanResult, solved, "an exact solution was found")
      .HS_RO(Se2PlanResult, termination, "'solved', 'iterations' or 'time'")
      .HS_RO(Se2PlanResult, object_poses, "(points, 3) poses, continuous theta; empty unless solved")
      .HS_RO(Se2PlanResult, P, "(points, 2) robot 1's points [m]")
      .HS_RO(Se2PlanResult, Q, "(points, 2) robot 2's points [m]")
      .HS_RO(Se2PlanResult, raw_path, "(K, 3) the simplified planner path")
      .HS_RO(Se2PlanResult, iterations, "iterations used")
      .HS_RO(Se2PlanResult, states_checked, "clearance evaluations")
      .HS_RO(Se2PlanResult, planning_time, "wall time [s]")
      .HS_RO(Se2PlanResult, length, "length in |dc| + R|dtheta| [m]")
      .HS_RO(Se2PlanResult, min_clearance, "smallest clearance at the checked poses of the output's motions [m]")
      .def("__repr__", [](const Se2PlanResult& r) {
        return fields_repr(r, "Se2PlanResult", {"solved", "termination", "iterations", "planning_time", "length",
                                                "min_clearance"});
      });

}

void bind_se2_functions(py::module_& m) {
  // Scene.path_poses (registered by bind_simulator): the preplanned poses as given.
  auto scene = py::reinterpret_borrow<py::class_<Scene>>(m.attr("Scene"));
  scene.def_property(
      "path_poses", [](const Scene& s) { return s.path_poses; },
      [](Scene& s, ArrayLike v) {
        CArray a = to_array(v, "path_poses");
        if (a.size() == 0) {
          s.path_poses = PoseMatrix(0, 3);
          return;
        }
        if (a.ndim() != 2 || a.shape(1) != 3)
          throw py::value_error("path_poses must have shape (N, 3), got " + shape_string(a));
        s.path_poses = Eigen::Map<const PoseMatrix>(a.data(), a.shape(0), 3);
      },
      "(N, 3) preplanned object poses as given (e.g. plan_se2's); empty: waypoints + heading_rule.");

  m.def("se2_planner_available", &se2_planner_available, "True when hyperspring was built with OMPL.");
  m.def(
      "plan_se2",
      [](const Obstacles& obstacles, ArrayLike start, ArrayLike goal, const Se2System& system,
         const Se2PlannerSettings& settings) {
        const Pose2 s = to_pose(start, "start"), g = to_pose(goal, "goal");
        py::gil_scoped_release release;
        return plan_se2(obstacles, system, s, g, settings);
      },
      py::arg("obstacles"), py::arg("start"), py::arg("goal"), py::arg("system") = Se2System{},
      py::arg("settings") = Se2PlannerSettings{}, R"doc(
Plans the carried system (rectangle + both robot discs) in SE(2) with OMPL from start to goal
(object poses (x, y, theta)) among `obstacles` (polygons and circles). Deterministic for given
inputs and settings.seed. ValueError naming the field for bad input or a start/goal within the
margin; RuntimeError when built without OMPL.
)doc");
  m.def(
      "se2_system_clearance",
      [](const Obstacles& obstacles, ArrayLike pose, const Se2System& system) {
        return se2_system_clearance(obstacles, system, to_pose(pose, "pose"));
      },
      py::arg("obstacles"), py::arg("pose"), py::arg("system") = Se2System{},
      "Exact clearance [m] of the rectangle and both discs at pose (the smallest).");
  m.def(
      "se2_path_clearance",
      [](const Obstacles& obstacles, ArrayLike poses, const Se2System& system, double tolerance) {
        CArray a = to_array(poses, "poses");
        if (a.ndim() != 2 || a.shape(1) != 3) throw py::value_error("poses must have shape (N, 3), got " + shape_string(a));
        const PoseMatrix p = Eigen::Map<const PoseMatrix>(a.data(), a.shape(0), 3);
        py::gil_scoped_release release;
        return se2_path_clearance(obstacles, system, p, tolerance);
      },
      py::arg("obstacles"), py::arg("poses"), py::arg("system") = Se2System{}, py::arg("tolerance") = 0.002,
      "Smallest system clearance [m] over poses (N, 3), sampled so no point moves more than tolerance.");

}

void bind_feasibility(py::module_& m) {
  py::class_<FeasibilityResult>(m, "FeasibilityResult", "Outcome of feasibility_witness (read-only).")
      .HS_RO(FeasibilityResult, found, "a certified witness exists")
      .HS_RO(FeasibilityResult, status, "'certified', 'none found within budget', 'start blocked', 'goal blocked', 'not certified'")
      .HS_RO(FeasibilityResult, object_poses, "(N, 3) the witness; empty unless found")
      .HS_RO(FeasibilityResult, certificate, "CertificateResult of the witness on the truth")
      .HS_RO(FeasibilityResult, system_clearance, "smallest rectangle/disc clearance, sampled at 2 mm [m]")
      .HS_RO(FeasibilityResult, plan, "Se2PlanResult")
      .def("__repr__", [](const FeasibilityResult& r) {
        return fields_repr(r, "FeasibilityResult", {"found", "status", "system_clearance"});
      });
  m.def("feasibility_settings", &feasibility_settings, "The oracle's default Se2PlannerSettings.");
  m.def("se2_system_for", &se2_system_for, py::arg("scene"), "The Se2System of a Scene.");
  m.def("se2_settings_for", &se2_settings_for, py::arg("scene"), py::arg("base") = Se2PlannerSettings{},
        "base with bounds = the scene's workspace and points = scene.path_points.");
  m.def(
      "feasibility_witness",
      [](const Scene& scene, const Se2PlannerSettings& settings) {
        py::gil_scoped_release release;
        return feasibility_witness(scene, settings);
      },
      py::arg("scene"), py::arg("settings") = feasibility_settings(), R"doc(
The feasibility oracle: plan_se2 on the scene's TRUE obstacles (bounds = workspace, points =
scene.path_points) and certify_path of the result. found/status 'certified', or 'none found
within budget' (not a proof of infeasibility).
)doc");
}

}  // namespace

void bind_se2(py::module_& m) {
  bind_se2_types(m);
  bind_se2_functions(m);
  bind_feasibility(m);
}

}  // namespace hyperspring::bindings
