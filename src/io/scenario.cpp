// What a loaded scenario derives: the method names, the planner's grid and path,
// and the complete Scene for a method (quick overrides applied on request).
#include "hyperspring/io/scenario.hpp"

#include "common/validation.hpp"
#include "hyperspring/planning/feasibility.hpp"
#include "io/yaml_reader.hpp"
#include "method/model_registry.hpp"

namespace hyperspring::io {

std::vector<MethodInfo> method_table() {
  std::vector<MethodInfo> table;
  for (const hyperspring::detail::ModelEntry& e : hyperspring::detail::model_registry().entries()) {
    MethodInfo row{Method(e.method), e.name, e.sections, {}};
    for (const hyperspring::detail::ParameterSpec& p : e.parameters) row.parameters.push_back(p.name);
    table.push_back(std::move(row));
  }
  return table;
}

std::vector<std::string> method_names() {
  std::vector<std::string> out;
  for (const MethodInfo& m : method_table()) out.push_back(m.method.name());
  return out;
}

MethodInfo method_info(const Method& m) {
  for (MethodInfo& row : method_table())
    if (row.method == m) return row;
  std::string list;
  for (const std::string& n : method_names()) list += (list.empty() ? "" : ", ") + n;
  throw ScenarioError("method: expected one of " + list + ", got '" + m.name() + "'");
}

Method parse_method(const std::string& name) { return method_info(Method(name)).method; }

ModelChoice obstacle_model(const Method& m) { return method_info(m).model; }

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
    return plan_path(planner_grid(), scene.start.head<2>(), scene.goal.head<2>(), settings).path;
  } catch (const NoPathError& e) {
    throw ScenarioError(source + ": path.planner: no path on the prior map with clearance " +
                        detail::fmt_g(settings.clearance) + " m: " + e.what());
  } catch (const ScenarioError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(source + ": path.planner: " + e.what());
  }
}

Scene Scenario::build_scene(const Method& m, bool quick_settings, const RowMatrixX2d& via, bool realistic_settings) const {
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
  const MethodInfo info = method_info(m);
  s.optimizer.model = info.model;
  const auto own = model_parameters.find(info.model);
  s.optimizer.model_parameters = own == model_parameters.end() ? std::map<std::string, double>{} : own->second;
  s.waypoints = via;
  if (planner && planner->type == "se2") s.path_poses = se2_path();  // the poses, headings included
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(source + ": " + e.what());
  }
  return s;
}

}  // namespace hyperspring::io
