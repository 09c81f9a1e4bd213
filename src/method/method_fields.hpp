// The declared fields of the method's settings (common/fields.hpp): the potential's shape
// parameters and the optimiser's. Ranges are the ones their validate functions check.
#pragma once

#include "common/fields.hpp"
#include "hyperspring/method/adaptive_settings.hpp"
#include "hyperspring/method/hyperelliptic_potential.hpp"
#include "hyperspring/method/spring_path_optimizer.hpp"

namespace hyperspring::detail {
/// The registered obstacle models' names (method/model_registry.cpp): model's allowed values.
const std::vector<std::string>& obstacle_model_names_ref();
}  // namespace hyperspring::detail

namespace hyperspring::fields {

template <>
struct EnumNames<Normalization> {
  static constexpr const char* name = "Normalization";
  static constexpr const char* doc = "How the summed push of the obstacle points is normalised.";
  static constexpr std::array<EnumEntry<Normalization>, 3> entries{{
      {Normalization::active, "active", "divide by the points with d <= d_min (default)"},
      {Normalization::all_points, "all_points", "divide by every obstacle point (the paper's literal text)"},
      {Normalization::sum, "sum", "no division"},
  }};
};

template <>
struct EnumNames<IterationOrder> {
  static constexpr const char* name = "IterationOrder";
  static constexpr const char* doc = "How the Newton iterations are ordered over the pathway points.";
  static constexpr std::array<EnumEntry<IterationOrder>, 2> entries{{
      {IterationOrder::sweep_major, "sweep_major", "Gauss-Seidel sweeps over all interior points"},
      {IterationOrder::point_major, "point_major", "all iterations on point i, then point i + 1"},
  }};
};

template <>
struct Declared<PotentialParams> {
  static constexpr const char* name = "PotentialParams";
  static auto fields() {
    using P = PotentialParams;
    return std::make_tuple(
        field("length", &P::length, "m", positive, "L, object length along its x-axis").from_key("object.length"),
        field("width", &P::width, "m", positive, "H, object width").from_key("object.width"),
        field("n", &P::n, "", at_least(1), "shape exponent (Eq. 1)"),
        field("B", &P::B, "m", non_negative, "push coefficient (Eq. 4)"),
        field("d_max", &P::d_max, "", positive, "inner bound of d where the push saturates (Eq. 4)"),
        field("d_min", &P::d_min, "", positive, "outer cut-off of d (Eq. 4)").with_rule(">= d_max"),
        field("s1", &P::s1, "m", any, "support of robot 1, or None").from_key("supports.s1"),
        field("s2", &P::s2, "m", any, "support of robot 2, or None").with_rule("> s1").from_key("supports.s2"),
        field("robot_distance", &P::robot_distance, "m", positive, "C, used when s1, s2 are None")
            .from_key("supports"),
        field("normalization", &P::normalization, "", any, "how the summed push is normalised"));
  }
};

template <>
struct Declared<OptimizerSettings> {
  static constexpr const char* name = "OptimizerSettings";
  static auto fields() {
    using O = OptimizerSettings;
    return std::make_tuple(
        field("k", &O::k, "", positive, "spring constant (Eq. 6); U = k/2 (l - l0)^2 [m^2]"),
        field("iterations", &O::iterations, "", closed(1, kMaxOptimizerIterations), "Newton iterations per pathway point"),
        field("order", &O::order, "", any, "how the iterations are ordered"),
        field("model", &O::model, "", any, "the obstacle model, by registered name (plug-ins included)")
            .from_key("method.default")
            .one_of(&hyperspring::detail::obstacle_model_names_ref()),
        field("model_parameters", &O::model_parameters, "", any,
              "coefficients of a plug-in model, by name; built-in models take none")
            .from_key("method"),
        field("levenberg", &O::levenberg, "", positive, "Levenberg term added to the spring Hessian, relative to k"),
        field("max_step", &O::max_step, "m", positive, "bound on |dP| of one update"),
        field("max_dtheta", &O::max_dtheta, "rad", positive, "bound on |dtheta| of one update"),
        field("tolerance", &O::tolerance, "m", non_negative, "converged when a sweep's largest move is below this"),
        field("baseline_radius", &O::baseline_radius, "m", positive, "baseline: influence radius r0")
            .from_key("method.baseline.radius"),
        field("baseline_k", &O::baseline_k, "", non_negative, "baseline: spring constant k_c; push = k_c (r0 - r) [m]")
            .from_key("method.baseline.k"),
        field("adaptive", &O::adaptive, "", any, "the adaptive method's settings (AdaptiveSettings)")
            .from_key("method.adaptive"));
  }
};

template <>
struct Declared<AdaptiveCandidate> {
  static constexpr const char* name = "AdaptiveCandidate";
  static auto fields() {
    using C = AdaptiveCandidate;
    return std::make_tuple(field("name", &C::name, "", any, "the profile's name (the attempt's profile)"),
                           field("n", &C::n, "", any, "hyperellipse exponent"),
                           field("B", &C::B, "m", any, "push coefficient"), field("d_max", &C::d_max, "", any, "saturation bound"),
                           field("d_min", &C::d_min, "", any, "cut-off"), field("k", &C::k, "", any, "spring constant"),
                           field("iterations", &C::iterations, "", any, "sweeps allowed"));
  }
};

// The keys of `method.adaptive` / `coefficients.adaptive` are these fields' names (all but
// robot_radius and candidates, which come from elsewhere); AdaptiveModel::validate checks the ranges.
template <>
struct Declared<AdaptiveSettings> {
  static constexpr const char* name = "AdaptiveSettings";
  static auto fields() {
    using A = AdaptiveSettings;
    return std::tuple_cat(std::make_tuple(
        field("robot_radius", &A::robot_radius, "m", non_negative, "robot disc radius").from_key("robots.radius"),
        field("clearance_margin", &A::clearance_margin, "m", non_negative, "certified: clearance lower bound > this"),
        field("check_tolerance", &A::check_tolerance, "m", positive, "self-check's corner tolerance"),
        field("time_budget", &A::time_budget, "s", positive, "wall-clock budget of one correction"),
        field("max_attempts", &A::max_attempts, "", at_least(1), "attempts at most"),
        field("check_every", &A::check_every, "", at_least(0),
              "self-check an attempt every this many sweeps (0: after its last sweep only)"),
        field("adapt_coefficients", &A::adapt_coefficients, "", any, "choose B, d_min, iterations from the scan (the rule)"),
        field("B_min", &A::B_min, "m", positive, "B where the path clears"),
        field("B_max", &A::B_max, "m", positive, "B at full intrusion").with_rule(">= B_min"),
        field("intrusion_scale", &A::intrusion_scale, "m", positive, "intrusion depth at which B reaches B_max"),
        field("clutter_d_min", &A::clutter_d_min, "", positive, "cut-off d_min where returns are near on both sides"),
        field("iterations_max", &A::iterations_max, "", at_least(1), "iteration budget at full intrusion"),
        field("proximity_weighting", &A::proximity_weighting, "", any, "weight pushes by proximity instead of count-averaging"),
        field("proximity_power", &A::proximity_power, "", closed(0, 8), "p of the proximity weights")),
        std::make_tuple(
        field("lateral_push", &A::lateral_push, "", any, "keep only the push across the object's axis"),
        field("bending", &A::bending, "", any, "three-point (bending) springs on P and theta"),
        field("bending_k", &A::bending_k, "", closed(0, 10), "bending stiffness relative to k"),
        field("heading_exploration", &A::heading_exploration, "", any, "shifted start candidates and witness repairs"),
        field("shift_step", &A::shift_step, "m", positive, "lateral shift of the shifted candidates"),
        field("rotate_step", &A::rotate_step, "rad", positive, "heading change of a repair").as_angle(),
        field("lattice", &A::lattice, "", any, "a start candidate from the offset x heading lattice (dynamic programming)"),
        field("lattice_offset", &A::lattice_offset, "m", positive, "largest lateral offset of a lattice station"),
        field("lattice_step", &A::lattice_step, "m", positive, "lattice offset resolution").with_rule("at most 201 offsets"),
        field("lattice_turn", &A::lattice_turn, "rad", Bounds{0.0, 1.5707963267948966, true, false},
              "largest heading change of a lattice station").as_angle(),
        field("lattice_turn_step", &A::lattice_turn_step, "rad", positive, "lattice heading resolution")
            .with_rule("at most 61 headings, 4000 lattice states").as_angle(),
        field("uncertified_speed_fraction", &A::uncertified_speed_fraction, "", Bounds{0.0, 1.0, true, false},
              "cruise speed x this on an uncertified path (closed loop)"),
        field("uncertified_stop_distance", &A::uncertified_stop_distance, "m", non_negative,
              "the carrot stops this far before the first unclear pose (closed loop)"),
        field("candidates", &A::candidates, "", any, "hyperelliptic profiles tried in order after the lattice attempts")
            .from_key("method.adaptive.profiles")));
  }
};

template <>
struct Declared<AdaptiveAttempt> {
  static constexpr const char* name = "AdaptiveAttempt";
  static auto fields() {
    using A = AdaptiveAttempt;
    return std::make_tuple(
        field("kind", &A::kind, "", any, "unchanged, rule, profile, escalated, lattice, lattice_springs, repair or shifted"),
        field("B", &A::B, "m", any, "push coefficient used"), field("d_min", &A::d_min, "", any, "cut-off used"),
        field("k", &A::k, "", any, "spring constant used"), field("iterations", &A::iterations, "", any, "sweeps allowed"),
        field("sweeps", &A::sweeps, "", any, "sweeps made (fewer when an in-attempt self-check certified)"),
        field("shift", &A::shift, "m", any, "shift of its start candidate"),
        field("clearance", &A::clearance, "m", any, "certificate lower bound vs the sensed points"),
        field("certified", &A::certified, "", any, "clearance > clearance_margin"),
        field("seconds", &A::seconds, "s", any, "wall time"),
        field("profile", &A::profile, "", any, "kind profile: the candidate's name"));
  }
};

template <>
struct Declared<OptimizerResult> {
  static constexpr const char* name = "OptimizerResult";
  static auto fields() {
    using R = OptimizerResult;
    return std::make_tuple(
        field("P", &R::P, "m", any, "(N, 2) robot 1's pathway points"),
        field("Q", &R::Q, "m", any, "(N, 2) robot 2's pathway points"),
        field("theta", &R::theta, "rad", any, "(N,) object headings, continuous"),
        field("object_poses", &R::object_poses, "m, rad", any, "(N, 3) object centre (x, y) and heading"),
        field("repulsion", &R::repulsion, "m", any, "(N, 2) final normalised push per pose, world frame (none: zero)"),
        field("min_distance", &R::min_distance, "", any,
              "(N,) smallest distance per final pose: d (hyperelliptic), r [m] (compression_spring), +inf (none)"),
        field("updates", &R::updates, "", any, "point updates made"), field("sweeps", &R::sweeps, "", any, "sweeps made"),
        field("spring_energy", &R::spring_energy, "m^2", any, "final spring energy of P and Q"),
        field("max_move_last_sweep", &R::max_move_last_sweep, "m", any, "largest move in the last sweep"),
        field("converged", &R::converged, "", any, "max_move_last_sweep <= tolerance"),
        field("active_points", &R::active_points, "", any, "most pushing points at one final pose"),
        field("smallest_distance", &R::smallest_distance, "", any, "min of min_distance"),
        field("attempts", &R::attempts, "", any, "adaptive: every attempt, in order (empty otherwise)"),
        field("certified_attempt", &R::certified_attempt, "", any, "adaptive: index of the certified attempt returned, -1 if none"),
        field("returned_attempt", &R::returned_attempt, "", any, "adaptive: index of the attempt returned, -1 otherwise"),
        field("correction_seconds", &R::correction_seconds, "s", any, "adaptive: wall time of the whole correction"),
        field("budget_exhausted", &R::budget_exhausted, "", any,
              "adaptive: time_budget ended the correction before an attempt certified"));
  }
};

}  // namespace hyperspring::fields
