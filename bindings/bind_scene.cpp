// Bindings for what the scene model derives from a Scene or an ObstacleSet: the
// exact obstacle sets with walls, rasterisation for the planner, the polygon
// signed distance. Scene itself is registered by bind_simulator.
#include "common.hpp"
#include "declared.hpp"
#include "hyperspring/geometry/obstacles.hpp"
#include "hyperspring/planning/occupancy_grid.hpp"
#include "hyperspring/sim/scene.hpp"
#include "hyperspring/sim/simulator.hpp"
#include "sim/scene_fields.hpp"

namespace hyperspring::bindings {

void bind_scene_model(py::module_& m) {
  bind_declared<GlobalReplanSettings>(m, "Global SE(2) replanning on the sensed occupancy in the closed loop (docs/planner.md).");
  auto scene = py::reinterpret_borrow<py::class_<Scene>>(m.attr("Scene"));
  scene.def_readwrite("replanning", &Scene::replanning, "GlobalReplanSettings");
  scene.def("true_obstacles", &Scene::true_obstacles,
            "Exact geometry of the true obstacles: boxes, polygons, circles, merged grid cells and the walls.")
      .def("prior_obstacles", &Scene::prior_obstacles, "Exact geometry of the prior map, walls included.")
      .def("potential_params", &Scene::potential_params, "The potential with the object's L, H, s1, s2.");

  m.def("to_obstacles", &to_obstacles, py::arg("obstacle_set"),
        "Exact geometry of an ObstacleSet (boxes and merged grid cells as polygons), no walls.");
  m.def(
      "add_walls",
      [](const Workspace& w, Obstacles o) {
        add_walls(w, &o);
        return o;
      },
      py::arg("workspace"), py::arg("obstacles"),
      "A copy of `obstacles` with the workspace's four walls (when walls is on) appended as polygons.");
  m.def("boundary_points", &boundary_points, py::arg("obstacle_set"), py::arg("workspace"), py::arg("spacing") = 0.02,
        "(M, 2) points every `spacing` [m] on the set's boundaries (grids: occupied_boundary_points; "
        "walls' inner faces when workspace.walls). Laser stand-ins for the optimiser-only mode.");
  m.def("rasterize", py::overload_cast<const ObstacleSet&, const Workspace&, double>(&rasterize),
        py::arg("obstacle_set"), py::arg("workspace"), py::arg("resolution"),
        R"doc(The OccupancyGrid of an ObstacleSet for the global planner.

Its first grid with every other obstacle burnt in, or without a grid a free grid over the
workspace at `resolution` [m]. A cell is occupied when an obstacle comes within half a cell
diagonal of its centre; grid_unknown_is_occupied marks unknown cells occupied.)doc");
  m.def(
      "rasterize_obstacles",
      [](const Obstacles& shapes, const std::vector<OccupancyGrid>& maps, bool unknown_is_occupied, ArrayLike lower,
         ArrayLike upper, double resolution) {
        return rasterize(shapes, maps, unknown_is_occupied, to_xy(lower, "lower"), to_xy(upper, "upper"), resolution);
      },
      py::arg("shapes"), py::arg("maps"), py::arg("unknown_is_occupied"), py::arg("lower"), py::arg("upper"),
      py::arg("resolution"), "rasterize on exact shapes (polygons, circles) and grids (see occupancy_grid.hpp).");
  m.def(
      "polygon_signed_distance",
      [](const ConvexPolygon& polygon, ArrayLike points) {
        const CArray a = to_points(points, "points");
        const auto p = points_view(a);
        Eigen::VectorXd out(p.rows());
        for (Eigen::Index i = 0; i < p.rows(); ++i) out[i] = polygon_signed_distance(polygon, p.row(i).transpose());
        return out;
      },
      py::arg("polygon"), py::arg("points"),
      "(M,) signed distances [m] of (M, 2) points to a convex polygon: > 0 outside, < 0 inside.");
}

}  // namespace hyperspring::bindings
