// Scenario files (`format: hyperspring-scenario/1`, docs/scenarios.md) read into
// a Scene plus its metadata. This is the one loader: the Python package binds
// it (hyperspring.scenario is a thin wrapper). Every default is the C++
// settings structs' (scene.hpp and the headers it includes); every error is a
// ScenarioError naming the file, the key path and what was expected, e.g.
//   paper.yaml: obstacles.boxes[2].size: expected a list of 2 positive numbers, got [1, -2]
//   paper.yaml: controler: unknown key (did you mean 'controller'?); allowed keys: ...
#pragma once

#include <map>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hyperspring/planning/global_planner.hpp"
#include "hyperspring/planning/se2_planner.hpp"
#include "hyperspring/sim/scene.hpp"

namespace hyperspring::io {

inline constexpr const char* kScenarioFormat = "hyperspring-scenario/1";

/// A scenario file is unreadable or invalid (Python: hyperspring.ScenarioError, a ValueError).
class ScenarioError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A path method as scenario files, profiles and the CLI name it: a registered obstacle
/// model's method name (the paper's, the compression-spring "baseline", none, adaptive, and
/// any plug-in's). The built-ins have constants (Method::hyperelliptic).
class Method {
 public:
  explicit Method(std::string name) : name_(std::move(name)) {}
  static const Method hyperelliptic, baseline, none, adaptive;
  const std::string& name() const { return name_; }
  friend bool operator==(const Method& a, const Method& b) { return a.name_ == b.name_; }
  friend bool operator!=(const Method& a, const Method& b) { return a.name_ != b.name_; }
  friend std::ostream& operator<<(std::ostream& os, const Method& m) { return os << m.name_; }

 private:
  std::string name_;
};
inline const Method Method::hyperelliptic{"hyperelliptic"};
inline const Method Method::baseline{"baseline"};
inline const Method Method::none{"none"};
inline const Method Method::adaptive{"adaptive"};

/// One row per method, derived from the obstacle-model registry (the one place a model is
/// described): the loaders' choice lists, the names and the models follow from it.
struct MethodInfo {
  Method method;
  std::string model;                  ///< the optimiser's obstacle model (OptimizerSettings::model)
  std::vector<std::string> sections;  ///< the `method:` coefficient sections a profile for it may give
  std::vector<std::string> parameters;  ///< a plug-in's own coefficients (its section is named after the model)
};
/// Every method, in the order messages list them (the registry's).
std::vector<MethodInfo> method_table();
/// The methods' names, in method_table() order.
std::vector<std::string> method_names();
/// The row of `m`; ScenarioError listing the names for an unknown one.
MethodInfo method_info(const Method& m);
inline const std::string& method_name(const Method& m) { return m.name(); }
/// A method_names() entry to its Method; throws ScenarioError listing the names otherwise.
Method parse_method(const std::string& name);
/// The obstacle model of `m`: hyperelliptic → hyperelliptic, baseline → compression_spring, ...
ModelChoice obstacle_model(const Method& m);

/// The outcome the scenario's author claims for one method (asserted by the tests).
struct Expected {
  std::optional<bool> collided;                 ///< closed-loop run: any collision
  std::optional<bool> reached_goal;             ///< closed-loop run: reached the goal
  std::optional<bool> optimize_collision_free;  ///< optimiser alone, certified
  std::string note;
};

/// `path.planner`: A* (plan_path) on a rasterised prior map, or (type se2) the SE(2) planner
/// of the object and both robots on the prior map's exact obstacles (issue 16).
struct PathPlannerSpec {
  std::string type = "astar";  ///< "astar" or "se2"
  PlannerSettings settings;  ///< A*: clearance, diagonal, shortcut, unknown_is_occupied (points: path.points)
  double resolution = 0.05;  ///< raster cell size when the prior map has no grid [m], > 0
  /// se2: planner, margin, iterations, seed, range, motion_tolerance, simplify, time_limit
  /// (bounds: the workspace; points: path.points).
  Se2PlannerSettings se2;
};

/// Where an obstacle set's grid came from (index-aligned with ObstacleSet::grids).
struct MapSource {
  std::string file;                     ///< absolute path of the map YAML
  Vector2d offset = Vector2d::Zero();   ///< added to the map's origin [m]
};

/// `quick:` overrides: each is the full settings struct with the file's quick keys applied,
/// and `keys` lists which keys the file gave ("laser", "optimizer", "controller", "simulation").
struct QuickOverrides {
  LaserSettings laser;
  OptimizerSettings optimizer;
  ControllerSettings controller;
  SimulationSettings simulation;
  std::map<std::string, std::vector<std::string>> keys;
};

/// `realistic:` overrides (issue 17): localisation drift and laser noise a user meets. The
/// file's keys applied on top of the full settings (`laser`, `localization`) and, for a
/// quick realistic run, on top of the quick laser (`quick_laser`); `keys` as in QuickOverrides.
struct RealisticOverrides {
  LaserSettings laser, quick_laser;
  LocalizationSettings localization;
  std::map<std::string, std::vector<std::string>> keys;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source;    ///< the file name used in messages ("paper.yaml", or "<string>")
  std::string base_dir;  ///< folder relative paths are resolved against
  /// Everything else. scene.waypoints holds the file's waypoints (empty with a planner:
  /// see waypoints()); scene.optimizer.model is the default method's model.
  Scene scene;
  Method method = Method::hyperelliptic;  ///< method.default
  /// A plug-in model's own coefficients (its `method.<model>` section), by model name;
  /// build_scene() gives the selected model's as OptimizerSettings::model_parameters.
  std::map<std::string, std::map<std::string, double>> model_parameters;
  std::string profile_file;  ///< method.profile's absolute path, or the CLI's --profile ("" if none)
  std::optional<PathPlannerSpec> planner;
  std::vector<MapSource> obstacle_maps;   ///< sources of scene.obstacles.grids
  std::vector<MapSource> prior_maps;      ///< sources of scene.prior_map.grids
  std::map<std::string, Expected> expected;  ///< by method name
  QuickOverrides quick;
  RealisticOverrides realistic;

  /// The planner's grid: rasterize(prior map, workspace, planner resolution). Needs a planner.
  OccupancyGrid planner_grid() const;
  /// Via-points of the object's centre: the file's, or the A* path on the prior map (planned on
  /// each call; the Python wrapper caches). Throws ScenarioError when A* finds no path.
  RowMatrixX2d waypoints() const;
  /// The SE(2) planner's object poses on the prior map (type se2 only; path.points × 3).
  /// Throws ScenarioError when it finds none within its budget.
  PoseMatrix se2_path() const;
  /// The complete Scene for `method`, with the planner's waypoints and, with `quick`, the quick
  /// overrides applied; validated (a ScenarioError "<file>: scene: ..." when Scene::validate fails).
  Scene build_scene(const Method& method, bool quick = false) const { return build_scene(method, quick, waypoints()); }
  Scene build_scene(bool quick = false) const { return build_scene(method, quick); }
  /// The same with given waypoints (e.g. a cached waypoints() result).
  Scene build_scene(const Method& method, bool quick, const RowMatrixX2d& waypoints) const {
    return build_scene(method, quick, waypoints, false);
  }
  /// The same with, when `realistic`, the realistic overrides applied (issue 17).
  Scene build_scene(const Method& method, bool quick, const RowMatrixX2d& waypoints, bool realistic) const;
};

/// Reads and validates a scenario file (maps relative to it). Throws ScenarioError.
Scenario load_scenario(const std::string& path);
/// The same from YAML text; `source` names it in messages, maps are resolved against `base_dir`.
Scenario parse_scenario(const std::string& yaml_text, const std::string& source = "<string>",
                        const std::string& base_dir = ".");

}  // namespace hyperspring::io
