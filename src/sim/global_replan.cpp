// Global replanning: the sensed occupancy and the SE(2) plan on it (global_replan.hpp).
#include "sim/global_replan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/field_checks.hpp"
#include "common/validation.hpp"
#include "hyperspring/formation.hpp"
#include "hyperspring/sim/feasibility.hpp"
#include "hyperspring/planning/se2_planner.hpp"
#include "planning/se2_clearance.hpp"
#include "planning/se2_resample.hpp"
#include "sim/scene_fields.hpp"

namespace hyperspring::detail {

SensedMap::SensedMap(const Scene& scene)
    : settings_(scene.replanning),
      workspace_(scene.workspace),
      prior_(scene.prior_obstacles()),
      explained_(inflate(rasterize(scene.prior_map, scene.workspace, settings_.cell), settings_.explained,
                         scene.prior_map.grid_unknown_is_occupied)),
      radius_(0.5 * std::sqrt(2.0) * settings_.cell + 2.0 * scene.laser.noise_std) {}

bool SensedMap::explained(const Vector2d& q) const {
  // Beyond the workspace: its walls (in the prior map when on) or nowhere the object can go.
  if ((q.array() <= workspace_.lower.array()).any() || (q.array() >= workspace_.upper.array()).any()) return true;
  const Eigen::Vector2i c = explained_.cell_of(q);
  if (!explained_.in_bounds(c.x(), c.y())) return false;  // outside the map's extent it knows nothing
  return explained_.blocked(c.x(), c.y(), true);
}

void SensedMap::add(const LaserScan& scan) {
  const double cell = settings_.cell;
  const Pose2& pose = scan.pose_believed;
  for (Eigen::Index k = 0; k < scan.ranges.size(); ++k) {
    const double range = scan.ranges[k];
    if (!std::isfinite(range)) continue;
    const double a = pose.z() + scan.angle_min + static_cast<double>(k) * scan.angle_increment;
    const Vector2d q(pose.x() + range * std::cos(a), pose.y() + range * std::sin(a));
    const std::int64_t cx = static_cast<std::int64_t>(std::floor(q.x() / cell));
    const std::int64_t cy = static_cast<std::int64_t>(std::floor(q.y() / cell));
    const std::int64_t key = static_cast<std::int64_t>((static_cast<std::uint64_t>(cx) << 32) ^
                                                       (static_cast<std::uint64_t>(cy) & 0xffffffffull));
    if (!seen_.insert(key).second) continue;
    const Vector2d centre((static_cast<double>(cx) + 0.5) * cell, (static_cast<double>(cy) + 0.5) * cell);
    if (!explained(centre)) discs_.push_back(Circle{centre, radius_});
  }
}

Obstacles SensedMap::obstacles() const {
  Obstacles out = prior_;
  out.circles.insert(out.circles.end(), discs_.begin(), discs_.end());
  return out;
}

namespace {

PreplannedPath as_path(const Se2PlanResult& r) {
  PreplannedPath out;
  out.object_poses = r.object_poses;
  out.P = r.P;
  out.Q = r.Q;
  out.theta = r.object_poses.col(2);
  return out;
}

}  // namespace

GlobalPlan plan_globally(const Scene& scene, const Obstacles& sensed, const Pose2& start, int attempt) {
  const GlobalReplanSettings& g = scene.replanning;
  GlobalPlan out;
  const Se2System sys = se2_system_for(scene);
  Se2PlannerSettings s;
  s.iterations = g.iterations;
  s.margin = g.margin;
  s.lower = scene.workspace.lower;
  s.upper = scene.workspace.upper;
  s.points = scene.path_points;
  s.seed = scene.seed ^ (0x5EEDull + 7919ull * static_cast<std::uint64_t>(attempt));
  const double c_goal = se2_system_clearance(sensed, sys, scene.goal);
  if (c_goal < s.margin) {
    out.blocked = true;
    out.reason = "the goal is occupied in the sensed map (the carried system's clearance there is " +
                 format_value(c_goal) + " m, below the margin " + format_value(s.margin) + " m)";
    return out;
  }
  const double c_start = se2_system_clearance(sensed, sys, start);
  if (!(c_start > 0.0)) {
    out.reason = "the carried system at its believed pose overlaps the sensed occupancy (clearance " +
                 format_value(c_start) + " m)";
    return out;
  }
  s.margin = std::min(s.margin, 0.5 * c_start);  // close to an obstacle now: keep half of what there is
  Se2PlanResult r;
  try {
    r = plan_se2(sensed, sys, start, scene.goal, s);
  } catch (const std::invalid_argument& e) {
    out.reason = std::string("the SE(2) planner refused the problem: ") + e.what();
    return out;
  }
  out.iterations = r.iterations;
  out.seconds = r.planning_time;
  if (!r.solved) {
    out.blocked = true;
    out.reason = "the SE(2) planner found no path on the sensed map within its budget of " +
                 std::to_string(g.iterations) + " iterations";
    return out;
  }
  // A point at least every point_spacing of the path (every simplified vertex kept).
  const int points = std::max(scene.path_points, static_cast<int>(std::ceil(r.length / g.point_spacing)) + 1);
  if (points > s.points) {
    s.points = points;
    const detail::Se2Clearance field(sensed, sys, s.lower, s.upper);
    fill_output(r, field, sys, s);
  }
  out.solved = true;
  out.path = as_path(r);
  return out;
}

void validate_replanning(const Scene& scene) {
  const GlobalReplanSettings& g = scene.replanning;
  fields::check_bounds(g, "replanning.");  // the declared ranges (sim/scene_fields.hpp)
  if (g.every_replan && !se2_planner_available())
    throw_invalid("replanning.every_replan (the se2_replan method) needs the SE(2) planner: hyperspring was built "
                  "without OMPL");
}

}  // namespace hyperspring::detail
