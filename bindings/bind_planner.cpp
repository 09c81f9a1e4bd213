// Bindings for the planner area: OccupancyGrid and its operations, HeadingRule (unless another
// area registered it first), PlannerSettings, PlannerResult, plan_path and NoPathError.
// Cells cross the boundary as (rows, cols) int8 arrays, copied (so every value is validated).
#include <cstring>
#include <optional>
#include <string>

#include "declared.hpp"
#include "hyperspring/planning/global_planner.hpp"
#include "hyperspring/planning/occupancy_grid.hpp"
#include "planning/planner_fields.hpp"

namespace hyperspring::bindings {

namespace {

using Int64Array = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

Vector2d to_point(py::handle obj, const char* name) {
  CArray a = to_array(obj, name);
  if (a.size() != 2) throw py::value_error(std::string(name) + " must be (x, y), got shape " + shape_string(a));
  return Vector2d(a.data()[0], a.data()[1]);
}

// Validated int8 cells from an integer or boolean (rows, cols) array (True → 100).
std::vector<std::int8_t> to_cells(py::handle obj, int* rows, int* cols) {
  if (obj.is_none()) throw py::type_error("cells must be an integer array of shape (rows, cols), got None");
  py::array raw = py::array::ensure(obj);
  if (!raw) throw py::type_error("cells must be an integer array of shape (rows, cols), got " + type_name(obj));
  const char kind = raw.dtype().kind();
  if (kind != 'i' && kind != 'u' && kind != 'b')
    throw py::type_error("cells must have an integer or bool dtype (values 0, 100, -1), got dtype " +
                         py::str(raw.dtype()).cast<std::string>());
  if (raw.ndim() != 2) throw py::value_error("cells must have shape (rows, cols), got ndim " + std::to_string(raw.ndim()));
  *rows = int(raw.shape(0));
  *cols = int(raw.shape(1));
  // int8 cells (what the map loaders produce) are read in place; others through an int64 copy.
  const bool int8 = kind == 'i' && raw.dtype().itemsize() == 1;
  py::array_t<std::int8_t, py::array::c_style> a8;
  Int64Array a;
  if (int8) a8 = py::array_t<std::int8_t, py::array::c_style | py::array::forcecast>::ensure(raw);
  else a = Int64Array::ensure(raw);
  std::vector<std::int8_t> cells(std::size_t(raw.size()));
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::int64_t x = int8 ? std::int64_t(a8.data()[i]) : kind == 'b' ? (a.data()[i] ? 100 : 0) : a.data()[i];
    if (x != 0 && x != 100 && x != -1)
      throw py::value_error("cells must be 0 (free), 100 (occupied) or -1 (unknown), got " + std::to_string(x) +
                            " at (row, col) = (" + std::to_string(i / std::size_t(*cols)) + ", " +
                            std::to_string(i % std::size_t(*cols)) + ")");
    cells[i] = std::int8_t(x);
  }
  return cells;
}

py::array_t<std::int8_t> cells_array(const OccupancyGrid& g) {
  py::array_t<std::int8_t> out({py::ssize_t(g.rows), py::ssize_t(g.cols)});
  if (!g.cells.empty()) std::memcpy(out.mutable_data(), g.cells.data(), g.cells.size());
  return out;
}

OccupancyGrid make_grid(ArrayLike cells, double resolution, ArrayLike origin) {
  OccupancyGrid g;
  g.cells = to_cells(cells, &g.rows, &g.cols);
  g.resolution = resolution;
  g.origin = to_point(origin, "origin");
  g.validate();
  return g;
}

}  // namespace

namespace {

void bind_occupancy_grid(py::module_& m) {
  py::class_<OccupancyGrid>(m, "OccupancyGrid", R"doc(
Occupancy grid in the world frame (ROS OccupancyGrid semantics).

Cell (r, c) covers [x0 + c*res, x0 + (c+1)*res) x [y0 + r*res, y0 + (r+1)*res);
row 0 is the lowest y. Values: 0 free, 100 occupied, -1 unknown.

Parameters
----------
cells : (rows, cols) integer or bool array
    Cell values 0 / 100 / -1 (bool: True = occupied). Copied.
resolution : float
    Cell size [m], > 0.
origin : (2,) array-like
    World position of cell (0, 0)'s lower-left corner [m].
)doc")
      .def(py::init(&make_grid), py::arg("cells"), py::arg("resolution"), py::arg("origin"))
      .def_static("filled", &OccupancyGrid::filled, py::arg("rows"), py::arg("cols"), py::arg("resolution"),
                  py::arg("origin"), py::arg("value") = OccupancyGrid::kFree,
                  "A rows x cols grid of cell size resolution [m] with every cell set to value (0, 100 or -1).")
      .def_readonly_static("kFree", &OccupancyGrid::kFree)
      .def_readonly_static("kOccupied", &OccupancyGrid::kOccupied)
      .def_readonly_static("kUnknown", &OccupancyGrid::kUnknown)
      .def_readonly("rows", &OccupancyGrid::rows, "cells along y")
      .def_readonly("cols", &OccupancyGrid::cols, "cells along x")
      .def_property(
          "resolution", [](const OccupancyGrid& g) { return g.resolution; },
          [](OccupancyGrid& g, double r) {
            require_positive("resolution", r);
            g.resolution = r;
          },
          "cell size [m], > 0")
      .def_property(
          "origin", [](const OccupancyGrid& g) { return g.origin; },
          [](OccupancyGrid& g, ArrayLike o) {
            const Vector2d p = to_point(o, "origin");
            if (!p.allFinite()) throw py::value_error("origin must be finite");
            g.origin = p;
          },
          "(2,) world position of cell (0, 0)'s lower-left corner [m]")
      .def_property(
          "cells", &cells_array,
          [](OccupancyGrid& g, ArrayLike cells) {
            int rows = 0, cols = 0;
            std::vector<std::int8_t> v = to_cells(cells, &rows, &cols);
            if (rows != g.rows || cols != g.cols)
              throw py::value_error("cells must have shape (rows, cols) = (" + std::to_string(g.rows) + ", " +
                                    std::to_string(g.cols) + "), got (" + std::to_string(rows) + ", " +
                                    std::to_string(cols) + ")");
            g.cells = std::move(v);
          },
          "(rows, cols) int8 copy of the cells, row 0 at the lowest y; assign an array of the same shape to change them")
      .def("validate", &OccupancyGrid::validate, "Raises ValueError if the grid is inconsistent.")
      .def(
          "cell_of",
          [](const OccupancyGrid& g, ArrayLike point) {
            const Eigen::Vector2i c = g.cell_of(to_point(point, "point"));
            return py::make_tuple(c.x(), c.y());
          },
          py::arg("point"), "(row, col) of the cell containing a world point [m]; may be out of bounds.")
      .def("cell_center", &OccupancyGrid::cell_center, py::arg("row"), py::arg("col"),
           "(2,) world position of a cell's centre [m].")
      .def("in_bounds", &OccupancyGrid::in_bounds, py::arg("row"), py::arg("col"))
      .def("blocked", &OccupancyGrid::blocked, py::arg("row"), py::arg("col"), py::arg("unknown_is_occupied") = true,
           "True for occupied cells and cells outside the grid; unknown ones too when unknown_is_occupied.")
      .def("extent", &OccupancyGrid::extent, "(2,) width and height of the grid [m].")
      .def("__repr__", [](const OccupancyGrid& g) {
        return "OccupancyGrid(rows=" + std::to_string(g.rows) + ", cols=" + std::to_string(g.cols) +
               ", resolution=" + format_value(g.resolution) + ", origin=(" + format_value(g.origin.x()) + ", " +
               format_value(g.origin.y()) + "))";
      });
}

void bind_grid_functions(py::module_& m) {
  m.def("merge_occupied_boxes", &merge_occupied_boxes, py::arg("grid"), py::arg("unknown_is_occupied") = false,
        py::call_guard<py::gil_scoped_release>(),
        "Blocked cells merged greedily into disjoint boxes covering exactly them: (K, 4) float64 "
        "(x_min, y_min, x_max, y_max) [m].");
  m.def(
      "merge_occupied_cells",
      [](const OccupancyGrid& grid, bool unknown_is_occupied) {
        BoxMatrix boxes;
        {
          py::gil_scoped_release release;
          boxes = merge_occupied_boxes(grid, unknown_is_occupied);
        }
        py::array_t<double> out({py::ssize_t(boxes.rows()), py::ssize_t(4), py::ssize_t(2)});
        auto v = out.mutable_unchecked<3>();
        for (Eigen::Index i = 0; i < boxes.rows(); ++i) {
          const double xs[4] = {boxes(i, 0), boxes(i, 2), boxes(i, 2), boxes(i, 0)};
          const double ys[4] = {boxes(i, 1), boxes(i, 1), boxes(i, 3), boxes(i, 3)};
          for (int k = 0; k < 4; ++k) {
            v(i, k, 0) = xs[k];
            v(i, k, 1) = ys[k];
          }
        }
        return out;
      },
      py::arg("grid"), py::arg("unknown_is_occupied") = false,
      "merge_occupied_boxes as polygons: (K, 4, 2) float64 counter-clockwise box vertices [m], from (x_min, y_min).");
  m.def("occupied_boundary_points", &occupied_boundary_points, py::arg("grid"), py::arg("unknown_is_occupied") = false,
        py::call_guard<py::gil_scoped_release>(),
        "(M, 2) float64 centres [m] of blocked cells with a non-blocked 8-neighbour, row-major order.");
  m.def("inflate", &inflate, py::arg("grid"), py::arg("radius"), py::arg("unknown_is_occupied") = true,
        py::call_guard<py::gil_scoped_release>(),
        "The grid with every cell whose square comes strictly closer than radius [m] (>= 0) to a blocked "
        "cell marked occupied (Euclidean disc dilation).");
  m.def(
      "segment_free",
      [](const OccupancyGrid& grid, ArrayLike a, ArrayLike b, bool unknown_is_occupied) {
        return segment_free(grid, to_point(a, "a"), to_point(b, "b"), unknown_is_occupied);
      },
      py::arg("grid"), py::arg("a"), py::arg("b"), py::arg("unknown_is_occupied") = true,
      "True when every cell the segment a -> b [m] passes through (supercover) is in bounds and not blocked.");
}

void bind_planner_types(py::module_& m) {
  // HeadingRule is registered by bind_geometry (path_utils), which runs first.
  py::register_exception<NoPathError>(m, "NoPathError", PyExc_RuntimeError);

  // Checked setters, like OccupancyGrid.resolution above: a bad value is refused when set.
  bind_declared<PlannerSettings>(m, "Settings of plan_path; every field is a keyword.", true);

  // Deliberately parallel to CertificateResult (bind_geometry.cpp) and HyperellipticPotential's
  // read-only properties (bind_potential.cpp): result fields bound one per line.
  py::class_<PlannerResult>(m, "PlannerResult", "Output of plan_path (read-only; arrays are float64, metres).")
      .def_readonly("grid_path", &PlannerResult::grid_path,
                    "(M, 2) A* cell centres, first and last replaced by the exact start and goal [m]")
      .def_readonly("shortcut", &PlannerResult::shortcut, "(K, 2) after line-of-sight shortcutting [m]")
      .def_readonly("path", &PlannerResult::path, "(N, 2) points equally spaced by arc length, exact ends [m]")
      .def_readonly("headings", &PlannerResult::headings, "(N,) unwrapped headings [rad]")
      .def_readonly("length", &PlannerResult::length, "polyline length of path [m]")
      .def_readonly("expanded", &PlannerResult::expanded, "A* node expansions")
      .def_readonly("path_clear", &PlannerResult::path_clear,
                    "True when every point and chord of path crosses only free cells of the inflated grid")
      .def_readonly("inflated", &PlannerResult::inflated, "the grid the search ran on (map inflated by clearance)")
      .def("__repr__", [](const PlannerResult& r) {
        return "PlannerResult(points=" + std::to_string(r.path.rows()) + ", length=" + format_value(r.length) +
               ", expanded=" + std::to_string(r.expanded) + ", path_clear=" + (r.path_clear ? "True" : "False") + ")";
      });
}

void bind_plan_path(py::module_& m) {
  m.def(
      "plan_path",
      [](const OccupancyGrid& grid, ArrayLike start, ArrayLike goal, const PlannerSettings& settings,
         std::optional<double> start_heading, std::optional<double> goal_heading) {
        const Vector2d s = to_point(start, "start"), g = to_point(goal, "goal");
        py::gil_scoped_release release;
        return plan_path(grid, s, g, settings, start_heading, goal_heading);
      },
      py::arg("grid"), py::arg("start"), py::arg("goal"), py::arg("settings") = PlannerSettings{},
      py::arg("start_heading") = py::none(), py::arg("goal_heading") = py::none(), R"doc(
Plan a path for the object's centre from start to goal on the grid inflated by settings.clearance.

A* (8-connected without corner cutting and octile heuristic, or 4-connected), deterministic ties,
line-of-sight shortcut (supercover segment tests), resampled to settings.points points equally
spaced by arc length with the exact start and goal as ends, headings per settings.heading_rule.

Parameters
----------
grid : OccupancyGrid
start, goal : (2,) array-like
    World points [m], finite, distinct.
settings : PlannerSettings
start_heading, goal_heading : float, optional
    Headings [rad] that replace the first / last entries; interpolate needs both.

Returns
-------
PlannerResult

Raises
------
ValueError
    Bad input; start or goal outside the grid or blocked after inflation (named).
NoPathError
    Start and goal are not connected in the inflated grid.
)doc");
}

}  // namespace

void bind_planner(py::module_& m) {
  bind_occupancy_grid(m);
  bind_grid_functions(m);
  bind_planner_types(m);
  bind_plan_path(m);
}

}  // namespace hyperspring::bindings
