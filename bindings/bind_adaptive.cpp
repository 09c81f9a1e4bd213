// Bindings of the `adaptive` correction's settings and report and of the
// formation certificate (object rectangle and both robot discs).
#include "common.hpp"
#include "declared.hpp"
#include "method/method_fields.hpp"
#include "hyperspring/geometry/formation_certificate.hpp"
#include "hyperspring/method/adaptive_settings.hpp"

namespace hyperspring::bindings {

namespace {

void bind_adaptive_candidate(py::module_& m) {
  bind_declared<AdaptiveCandidate>(m, R"doc(
A tuned profile's coefficients for the ``adaptive`` correction to try after its lattice attempts
(docs/method.md, "Profiles as candidates"); scenario files fill them from
``method.adaptive.profiles``. Checked by ``validate`` (through OptimizerSettings): n >= 1,
B >= 0 [m], d_max > 0, d_min >= d_max, k > 0, iterations in [1, 100000].
)doc");
}

void bind_adaptive_settings(py::module_& m) {
  bind_declared<AdaptiveSettings>(m, R"doc(
Settings of the ``adaptive`` correction (docs/method.md, "The adaptive correction"); a plain
struct, every field settable by keyword or from a coefficient profile. Ranges are checked by
``validate`` (through OptimizerSettings): robot_radius, clearance_margin >= 0 [m];
check_tolerance, time_budget [s], B_min [m], intrusion_scale [m], clutter_d_min, shift_step [m],
rotate_step [rad] > 0; B_max >= B_min; max_attempts, iterations_max >= 1; check_every >= 0;
uncertified_speed_fraction in (0, 1]; uncertified_stop_distance >= 0 [m] (both read by the
closed loop only: docs/method.md, "When nothing certifies");
proximity_power in [0, 8]; bending_k in [0, 10]; lattice_offset, lattice_step [m],
lattice_turn_step [rad] > 0; lattice_turn in (0, pi/2]; at most 201 offsets, 61 headings
and 4000 lattice states.
)doc");
  py::class_<AdaptiveAttempt> attempt(m, "AdaptiveAttempt", "One attempt of an adaptive correction.");
  def_declared_fields(attempt, false);
  attempt
      .def("__repr__", [](const AdaptiveAttempt& a) {
        return fields_repr(a, "AdaptiveAttempt", {"kind", "B", "d_min", "iterations", "sweeps", "shift", "clearance", "certified"});
      });
}

}  // namespace

void bind_adaptive(py::module_& m) {
  bind_adaptive_candidate(m);
  bind_adaptive_settings(m);
  py::class_<FormationCertificateResult>(m, "FormationCertificateResult",
                                         "certify_formation's result: the object's certificate and both robot discs.")
      .def_readonly("object", &FormationCertificateResult::object, "certify_path of the rectangle")
      .def_readonly("robot_clearance", &FormationCertificateResult::robot_clearance,
                    "smallest disc clearance [m], capped at robot_cap")
      .def_readonly("clearance_lower_bound", &FormationCertificateResult::clearance_lower_bound,
                    "lower bound over the continuous motion, object and discs [m]")
      .def_readonly("collision_free", &FormationCertificateResult::collision_free, "object and discs clear")
      .def_readonly("robot_segment", &FormationCertificateResult::robot_segment, "segment of the worst disc pose")
      .def_readonly("robot", &FormationCertificateResult::robot, "worst robot: 1 or 2");
  m.def(
      "certify_formation",
      [](ArrayLike poses, double length, double width, double s1, double s2, double robot_radius,
         const Obstacles& obstacles, const CertificateSettings& settings, double robot_cap) {
        auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(poses);
        if (!a || a.ndim() != 2 || a.shape(1) != 3) throw py::value_error("poses must be an (N, 3) array of floats");
        const Eigen::Map<const PoseMatrix> view(a.data(), a.shape(0), 3);
        py::gil_scoped_release release;
        return certify_formation(view, length, width, s1, s2, robot_radius, obstacles, settings, robot_cap);
      },
      py::arg("poses"), py::arg("length"), py::arg("width"), py::arg("s1"), py::arg("s2"), py::arg("robot_radius"),
      py::arg("obstacles"), py::arg("settings") = CertificateSettings{}, py::arg("robot_cap") = 0.25,
      "Certify the object (length x width [m]) and the robot discs (radius [m] at local x = s1, s2 [m]) along "
      "poses (N, 3), motion between poses included. Raises ValueError on bad input.");
}

}  // namespace hyperspring::bindings
