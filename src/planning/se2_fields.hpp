// The declared fields of the SE(2) planner's inputs (common/fields.hpp); ranges are the ones
// plan_se2 validates.
#pragma once

#include "common/fields.hpp"
#include "hyperspring/planning/se2_planner.hpp"

namespace hyperspring::detail {
/// The registered SE(2) planners' names (planning/se2_planners.hpp): planner's allowed values.
const std::vector<std::string>& se2_planner_names();
}  // namespace hyperspring::detail

namespace hyperspring::fields {

template <>
struct Declared<Se2System> {
  static constexpr const char* name = "Se2System";
  static auto fields() {
    using S = Se2System;
    return std::make_tuple(field("length", &S::length, "m", positive, "L"), field("width", &S::width, "m", positive, "H"),
                           field("s1", &S::s1, "m", any, "robot 1's support on the object's x-axis"),
                           field("s2", &S::s2, "m", any, "robot 2's support").with_rule("> s1"),
                           field("robot_radius", &S::robot_radius, "m", positive, "robot disc radius"));
  }
};


template <>
struct Declared<Se2PlannerSettings> {
  static constexpr const char* name = "Se2PlannerSettings";
  static auto fields() {
    using S = Se2PlannerSettings;
    return std::make_tuple(
        field("planner", &S::planner, "", any, "rrt_connect: first solution; rrt_star: keeps the shortest").one_of(&hyperspring::detail::se2_planner_names()),
        field("margin", &S::margin, "m", non_negative, "clearance of every pose (motions: margin - motion_tolerance/2)"),
        field("motion_tolerance", &S::motion_tolerance, "m", positive, "smallest step of the motion check"),
        field("iterations", &S::iterations, "", at_least(1), "deterministic budget (termination-condition evaluations)"),
        field("time_limit", &S::time_limit, "s", non_negative, "wall-clock cap (0: none; machine-dependent)"),
        field("range", &S::range, "m", non_negative, "planner step (0: OMPL's default)"),
        field("goal_tolerance", &S::goal_tolerance, "m", positive, "the goal is reached within this"),
        field("seed", &S::seed, "", any, "seeds samplers, planner and simplifier"),
        field("simplify", &S::simplify, "", any, "OMPL simplification (seeded)"),
        field("points", &S::points, "", at_least(2), "output poses").from_key("path.points"),
        field("lower", &S::lower, "m", any, "(2,) lower bound of the object's centre").from_key("workspace.lower"),
        field("upper", &S::upper, "m", any, "(2,) upper bound of the object's centre").from_key("workspace.upper"));
  }
};

}  // namespace hyperspring::fields
