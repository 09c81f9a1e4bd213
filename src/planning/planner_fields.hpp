// The declared fields of the A* planner's settings (common/fields.hpp); ranges are the ones
// PlannerSettings::validate checks.
#pragma once

#include "common/fields.hpp"
#include "geometry/path_fields.hpp"
#include "hyperspring/planning/global_planner.hpp"

namespace hyperspring::fields {

template <>
struct Declared<PlannerSettings> {
  static constexpr const char* name = "PlannerSettings";
  static auto fields() {
    using P = PlannerSettings;
    return std::make_tuple(
        field("clearance", &P::clearance, "m", non_negative, "inflation radius around blocked cells"),
        field("unknown_is_occupied", &P::unknown_is_occupied, "", any, "treat unknown cells as obstacles"),
        field("diagonal", &P::diagonal, "", any, "8-connected (True) or 4-connected search"),
        field("shortcut", &P::shortcut, "", any, "line-of-sight shortcutting of the grid path"),
        field("points", &P::points, "", at_least(2), "N, points of the resampled path").from_key("path.points"),
        field("heading_rule", &P::heading_rule, "", any, "how headings are derived").from_key("path.heading_rule"));
  }
};

}  // namespace hyperspring::fields
