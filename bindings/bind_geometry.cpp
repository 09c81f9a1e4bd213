// Bindings for the geometry area: obstacles (ConvexPolygon, Circle, Obstacles,
// make_box), the collision certificate (exact clearances, certify_path) and the
// path helpers (arc_length, resample_polyline, unwrap_angles, path_headings).
// Array inputs go through common.hpp, so a wrong shape is a ValueError naming the
// argument; C++'s std::invalid_argument arrives as ValueError too.
#include <sstream>
#include <string>

#include "cancellation.hpp"
#include "declared.hpp"
#include "geometry/certificate_fields.hpp"
#include "geometry/path_fields.hpp"
#include "shape_hints.hpp"  // and common.hpp
#include "hyperspring/geometry/collision_certificate.hpp"
#include "hyperspring/geometry/obstacles.hpp"
#include "hyperspring/geometry/path_utils.hpp"

namespace hyperspring::bindings {

namespace {

/// An (N, 3) float64 array of poses (x, y, theta).
CArray to_poses(py::handle obj, const char* name) {
  CArray a = to_array(obj, name);
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(std::string(name) + " must have shape (N, 3) with rows (x, y, theta), got " + shape_string(a));
  return a;
}

Eigen::Map<const PoseMatrix> poses_view(const CArray& a) { return Eigen::Map<const PoseMatrix>(a.data(), a.shape(0), 3); }

/// A point (x, y) from any length-2 array-like.
Vector2d to_vec2(py::handle obj, const char* name) {
  CArray a = to_array(obj, name);
  if (a.size() != 2) throw py::value_error(std::string(name) + " must be (x, y), got shape " + shape_string(a));
  return Vector2d(a.data()[0], a.data()[1]);
}

/// A ConvexPolygon, or a (K, 2) array of its vertices; checked (convex, CCW, finite).
ConvexPolygon to_polygon(py::handle obj, const std::string& name) {
  if (py::isinstance<ConvexPolygon>(obj)) {
    ConvexPolygon p = obj.cast<ConvexPolygon>();
    validate_polygon(p, name);
    return p;
  }
  CArray a = to_points(obj, name.c_str());
  ConvexPolygon p{RowMatrixX2d(points_view(a))};
  validate_polygon(p, name);
  return p;
}

std::vector<ConvexPolygon> to_polygons(py::handle obj, const char* name) {
  std::vector<ConvexPolygon> out;
  if (obj.is_none()) return out;
  if (!py::isinstance<py::sequence>(obj) || py::isinstance<py::str>(obj) || py::isinstance<py::array>(obj))
    throw py::type_error(std::string(name) + " must be a sequence of ConvexPolygon or (K, 2) arrays, got " +
                         type_name(obj));
  py::sequence seq = py::reinterpret_borrow<py::sequence>(obj);
  for (std::size_t i = 0; i < seq.size(); ++i) out.push_back(to_polygon(seq[i], std::string(name) + "[" + std::to_string(i) + "]"));
  return out;
}

/// Throws ValueError unless the centre is finite and the radius > 0; `prefix` ("" or
/// "circles[2].") starts each message.
Circle checked_circle(const Vector2d& center, double radius, const std::string& prefix) {
  if (!center.allFinite())
    throw py::value_error(prefix + "center must be finite, got (" + format_value(center.x()) + ", " +
                          format_value(center.y()) + ")");
  if (!std::isfinite(radius) || !(radius > 0.0))
    throw py::value_error(prefix + "radius must be finite and > 0, got " + format_value(radius));
  return Circle{center, radius};
}

/// A Circle, or (x, y, radius).
Circle to_circle(py::handle obj, const std::string& name) {
  if (py::isinstance<Circle>(obj)) {
    const Circle c = obj.cast<Circle>();
    return checked_circle(c.center, c.radius, name + ".");
  }
  CArray a = to_array(obj, name.c_str());
  if (a.size() != 3) throw py::value_error(name + " must be a Circle or (x, y, radius), got shape " + shape_string(a));
  return checked_circle(Vector2d(a.data()[0], a.data()[1]), a.data()[2], name + ".");
}

std::vector<Circle> to_circles(py::handle obj, const char* name) {
  std::vector<Circle> out;
  if (obj.is_none()) return out;
  if (!py::isinstance<py::sequence>(obj) || py::isinstance<py::str>(obj) || py::isinstance<py::array>(obj))
    throw py::type_error(std::string(name) + " must be a sequence of Circle or (x, y, radius), got " + type_name(obj));
  py::sequence seq = py::reinterpret_borrow<py::sequence>(obj);
  for (std::size_t i = 0; i < seq.size(); ++i) out.push_back(to_circle(seq[i], std::string(name) + "[" + std::to_string(i) + "]"));
  return out;
}

RowMatrixX2d to_obstacle_points(py::handle obj, const char* name) {
  if (obj.is_none()) return RowMatrixX2d(0, 2);
  CArray a = to_points(obj, name);
  auto v = points_view(a);
  require_finite_points(name, v);
  return RowMatrixX2d(v);
}

std::string py_float(double v) { return py::repr(py::float_(v)).cast<std::string>(); }

CertificateResult run_certificate(py::handle poses, double length, double width, Obstacles obstacles,
                                  const CertificateSettings& settings) {
  CArray a = to_poses(poses, "poses");
  auto view = poses_view(a);
  // `obstacles` is our own copy and `a` keeps the pose data alive: safe without the GIL.
  return run_cancellable([&] { return certify_path(view, length, width, obstacles, settings); });
}

void bind_shapes(py::module_& m) {
  // ---- obstacles ------------------------------------------------------------------
  py::class_<ConvexPolygon>(m, "ConvexPolygon", R"doc(
A convex polygon obstacle, vertices counter-clockwise, world frame.

Parameters
----------
vertices : array_like, shape (K, 2), float64
    K >= 3 finite vertices [m], counter-clockwise, convex (collinear vertices allowed).
    Raises ValueError otherwise.
)doc")
      .def(py::init([](ArrayLike vertices) { return to_polygon(vertices, "vertices"); }), py::arg("vertices"))
      .def_property(
          "vertices", [](const ConvexPolygon& p) { return p.vertices; },
          [](ConvexPolygon& p, ArrayLike vertices) { p = to_polygon(vertices, "vertices"); },
          "(K, 2) float64 vertices [m], counter-clockwise (a copy; assign to change).")
      .def("__repr__", [](const ConvexPolygon& p) {
        return "ConvexPolygon(<" + std::to_string(p.vertices.rows()) + " vertices>)";
      });

  py::class_<Circle>(m, "Circle", R"doc(
A circular obstacle (a disc), world frame.

Parameters
----------
center : array_like, shape (2,)
    Centre (x, y) [m], finite.
radius : float
    Radius [m], > 0.
)doc")
      .def(py::init([](ArrayLike center, double radius) {
             return checked_circle(to_vec2(center, "center"), radius, "");
           }),
           py::arg("center"), py::arg("radius"))
      .def_property(
          "center", [](const Circle& c) { return c.center; },
          [](Circle& c, ArrayLike center) { c = checked_circle(to_vec2(center, "center"), c.radius, ""); },
          "(2,) centre [m].")
      .def_property(
          "radius", [](const Circle& c) { return c.radius; },
          [](Circle& c, double r) { c = checked_circle(c.center, r, ""); },
          "Radius [m], > 0.")
      .def("__repr__", [](const Circle& c) {
        return "Circle(center=(" + py_float(c.center.x()) + ", " + py_float(c.center.y()) + "), radius=" +
               py_float(c.radius) + ")";
      });
}

void bind_obstacles_and_make_box(py::module_& m) {
  py::class_<Obstacles>(m, "Obstacles", R"doc(
A set of obstacles of mixed kinds, world frame [m].

Parameters
----------
points : array_like, shape (M, 2), optional
    Obstacle points [m], finite (e.g. laser returns). None: no points.
polygons : sequence of ConvexPolygon or (K, 2) arrays, optional
    Convex counter-clockwise polygons.
circles : sequence of Circle or (x, y, radius), optional
    Discs.

Notes
-----
The properties return copies: assign a new value to change one.
)doc")
      .def(py::init([](OptionalArrayLike points, OptionalPolygons polygons, OptionalCircles circles) {
             Obstacles o;
             o.points = to_obstacle_points(points, "points");
             o.polygons = to_polygons(polygons, "polygons");
             o.circles = to_circles(circles, "circles");
             return o;
           }),
           py::arg("points") = py::none(), py::arg("polygons") = py::none(), py::arg("circles") = py::none())
      .def_property(
          "points", [](const Obstacles& o) { return o.points; },
          [](Obstacles& o, OptionalArrayLike v) { o.points = to_obstacle_points(v, "points"); },
          "(M, 2) float64 obstacle points [m] (a copy).")
      .def_property(
          "polygons", [](const Obstacles& o) { return o.polygons; },
          [](Obstacles& o, OptionalPolygons v) { o.polygons = to_polygons(v, "polygons"); },
          "list of ConvexPolygon (a copy).")
      .def_property(
          "circles", [](const Obstacles& o) { return o.circles; },
          [](Obstacles& o, OptionalCircles v) { o.circles = to_circles(v, "circles"); }, "list of Circle (a copy).")
      .def("__repr__", [](const Obstacles& o) {
        return "Obstacles(points=<" + std::to_string(o.points.rows()) + ">, polygons=<" +
               std::to_string(o.polygons.size()) + ">, circles=<" + std::to_string(o.circles.size()) + ">)";
      });

  m.def(
      "make_box",
      [](ArrayLike center, double size_x, double size_y, double theta) {
        return make_box(to_vec2(center, "center"), size_x, size_y, theta);
      },
      py::arg("center"), py::arg("size_x"), py::arg("size_y"), py::arg("theta") = 0.0, R"doc(
A box as a counter-clockwise ConvexPolygon.

Parameters
----------
center : array_like, shape (2,)
    Centre [m].
size_x, size_y : float
    Full side lengths along the box's own x and y [m], > 0.
theta : float
    Rotation about the centre [rad]. For 0 the vertices are exactly center +- size/2.
)doc");
}

void bind_certificate_types(py::module_& m) {
  // ---- certificate ---------------------------------------------------------------
  bind_declared<CertificateSettings>(m, R"doc(
Settings of certify_path.

Parameters
----------
corner_tolerance : float
    Largest motion of any point of the rectangle between two checked poses [m], > 0.
    Anywhere between checks the true clearance is >= min_clearance - corner_tolerance/2.
max_checks : int
    Upper bound on the poses to check, >= 1; a path needing more raises ValueError.
)doc");

  py::class_<CertificateResult>(m, "CertificateResult", "Outcome of certify_path (read-only).")
      .def_readonly("min_clearance", &CertificateResult::min_clearance,
                    "smallest signed clearance over every checked pose [m]; +inf without obstacles")
      .def_readonly("collision_free", &CertificateResult::collision_free, "PROVEN: clearance_lower_bound > 0")
      .def_readonly("sampled_collision_free", &CertificateResult::sampled_collision_free,
                    "every pose of the regular sampling is apart (the motion between them unchecked)")
      .def_readonly("clearance_lower_bound", &CertificateResult::clearance_lower_bound,
                    "rigorous lower bound on the clearance over the whole continuous motion [m]")
      .def_readonly("segment", &CertificateResult::segment,
                    "the worst pose lies between poses[segment] and poses[segment + 1] (0 for one pose)")
      .def_readonly("fraction", &CertificateResult::fraction, "... at this fraction of that motion, in [0, 1]")
      .def_readonly("worst_pose", &CertificateResult::worst_pose, "(3,) pose (x [m], y [m], theta [rad]) there")
      .def_readonly("witness_point", &CertificateResult::witness_point,
                    "(2,) obstacle point closest to (or deepest in) the object there [m]; NaN without obstacles")
      .def_readonly("checks", &CertificateResult::checks, "poses evaluated (given and interpolated)")
      .def("__repr__", [](const CertificateResult& r) {
        return "CertificateResult(min_clearance=" + py_float(r.min_clearance) +
               ", collision_free=" + (r.collision_free ? "True" : "False") + ", sampled_collision_free=" +
               (r.sampled_collision_free ? "True" : "False") +
               ", clearance_lower_bound=" + py_float(r.clearance_lower_bound) +
               ", segment=" + std::to_string(r.segment) + ", fraction=" + py_float(r.fraction) +
               ", worst_pose=(" + py_float(r.worst_pose.x()) + ", " + py_float(r.worst_pose.y()) + ", " +
               py_float(r.worst_pose.z()) + "), witness_point=(" + py_float(r.witness_point.x()) + ", " +
               py_float(r.witness_point.y()) + "), checks=" + std::to_string(r.checks) + ")";
      });
}

void bind_clearance_functions(py::module_& m) {  // Deliberately parallel: one m.def + docstring per shape.
  m.def(
      "rectangle_point_clearance",
      [](ArrayLike pose, double length, double width, ArrayLike point) {
        return rectangle_point_clearance(to_pose(pose, "pose"), length, width, to_vec2(point, "point"));
      },
      py::arg("pose"), py::arg("length"), py::arg("width"), py::arg("point"), R"doc(
Signed clearance between the rectangle and a point [m].

Parameters
----------
pose : array_like, shape (3,)
    Rectangle centre and heading (x [m], y [m], theta [rad]).
length, width : float
    L along the rectangle's local x and H [m], > 0.
point : array_like, shape (2,)
    Obstacle point [m].

Returns
-------
float
    Distance when outside, -(distance to the nearest edge) inside, 0 on the boundary [m].
)doc");
  m.def(
      "rectangle_polygon_clearance",
      [](ArrayLike pose, double length, double width, PolygonLike polygon) {
        return rectangle_polygon_clearance(to_pose(pose, "pose"), length, width, to_polygon(polygon, "polygon"));
      },
      py::arg("pose"), py::arg("length"), py::arg("width"), py::arg("polygon"), R"doc(
Signed clearance between the rectangle and a convex polygon [m].

Parameters
----------
pose : array_like, shape (3,)
    (x [m], y [m], theta [rad]).
length, width : float
    L and H [m], > 0.
polygon : ConvexPolygon or array_like, shape (K, 2)
    Convex counter-clockwise polygon [m].

Returns
-------
float
    Distance when apart, minus the separating-axis penetration depth when overlapping [m].
)doc");
  m.def(
      "rectangle_circle_clearance",
      [](ArrayLike pose, double length, double width, CircleLike circle) {
        return rectangle_circle_clearance(to_pose(pose, "pose"), length, width, to_circle(circle, "circle"));
      },
      py::arg("pose"), py::arg("length"), py::arg("width"), py::arg("circle"), R"doc(
Signed clearance between the rectangle and a circle [m]: the centre's point clearance minus the radius.

Parameters
----------
pose : array_like, shape (3,)
    (x [m], y [m], theta [rad]).
length, width : float
    L and H [m], > 0.
circle : Circle or array_like (x, y, radius)
    The disc [m].
)doc");
}

void bind_certify_path(py::module_& m) {
  static const char* certify_doc = R"doc(
Certifies a sequence of object poses against obstacles on exact geometry.

Checks every pose and the motion between consecutive ones (x, y and theta interpolated
linearly, theta NOT wrapped: poses are a continuous sequence), sub-sampled so no point
of the rectangle moves more than corner_tolerance between checks. Releases the GIL.

Parameters
----------
poses : array_like, shape (N, 3), float64
    N >= 1 object poses (x [m], y [m], theta [rad]) of the rectangle's centre.
length, width : float
    L along the object's local x and H [m], > 0.
obstacles : Obstacles
    (first form) the obstacles.
settings : CertificateSettings
    (first form) tolerance and check budget.
points : array_like, shape (M, 2), optional
    (keyword form) obstacle points [m].
polygons : sequence of ConvexPolygon or (K, 2) arrays, optional
    (keyword form) convex polygons.
circles : sequence of Circle or (x, y, radius), optional
    (keyword form) discs.
corner_tolerance : float
    (keyword form) [m], > 0.

Returns
-------
CertificateResult
    min_clearance [m] (+inf without obstacles); collision_free = clearance_lower_bound > 0
    (proven, motion included; sampled_collision_free: the regularly sampled poses only);
    clearance_lower_bound, where (segment, fraction, worst_pose, witness_point), checks.

Raises
------
ValueError
    Bad shapes, non-finite values, length/width/tolerance <= 0, invalid polygons or circles.
)doc";
  m.def(
      "certify_path",
      [](ArrayLike poses, double length, double width, const Obstacles& obstacles,
         const CertificateSettings& settings) { return run_certificate(poses, length, width, obstacles, settings); },
      py::arg("poses"), py::arg("length"), py::arg("width"), py::arg("obstacles"),
      py::arg("settings") = CertificateSettings{}, certify_doc);
  m.def(
      "certify_path",
      [](ArrayLike poses, double length, double width, OptionalArrayLike points, OptionalPolygons polygons,
         OptionalCircles circles, double corner_tolerance) {
        Obstacles o;
        o.points = to_obstacle_points(points, "points");
        o.polygons = to_polygons(polygons, "polygons");
        o.circles = to_circles(circles, "circles");
        CertificateSettings s;
        s.corner_tolerance = corner_tolerance;
        return run_certificate(poses, length, width, std::move(o), s);
      },
      py::arg("poses"), py::arg("length"), py::arg("width"), py::kw_only(), py::arg("points") = py::none(),
      py::arg("polygons") = py::none(), py::arg("circles") = py::none(),
      py::arg("corner_tolerance") = CertificateSettings{}.corner_tolerance, certify_doc);
}

void bind_path_lengths(py::module_& m) {
  // ---- path helpers --------------------------------------------------------------
  bind_enum<HeadingRule>(m);

  m.def(
      "arc_length",
      [](ArrayLike polyline) {
        auto a = to_points(polyline, "polyline");
        return arc_length(points_view(a));
      },
      py::arg("polyline"), R"doc(
Arc-length parameter of each vertex.

Parameters
----------
polyline : array_like, shape (N, 2), float64
    N >= 1 finite vertices [m].

Returns
-------
ndarray, shape (N,)
    Cumulative length from 0 [m].
)doc");
  m.def(
      "resample_polyline",
      [](ArrayLike polyline, Eigen::Index count) {
        auto a = to_points(polyline, "polyline");
        return resample_polyline(points_view(a), count);
      },
      py::arg("polyline"), py::arg("count"), R"doc(
Points equally spaced by arc length along a polyline.

Parameters
----------
polyline : array_like, shape (N, 2), float64
    N >= 2 finite vertices [m], total length > 0; repeated vertices are fine.
count : int
    Number of output points, >= 2.

Returns
-------
ndarray, shape (count, 2)
    Resampled points [m]; the first and last equal the polyline's ends bit for bit.
)doc");
}

void bind_path_headings(py::module_& m) {
  m.def(
      "unwrap_angles",
      [](ArrayLike angles) {
        auto a = to_vector(angles, "angles");
        return unwrap_angles(vector_view(a));
      },
      py::arg("angles"), R"doc(
Shifts angles by whole turns so consecutive entries differ by at most pi.

Parameters
----------
angles : array_like, shape (N,), float64
    Finite angles [rad].

Returns
-------
ndarray, shape (N,)
    Unwrapped angles [rad]; the first entry is unchanged.
)doc");
  m.def(
      "path_headings",
      [](ArrayLike path, HeadingRule rule, std::optional<double> start_heading, std::optional<double> goal_heading) {
        auto a = to_points(path, "path");
        return path_headings(points_view(a), rule, start_heading, goal_heading);
      },
      py::arg("path"), py::arg("rule") = HeadingRule::tangent, py::arg("start_heading") = py::none(),
      py::arg("goal_heading") = py::none(), R"doc(
Continuous headings along a path.

Parameters
----------
path : array_like, shape (N, 2), float64
    N >= 2 finite points [m], total length > 0.
rule : HeadingRule
    tangent (default): atan2 of central differences (one-sided at the ends);
    interpolate: start_heading to goal_heading linear in arc length (both required,
    used literally, so their difference sets the turn).
start_heading, goal_heading : float, optional
    [rad]. With tangent they replace the first (exactly) and last (up to whole turns)
    entries and the sequence is unwrapped around them.

Returns
-------
ndarray, shape (N,)
    Headings [rad]; consecutive entries differ by at most pi.
)doc");
}

}  // namespace

void bind_geometry(py::module_& m) {
  bind_shapes(m);
  bind_obstacles_and_make_box(m);
  bind_certificate_types(m);
  bind_clearance_functions(m);
  bind_certify_path(m);
  bind_path_lengths(m);
  bind_path_headings(m);
}

}  // namespace hyperspring::bindings
