// Bindings of the `adaptive` correction's settings and report and of the
// formation certificate (object rectangle and both robot discs).
#include "common.hpp"
#include "hyperspring/geometry/formation_certificate.hpp"
#include "hyperspring/method/adaptive_settings.hpp"

namespace hyperspring::bindings {

namespace {

void bind_adaptive_candidate(py::module_& m) {
  py::class_<AdaptiveCandidate>(m, "AdaptiveCandidate", R"doc(
A tuned profile's coefficients for the ``adaptive`` correction to try after its lattice attempts
(docs/method.md, "Profiles as candidates"); scenario files fill them from
``method.adaptive.profiles``. Checked by ``validate`` (through OptimizerSettings): n >= 1,
B >= 0 [m], d_max > 0, d_min >= d_max, k > 0, iterations in [1, 100000].
)doc")
      .def(py::init([](const py::kwargs& kw) { return from_kwargs<AdaptiveCandidate>(kw, "AdaptiveCandidate"); }))
      .HS_RW(AdaptiveCandidate, name, "the profile's name (the attempt's profile)")
      .HS_RW(AdaptiveCandidate, n, "hyperellipse exponent")
      .HS_RW(AdaptiveCandidate, B, "push coefficient [m]")
      .HS_RW(AdaptiveCandidate, d_max, "saturation bound")
      .HS_RW(AdaptiveCandidate, d_min, "cut-off")
      .HS_RW(AdaptiveCandidate, k, "spring constant")
      .HS_RW(AdaptiveCandidate, iterations, "sweeps allowed")
      .def("__repr__", [](const AdaptiveCandidate& c) {
        return fields_repr(c, "AdaptiveCandidate", {"name", "n", "B", "d_max", "d_min", "k", "iterations"});
      });
}

void bind_adaptive_settings(py::module_& m) {
  py::class_<AdaptiveSettings>(m, "AdaptiveSettings", R"doc(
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
)doc")
      .def(py::init([](const py::kwargs& kw) { return from_kwargs<AdaptiveSettings>(kw, "AdaptiveSettings"); }))
      .HS_RW(AdaptiveSettings, robot_radius, "robot disc radius [m] (the Scene fills it from robots.radius)")
      .HS_RW(AdaptiveSettings, clearance_margin, "certified: clearance lower bound > this [m]")
      .HS_RW(AdaptiveSettings, check_tolerance, "self-check's corner tolerance [m]")
      .HS_RW(AdaptiveSettings, time_budget, "wall-clock budget of one correction [s]")
      .HS_RW(AdaptiveSettings, max_attempts, "attempts at most")
      .HS_RW(AdaptiveSettings, check_every,
             "self-check an attempt's path every this many sweeps, ending it when it certifies (0: at its end only)")
      .HS_RW(AdaptiveSettings, uncertified_speed_fraction,
             "closed loop, nothing certified: the carrot's cruise speed x this, in (0, 1]")
      .HS_RW(AdaptiveSettings, uncertified_stop_distance,
             "closed loop, nothing certified: stop this far before the first unclear pose [m] >= 0")
      .HS_RW(AdaptiveSettings, adapt_coefficients, "choose B, d_min, iterations from the scan (the rule)")
      .HS_RW(AdaptiveSettings, B_min, "B where the path clears [m]")
      .HS_RW(AdaptiveSettings, B_max, "B at full intrusion [m]")
      .HS_RW(AdaptiveSettings, intrusion_scale, "intrusion depth at which B reaches B_max [m]")
      .HS_RW(AdaptiveSettings, clutter_d_min, "cut-off d_min where returns are near on both sides")
      .HS_RW(AdaptiveSettings, iterations_max, "iteration budget at full intrusion")
      .HS_RW(AdaptiveSettings, proximity_weighting, "weight pushes by (1 + d)^-p instead of count-averaging")
      .HS_RW(AdaptiveSettings, proximity_power, "p of the proximity weights")
      .HS_RW(AdaptiveSettings, lateral_push, "keep only the push across the object's axis")
      .HS_RW(AdaptiveSettings, bending, "three-point (bending) springs on P and theta")
      .HS_RW(AdaptiveSettings, bending_k, "bending stiffness relative to k")
      .HS_RW(AdaptiveSettings, heading_exploration, "shifted start candidates and witness repairs")
      .HS_RW(AdaptiveSettings, shift_step, "lateral shift of the shifted candidates [m]")
      .HS_RW(AdaptiveSettings, rotate_step, "heading change of a repair [rad]")
      .HS_RW(AdaptiveSettings, lattice, "a start candidate from the offset x heading lattice (dynamic programming)")
      .HS_RW(AdaptiveSettings, lattice_offset, "largest lateral offset of a lattice station [m]")
      .HS_RW(AdaptiveSettings, lattice_step, "lattice offset resolution [m]")
      .HS_RW(AdaptiveSettings, lattice_turn, "largest heading change of a lattice station [rad]")
      .HS_RW(AdaptiveSettings, lattice_turn_step, "lattice heading resolution [rad]")
      .HS_RW(AdaptiveSettings, candidates,
             "tuned profiles' coefficients, tried in order after the lattice attempts (a list of AdaptiveCandidate; assign a list: reading gives a copy)")
      .def("__repr__", [](const AdaptiveSettings& s) {
        return fields_repr(s, "AdaptiveSettings",
                           {"robot_radius", "clearance_margin", "check_tolerance", "time_budget", "max_attempts", "check_every",
                            "uncertified_speed_fraction", "uncertified_stop_distance",
                            "adapt_coefficients", "B_min", "B_max", "intrusion_scale", "clutter_d_min",
                            "iterations_max", "proximity_weighting", "proximity_power", "lateral_push", "bending",
                            "bending_k", "heading_exploration", "shift_step", "rotate_step", "lattice",
                            "lattice_offset", "lattice_step", "lattice_turn", "lattice_turn_step"});
      });
  py::class_<AdaptiveAttempt>(m, "AdaptiveAttempt", "One attempt of an adaptive correction.")
      .def_readonly("kind", &AdaptiveAttempt::kind, "unchanged, rule, escalated, lattice, lattice_springs, repair or shifted")
      .def_readonly("B", &AdaptiveAttempt::B, "push coefficient used [m]")
      .def_readonly("d_min", &AdaptiveAttempt::d_min, "cut-off used")
      .def_readonly("k", &AdaptiveAttempt::k, "spring constant used")
      .def_readonly("iterations", &AdaptiveAttempt::iterations, "sweeps allowed")
      .def_readonly("sweeps", &AdaptiveAttempt::sweeps, "sweeps made (fewer when an in-attempt self-check certified)")
      .def_readonly("shift", &AdaptiveAttempt::shift, "shift of its start candidate [m]")
      .def_readonly("clearance", &AdaptiveAttempt::clearance, "certificate lower bound vs the sensed points [m]")
      .def_readonly("certified", &AdaptiveAttempt::certified, "clearance > clearance_margin")
      .def_readonly("seconds", &AdaptiveAttempt::seconds, "wall time [s]")
      .def_readonly("profile", &AdaptiveAttempt::profile, "kind profile: the candidate's name")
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
