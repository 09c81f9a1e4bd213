// An SE(2) planner plug-in: OMPL's plain RRT under a name of its own, counting how often it is
// made, and one registration line. Built only where hyperspring has OMPL.
#include <ompl/geometric/planners/rrt/RRT.h>

#include "plugins/toys.hpp"
#include "planning/se2_planners.hpp"

namespace toys {

std::atomic<long> toy_se2_planners_made{0};

namespace {

namespace hd = hyperspring::detail;

ompl::base::PlannerPtr make_toy(const ompl::base::SpaceInformationPtr& si, const hyperspring::Se2PlannerSettings& s,
                                std::uint_fast32_t /*seed: plain RRT draws from OMPL's generator*/) {
  ++toy_se2_planners_made;
  auto p = std::make_shared<ompl::geometric::RRT>(si);
  if (s.range > 0.0) p->setRange(s.range);
  return p;
}

// The registration line.
const bool registered = (hd::register_se2_planner({"toy_rrt", "plain RRT, counting", &make_toy, true}), true);

}  // namespace
}  // namespace toys
