// Private: the registry of SE(2) planners (OMPL geometric planners) that plan_se2 can run,
// by name (Se2PlannerSettings::planner, the scenario keys global_replan.planner and
// feasibility.planner). A new planner is one registration line in se2_planner.cpp, or
// register_se2_planner({...}) from its own file where OMPL is available. Only files built
// with OMPL include this header.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include "common/registry.hpp"
#include "hyperspring/planning/se2_planner.hpp"

namespace hyperspring::detail {

struct Se2PlannerEntry {
  std::string name;
  std::string doc;
  /// The planner on `si`, its random draws seeded from `seed` (see se2_planner.cpp).
  ompl::base::PlannerPtr (*make)(const ompl::base::SpaceInformationPtr& si, const Se2PlannerSettings& settings,
                                 std::uint_fast32_t seed);
  /// True when the planner returns at its first solution (termination "solved"); false when it
  /// refines until the budget ends (termination "iterations" or "time").
  bool stops_at_first_solution;
};

/// Every registered SE(2) planner, in registration order (the built-ins first).
const Registry<Se2PlannerEntry>& se2_planner_registry();
/// Adds a planner; std::invalid_argument for a taken or empty name or a missing factory.
const Se2PlannerEntry& register_se2_planner(Se2PlannerEntry entry);

}  // namespace hyperspring::detail
