// Bindings for HyperellipticPotential, NetRepulsion and Normalization.
#include "common.hpp"
#include "declared.hpp"
#include "method/method_fields.hpp"
#include "hyperspring/method/hyperelliptic_potential.hpp"

#include <optional>

namespace hyperspring::bindings {

namespace {

template <class F>
auto maybe_release(Eigen::Index rows, F&& f) {
  if (rows >= kReleaseGilRows) {
    py::gil_scoped_release release;
    return f();
  }
  return f();
}

void bind_potential_init_and_eqs_1_3(py::class_<HyperellipticPotential>& cls) {
  cls
      .def(py::init([](double length, double width, double n, double B, double d_max, double d_min,
                       std::optional<double> robot_distance, std::optional<double> s1, std::optional<double> s2,
                       Normalization normalization) {
             PotentialParams p;
             p.length = length;
             p.width = width;
             p.n = n;
             p.B = B;
             p.d_max = d_max;
             p.d_min = d_min;
             p.robot_distance = robot_distance;
             p.s1 = s1;
             p.s2 = s2;
             p.normalization = normalization;
             return HyperellipticPotential(p);
           }),
           py::arg("length"), py::arg("width"), py::kw_only(), py::arg("n") = 10.0, py::arg("B") = 0.020,
           py::arg("d_max") = 1.0, py::arg("d_min") = 1.25, py::arg("robot_distance") = py::none(),
           py::arg("s1") = py::none(), py::arg("s2") = py::none(), py::arg("normalization") = Normalization::active)
      .def(
          "value",
          [](const HyperellipticPotential& self, ArrayLike points_local) {
            auto a = to_points(points_local, "points_local");
            auto v = points_view(a);
            require_finite_points("points_local", v);
            VectorXd out(v.rows());
            for (Eigen::Index i = 0; i < v.rows(); ++i) out[i] = self.value(v.row(i).transpose());
            return out;
          },
          py::arg("points_local"),
          "F = (x/a)^2n + (y/b)^2n (Eq. 1) for (N, 2) object-local points [m]; (N,). Overflows for far points.")
      .def(
          "gradient",
          [](const HyperellipticPotential& self, ArrayLike points_local) {
            auto a = to_points(points_local, "points_local");
            auto v = points_view(a);
            require_finite_points("points_local", v);
            RowMatrixX2d out(v.rows(), 2);
            for (Eigen::Index i = 0; i < v.rows(); ++i) out.row(i) = self.gradient(v.row(i).transpose()).transpose();
            return out;
          },
          py::arg("points_local"), "Analytic gradient of F for (N, 2) object-local points; (N, 2) [1/m].")
      .def(
          "distance",
          [](const HyperellipticPotential& self, ArrayLike points_local) {
            auto a = to_points(points_local, "points_local");
            auto v = points_view(a);
            return maybe_release(v.rows(), [&] { return self.distance(PointsRef(v)); });
          },
          py::arg("points_local"),
          "Pseudo-distance d = F^(1/2n) - 1 (Eq. 3) of (N, 2) object-local points [m]; (N,), non-dimensional.");
}

void bind_potential_eqs_4_5(py::class_<HyperellipticPotential>& cls) {
  cls
      .def(
          "magnitude",
          [](const HyperellipticPotential& self, ArrayLike d) {
            auto a = to_vector(d, "d");
            auto v = vector_view(a);
            return maybe_release(v.rows(), [&] { return self.magnitude(v); });
          },
          py::arg("d"), "Push magnitude |F| (Eq. 4) for (N,) pseudo-distances; (N,) [m].")
      .def(
          "unit_gradient",
          [](const HyperellipticPotential& self, ArrayLike points_local) {
            auto a = to_points(points_local, "points_local");
            auto v = points_view(a);
            return maybe_release(v.rows(), [&] { return self.unit_gradient(PointsRef(v)); });
          },
          py::arg("points_local"),
          "Unit outward normal grad F/|grad F| at (N, 2) object-local points; (N, 2). (0, 1) at the exact centre.")
      // Deliberately parallel to "net_repulsion" below: one lambda per bound method (convert the
      // points and pose, release the GIL, call), as every array method in the bindings is bound.
      .def(
          "repulsion",
          [](const HyperellipticPotential& self, ArrayLike points_world, ArrayLike pose) {
            auto a = to_points(points_world, "points_world");
            auto v = points_view(a);
            const Pose2 p = to_pose(pose, "pose");
            return maybe_release(v.rows(), [&] { return self.repulsion(PointsRef(v), p); });
          },
          py::arg("points_world"), py::arg("pose"),
          "Per-point push on the object (Eq. 5), world frame; (N, 2) [m]. pose = (x, y, theta) of the object's centre.")
      .def(
          "net_repulsion",
          [](const HyperellipticPotential& self, ArrayLike points_world, ArrayLike pose) {
            auto a = to_points(points_world, "points_world");
            auto v = points_view(a);
            const Pose2 p = to_pose(pose, "pose");
            return maybe_release(v.rows(), [&] { return self.net_repulsion(PointsRef(v), p); });
          },
          py::arg("points_world"), py::arg("pose"),
          "Normalised net push, torque and lever-rule split of (N, 2) world points on the object at pose.")
      .def("lever_share_robot2", &HyperellipticPotential::lever_share_robot2, py::arg("x_local"),
           "Robot 2's lever-rule share w = (clamp(x, -L/2, L/2) - s1)/C of a push at local x; robot 1's is 1 - w.")
      .def_property_readonly("length", &HyperellipticPotential::length, "L [m]")
      .def_property_readonly("width", &HyperellipticPotential::width, "H [m]")
      .def_property_readonly("n", &HyperellipticPotential::n, "shape exponent")
      .def_property_readonly("B", &HyperellipticPotential::B, "push coefficient [m]")
      .def_property_readonly("d_max", &HyperellipticPotential::d_max, "saturation bound of d")
      .def_property_readonly("d_min", &HyperellipticPotential::d_min, "cut-off of d")
      .def_property_readonly("s1", &HyperellipticPotential::s1, "robot 1's support on the x-axis [m]")
      .def_property_readonly("s2", &HyperellipticPotential::s2, "robot 2's support on the x-axis [m]")
      .def_property_readonly("robot_distance", &HyperellipticPotential::robot_distance, "C = s2 - s1 [m]")
      .def_property_readonly("normalization", &HyperellipticPotential::normalization, "normalisation mode")
      .def_property_readonly("a", &HyperellipticPotential::a, "semi-axis along x, (L/2) 2^(1/2n) [m] (Eq. 2)")
      .def_property_readonly("b", &HyperellipticPotential::b, "semi-axis along y, (H/2) 2^(1/2n) [m] (Eq. 2)");
}

void bind_potential_properties(py::class_<HyperellipticPotential>& cls) {
  cls
      .def("__repr__", [](const HyperellipticPotential& s) {
        return "HyperellipticPotential(length=" + std::to_string(s.length()) + ", width=" + std::to_string(s.width()) +
               ", n=" + std::to_string(s.n()) + ", B=" + std::to_string(s.B()) + ", d_max=" +
               std::to_string(s.d_max()) + ", d_min=" + std::to_string(s.d_min()) + ", s1=" + std::to_string(s.s1()) +
               ", s2=" + std::to_string(s.s2()) + ")";
      });
}

}  // namespace

void bind_potential(py::module_& m) {
  bind_enum<Normalization>(m);

  py::class_<NetRepulsion>(m, "NetRepulsion", "Normalised net push of a set of obstacle points on the object.")
      .def_readonly("force", &NetRepulsion::force, "(2,) normalised total push, world frame [m]")
      .def_readonly("torque", &NetRepulsion::torque, "moment about the centre [m^2], counter-clockwise positive")
      .def_readonly("support_forces", &NetRepulsion::support_forces,
                    "(2, 2) lever-rule shares, world frame [m]: row 0 robot 1, row 1 robot 2")
      .def_readonly("active", &NetRepulsion::active, "number of points with d <= d_min")
      .def_readonly("min_distance", &NetRepulsion::min_distance, "smallest pseudo-distance d (+inf for no points)")
      .def("__repr__", [](const NetRepulsion& r) {
        return "NetRepulsion(force=(" + std::to_string(r.force.x()) + ", " + std::to_string(r.force.y()) +
               "), torque=" + std::to_string(r.torque) + ", active=" + std::to_string(r.active) +
               ", min_distance=" + std::to_string(r.min_distance) + ")";
      });

  py::class_<PotentialParams> params(m, "PotentialParams", R"doc(
Parameters of the hyperelliptic potential (Eqs. 1-5); keywords set fields. Defaults are the paper's.

Attributes: length, width [m] > 0; n >= 1; B [m] >= 0; 0 < d_max <= d_min; s1, s2, robot_distance
(optional, [m]); normalization (Normalization). In a Scene, length, width, s1, s2 and
robot_distance are taken from Scene.object.
)doc");
  params.def(py::init([](const py::kwargs& kw) { return from_kwargs<PotentialParams>(kw, "PotentialParams"); }))
      .def("__repr__", [](const PotentialParams& p) { return declared_repr(p); });
  def_declared_fields(params);

  py::class_<HyperellipticPotential> cls(m, "HyperellipticPotential", R"doc(
Hyperelliptic approximation of the carried L x H rectangle and its repulsion (Eqs. 1-5).

Parameters
----------
length, width : float
    L and H of the object [m], > 0.
n : float
    Shape exponent (Eq. 1), >= 1. Paper: 10.
B : float
    Push coefficient (Eq. 4) [m], >= 0. Paper: 0.020 m (20 mm).
d_max, d_min : float
    Saturation bound and cut-off of the pseudo-distance (Eq. 4), 0 < d_max <= d_min. Paper: 1, 1.25.
robot_distance : float, optional
    C [m]; supports at -C/2 and +C/2 unless s1, s2 are given. Default: L/2.
s1, s2 : float, optional
    Support positions of robots 1 and 2 on the object's x-axis [m], s1 < s2, within [-L/2, L/2].
normalization : Normalization
    How net_repulsion normalises the summed push. Default Normalization.active.
)doc");
  bind_potential_init_and_eqs_1_3(cls);
  bind_potential_eqs_4_5(cls);
  bind_potential_properties(cls);
}

}  // namespace hyperspring::bindings
