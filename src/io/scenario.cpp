// What a loaded scenario derives: the method names, the planner's grid and path,
// and the complete Scene for a method (quick overrides applied on request).
#include "hyperspring/io/scenario.hpp"

#include <algorithm>
#include <cmath>

#include "common/validation.hpp"
#include "hyperspring/geometry/path_utils.hpp"
#include "hyperspring/sim/feasibility.hpp"
#include "io/yaml_reader.hpp"
#include "method/model_registry.hpp"

namespace hyperspring::io {
namespace {

// The point count (≥ 2) that spaces points along a polyline at most `spacing` [m] > 0 apart.
int points_for_spacing(const RowMatrixX2d& polyline, double spacing) {
  const VectorXd s = arc_length(polyline);
  return std::max(2, static_cast<int>(std::ceil(s[s.size() - 1] / spacing - 1e-9)) + 1);
}

// The object centre's polyline of a scene planned through via-points: start, via-points, goal [m].
RowMatrixX2d centre_polyline(const Scene& s) {
  RowMatrixX2d poly(s.waypoints.rows() + 2, 2);
  poly.row(0) = s.start.head<2>().transpose();
  poly.middleRows(1, s.waypoints.rows()) = s.waypoints;
  poly.row(poly.rows() - 1) = s.goal.head<2>().transpose();
  return poly;
}

}  // namespace

std::vector<MethodInfo> method_table() {
  std::vector<MethodInfo> table = {
      {"hyperelliptic", "hyperelliptic", {"potential", "optimizer"}},
      {"baseline", "compression_spring", {"baseline", "optimizer"}},
      {"none", "none", {"optimizer"}},
      {"adaptive", "adaptive", {"potential", "optimizer", "adaptive"}},
      {"se2_replan", "none", {"optimizer"}, true},
  };
  for (const hyperspring::detail::ModelEntry& e : hyperspring::detail::model_registry().entries())
    if (!e.id) table.push_back({e.name, e.name, {"optimizer"}});  // a plug-in model is a method of its own name
  return table;
}

std::vector<std::string> method_names() {
  std::vector<std::string> out;
  for (const MethodInfo& m : method_table()) out.push_back(m.name);
  return out;
}

MethodInfo method_info(const std::string& name) {
  for (MethodInfo& row : method_table())
    if (name == row.name) return row;
  std::string list;
  for (const std::string& n : method_names()) list += (list.empty() ? "" : ", ") + n;
  throw ScenarioError("method: expected one of " + list + ", got '" + name + "'");
}

MethodInfo method_for_model(const std::string& model) {
  for (MethodInfo& row : method_table())
    if (model == row.model) return row;
  throw ScenarioError("model: expected one of " + hyperspring::detail::model_registry().listed() + ", got '" + model + "'");
}

OccupancyGrid Scenario::planner_grid() const {
  if (!planner) throw ScenarioError(source + ": path.planner: the scenario has no planner");
  return rasterize(scene.prior_map, scene.workspace, planner->resolution);
}

PoseMatrix Scenario::se2_path() const {
  if (!planner || planner->type != "se2") throw ScenarioError(source + ": path.planner: the scenario has no se2 planner");
  Se2PlanResult r;
  try {
    r = plan_se2(scene.prior_obstacles(), se2_system_for(scene), scene.start, scene.goal,
                 se2_settings_for(scene, planner->se2));
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(source + ": path.planner: " + e.what());
  }
  if (!r.solved)
    throw ScenarioError(source + ": path.planner: the se2 planner found no path on the prior map within " +
                        std::to_string(planner->se2.iterations) + " iterations");
  return r.object_poses;
}

RowMatrixX2d Scenario::waypoints() const {
  if (!planner) return scene.waypoints;
  if (planner->type == "se2") return se2_path().leftCols(2);
  PlannerSettings settings = planner->settings;
  settings.points = scene.path_points;
  try {
    const OccupancyGrid grid = planner_grid();
    PlannerResult r = plan_path(grid, scene.start.head<2>(), scene.goal.head<2>(), settings);
    // path.spacing: plan again with as many points as the path's length needs, so that the
    // planner's check that no chord crosses a blocked cell applies to them.
    for (int k = 0; path_spacing > 0.0 && k < 3; ++k) {
      const int n = points_for_spacing(r.shortcut, path_spacing);
      if (n == settings.points) break;
      settings.points = n;
      r = plan_path(grid, scene.start.head<2>(), scene.goal.head<2>(), settings);
    }
    return r.path;
  } catch (const NoPathError& e) {
    throw ScenarioError(source + ": path.planner: no path on the prior map with clearance " +
                        detail::fmt_g(settings.clearance) + " m: " + e.what());
  } catch (const ScenarioError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(source + ": path.planner: " + e.what());
  }
}

Scene Scenario::build_scene(const std::string& m, bool quick_settings, const RowMatrixX2d& via,
                            bool realistic_settings) const {
  const MethodInfo info = method_info(m);
  Scene s = scene;
  if (quick_settings) {
    s.laser = quick.laser;
    s.optimizer = quick.optimizer;
    s.controller = quick.controller;
    s.simulation = quick.simulation;
  }
  if (realistic_settings) {
    s.laser = quick_settings ? realistic.quick_laser : realistic.laser;
    s.localization = realistic.localization;
  }
  s.optimizer.model = info.model;
  s.replanning.every_replan = info.replans;
  s.waypoints = via;
  if (planner && planner->type == "se2") s.path_poses = se2_path();  // the poses, headings included
  try {
    if (path_spacing > 0.0)  // A*'s path is already spaced; waypoints: the polyline start, via-points, goal
      s.path_points = int(planner ? via.rows() : points_for_spacing(centre_polyline(s), path_spacing));
    s.validate();
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(source + ": " + e.what());
  }
  return s;
}

}  // namespace hyperspring::io
