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

/// A path method as scenario files, profiles and the CLI name it. The built-in ones: the
/// paper's (hyperelliptic), the compression-spring baseline, none, the adaptive correction and
/// se2_replan (no correction: an SE(2) replan of the carried system on the sensed occupancy
/// whenever the tracked path is blocked); then every registered plug-in obstacle model, by its
/// own name, with its model.
struct MethodInfo {
  std::string name;                   ///< as scenario files, profiles and the CLI write it
  std::string model;                  ///< the optimiser's obstacle model (a registered name)
  std::vector<std::string> sections;  ///< the `method:` coefficient sections a profile for it may give
  bool replans = false;               ///< replanning.every_replan (se2_replan)
};
/// Every method, in the order messages list them (the built-ins, then the plug-in models).
std::vector<MethodInfo> method_table();
/// The methods' names, in method_table() order.
std::vector<std::string> method_names();
/// The row named `name`; throws ScenarioError listing the names otherwise.
MethodInfo method_info(const std::string& name);
/// The first method whose model is `model` (hyperelliptic, baseline for compression_spring, a
/// plug-in's own); throws ScenarioError listing the models otherwise.
MethodInfo method_for_model(const std::string& model);

/// The outcome the scenario's author claims for one method (asserted by the tests).
struct Expected {
  std::optional<bool> collided;                 ///< closed-loop run: any collision
  std::optional<bool> reached_goal;             ///< closed-loop run: reached the goal
  std::optional<bool> optimize_collision_free;  ///< optimiser alone, certified
  std::string note;
};

/// `path.planner`: A* (plan_path) on a rasterised prior map, or (type se2) the SE(2) planner
/// of the object and both robots on the prior map's exact obstacles.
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

/// `realistic:` overrides: localisation drift and laser noise a user meets. The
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
  std::string method = "hyperelliptic";  ///< method.default (a method_names() entry)
  std::string profile_file;  ///< method.profile's absolute path, or the CLI's --profile ("" if none)
  std::optional<PathPlannerSpec> planner;
  double path_spacing = 0.0;  ///< path.spacing [m]; > 0: build_scene sets scene.path_points from the path's length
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
  /// The complete Scene for `method` (a method_names() entry), with the planner's waypoints
  /// (or `waypoints` when given), with `quick` the quick overrides and with `realistic` the
  /// realistic ones applied; validated (a ScenarioError "<file>: scene: ..." when
  /// Scene::validate fails).
  Scene build_scene(const std::string& method, bool quick = false) const { return build_scene(method, quick, waypoints()); }
  Scene build_scene(const std::string& method, bool quick, const RowMatrixX2d& waypoints, bool realistic = false) const;
};

/// Reads and validates a scenario file (maps relative to it). Throws ScenarioError.
Scenario load_scenario(const std::string& path);
/// The same from YAML text; `source` names it in messages, maps are resolved against `base_dir`.
Scenario parse_scenario(const std::string& yaml_text, const std::string& source = "<string>",
                        const std::string& base_dir = ".");

}  // namespace hyperspring::io
