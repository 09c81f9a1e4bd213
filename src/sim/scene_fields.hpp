// The declared fields of the scene's settings sections (common/fields.hpp): one line per
// field. Ranges are the ones Scene::validate checks; `with_rule` names the rules that involve
// other fields.
#pragma once

#include "common/fields.hpp"
#include "hyperspring/sim/scene.hpp"

namespace hyperspring::detail {
/// The registered robot models' names (sim/robot_model.cpp): robots.drive's allowed values.
const std::vector<std::string>& robot_model_names();
/// The registered localisers' names (sim/localizer.cpp): localization.model's allowed values.
const std::vector<std::string>& localizer_names();
}  // namespace hyperspring::detail

namespace hyperspring::fields {

template <>
struct EnumNames<FormationControl> {
  static constexpr const char* name = "FormationControl";
  static constexpr const char* doc = "How robot 2's position is known (docs/simulator.md).";
  static constexpr std::array<EnumEntry<FormationControl>, 3> entries{{
      {FormationControl::automatic, "automatic", "relative whenever localisation drifts, else independent"},
      {FormationControl::independent, "independent", "each robot its own global estimate"},
      {FormationControl::relative, "relative", "robot 2 = robot 1 + C along the heading measured at the supports, with compliance"},
  }};
};

template <>
struct Declared<Workspace> {
  static constexpr const char* name = "Workspace";
  static auto fields() {
    using W = Workspace;
    return std::make_tuple(
        field("lower", &W::lower, "m", any, "(2,) lower-left corner"),
        field("upper", &W::upper, "m", any, "(2,) upper-right corner").with_rule("> lower"),
        field("walls", &W::walls, "", any, "add physical walls around the workspace"),
        field("wall_thickness", &W::wall_thickness, "m", at_least(0.05), "thickness of the walls"));
  }
};

template <>
struct Declared<ObjectSpec> {
  static constexpr const char* name = "ObjectSpec";
  static auto fields() {
    using O = ObjectSpec;
    return std::make_tuple(
        field("length", &O::length, "m", positive, "L, along the object's x-axis"),
        field("width", &O::width, "m", positive, "H"),
        field("mass", &O::mass, "kg", closed(1e-6, 1e12), "mass of the object"),
        field("s1", &O::s1, "m", any, "support of robot 1 on the object's x-axis")
            .with_rule("in [-L/2, L/2]").from_key("supports.s1"),
        field("s2", &O::s2, "m", any, "support of robot 2").with_rule("s1 < s2 <= L/2").from_key("supports.s2"));
  }
};

template <>
struct Declared<DifferentialDriveSpec> {
  static constexpr const char* name = "DifferentialDriveSpec";
  static auto fields() {
    using D = DifferentialDriveSpec;
    return std::make_tuple(
        field("wheel_base", &D::wheel_base, "m", positive, "distance between the two wheels"),
        field("wheel_radius", &D::wheel_radius, "m", positive, "wheel radius"),
        field("max_wheel_speed", &D::max_wheel_speed, "rad/s", positive, "bound on each wheel's |omega|"),
        field("max_wheel_acceleration", &D::max_wheel_acceleration, "rad/s^2", positive,
              "bound on each wheel's |d omega/dt|"),
        field("offset", &D::offset, "m", positive, "e: support point ahead of the axle"));
  }
};

template <>
struct Declared<RobotSpec> {
  static constexpr const char* name = "RobotSpec";
  static auto fields() {
    using R = RobotSpec;
    return std::make_tuple(
        field("radius", &R::radius, "m", positive, "footprint radius"),
        field("mass", &R::mass, "kg", closed(1e-6, 1e12), "mass of each robot"),
        field("max_speed", &R::max_speed, "m/s", positive, "bound on |v| of the support point"),
        field("max_acceleration", &R::max_acceleration, "m/s^2", positive, "bound on |dv/dt|"),
        field("drive", &R::drive, "", any, "robot model").one_of(&hyperspring::detail::robot_model_names()),
        field("differential", &R::differential, "", any, "parameters of drive 'differential_offset'"));
  }
};

template <>
struct Declared<LaserSettings> {
  static constexpr const char* name = "LaserSettings";
  static auto fields() {
    using L = LaserSettings;
    return std::make_tuple(
        field("beams", &L::beams, "", at_least(1), "number of beams"),
        field("angle_min", &L::angle_min, "rad", any, "angle of beam 0, sensor frame").as_angle(),
        field("angle_increment", &L::angle_increment, "rad", positive, "angle between consecutive beams")
            .with_rule("(beams - 1) * angle_increment < 2 pi").as_angle(),
        field("range_min", &L::range_min, "m", non_negative, "closer returns are -inf").with_rule("< range_max"),
        field("range_max", &L::range_max, "m", positive, "longest return; no return is +inf"),
        field("noise_std", &L::noise_std, "m", non_negative, "std of Gaussian range noise"),
        field("dropout_probability", &L::dropout_probability, "", half_open(0.0, 1.0),
              "chance of no return per beam"));
  }
};

template <>
struct Declared<LocalizationSettings> {
  static constexpr const char* name = "LocalizationSettings";
  static auto fields() {
    using L = LocalizationSettings;
    return std::make_tuple(
        field("drift_xy", &L::drift_xy, "m/sqrt(m)", non_negative, "odometry drift sigma for x and y"),
        field("drift_theta", &L::drift_theta, "rad/sqrt(m)", non_negative, "odometry drift sigma for theta"),
        field("model", &L::model, "", any, "localiser: how the believed pose is formed")
            .one_of(&hyperspring::detail::localizer_names()),
        field("correction_rate", &L::correction_rate, "Hz", positive, "map registrations per second and robot")
            .with_rule("<= controller.control_rate"),
        field("correction_beam_stride", &L::correction_beam_stride, "", at_least(1),
              "registration scan uses every k-th beam"),
        field("correction_min_points", &L::correction_min_points, "", at_least(3),
              "fewer matched returns: odometry kept"),
        field("correction_max_distance", &L::correction_max_distance, "m", positive,
              "correspondence gate to the prior map"),
        field("correction_min_inlier_fraction", &L::correction_min_inlier_fraction, "", closed(0.0, 1.0),
              "matched/valid returns below this: map wrong here"),
        field("ekf_gating", &L::ekf_gating, "", any, "ekf: reject registration directions failing the chi-square gate"),
        field("ekf_gate", &L::ekf_gate, "", positive, "ekf: chi-square threshold per direction (1 dof)"),
        field("ekf_measurement_floor", &L::ekf_measurement_floor, "m", positive,
              "ekf: smallest registration sigma per direction"),
        field("ekf_laser_odometry", &L::ekf_laser_odometry, "", any, "ekf: fuse scan-to-scan motion with the odometry"));
  }
};

template <>
struct Declared<ControllerSettings> {
  static constexpr const char* name = "ControllerSettings";
  static auto fields() {
    using C = ControllerSettings;
    return std::make_tuple(
        field("control_rate", &C::control_rate, "Hz", positive, "control steps per second")
            .with_rule("<= simulation.physics_rate"),
        field("replan_rate", &C::replan_rate, "Hz", positive, "scans + path corrections per second")
            .with_rule("<= control_rate"),
        field("cruise_speed", &C::cruise_speed, "m/s", positive, "reference speed at the faster robot")
            .with_rule("<= robots.max_speed"),
        field("kp", &C::kp, "1/s", positive, "position gain"),
        field("lookahead", &C::lookahead, "m", positive, "the reference waits while a robot lags more than this"),
        field("goal_tolerance", &C::goal_tolerance, "m", positive, "believed centre within this of the goal"),
        field("goal_heading_tolerance", &C::goal_heading_tolerance, "rad", positive,
              "believed heading within this of the goal"),
        field("cull_margin", &C::cull_margin, "m", non_negative, "extra reach when culling scan points"),
        field("point_spacing", &C::point_spacing, "m", non_negative,
              "thin scan points to one per cell of this size (0: all)"),
        field("warm_start", &C::warm_start, "", any,
              "replan from the last corrected path (true) or the preplanned one (false)"),
        field("formation", &C::formation, "", any, "how robot 2's position is known"),
        field("relative_heading_noise", &C::relative_heading_noise, "rad", non_negative,
              "std of the supports' relative-heading reading"),
        field("compliance", &C::compliance, "m/(s N)", non_negative, "command += compliance * axial support force"));
  }
};

template <>
struct Declared<SimulationSettings> {
  static constexpr const char* name = "SimulationSettings";
  static auto fields() {
    using S = SimulationSettings;
    return std::make_tuple(
        field("physics_rate", &S::physics_rate, "Hz", positive, "Box2D steps per second")
            .with_rule(">= controller.control_rate, <= 1000 * controller.control_rate"),
        field("velocity_iterations", &S::velocity_iterations, "", closed(1, 1000), "Box2D velocity iterations"),
        field("position_iterations", &S::position_iterations, "", closed(1, 1000), "Box2D position iterations"),
        field("timeout", &S::timeout, "s", positive, "simulated time limit")
            .with_rule("timeout * controller.control_rate <= 1e8"),
        field("max_formation_error", &S::max_formation_error, "m", positive, "drop threshold on | |r1 - r2| - C |"),
        field("max_joint_force", &S::max_joint_force, "N", positive, "drop threshold on a support's reaction force"),
        field("stop_on_collision", &S::stop_on_collision, "", any, "end the run at the first collision"));
  }
};

template <>
struct Declared<GlobalReplanSettings> {
  static constexpr const char* name = "GlobalReplanSettings";
  static auto fields() {
    using G = GlobalReplanSettings;
    return std::make_tuple(
        field("enabled", &G::enabled, "", any, "adaptive replans globally when its correction certifies no way on"),
        field("every_replan", &G::every_replan, "", any,
              "every replan is an SE(2) replan when the path is blocked (the se2_replan method)"),
        field("after_uncertified", &G::after_uncertified, "", at_least(1), "consecutive uncertified replans that trigger it"),
        field("max_replans", &G::max_replans, "", at_least(1), "global replans allowed in one run"),
        field("cell", &G::cell, "m", positive, "sensed occupancy cell"),
        field("explained", &G::explained, "m", non_negative, "hit cells this close to the prior map are the map's"),
        field("margin", &G::margin, "m", non_negative, "clearance the SE(2) path keeps from the sensed occupancy"),
        field("iterations", &G::iterations, "", at_least(1), "SE(2) planner budget per replan"),
        field("point_spacing", &G::point_spacing, "m", positive, "the new path has a point at least every this"));
  }
};

}  // namespace hyperspring::fields
