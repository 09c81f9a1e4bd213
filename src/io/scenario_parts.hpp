// Private parts of the scenario loader, one job each: the flat settings sections
// (scenario_sections.cpp), the obstacle sets and the prior map (scenario_obstacles.cpp),
// the top level (scenario_loader.cpp).
#pragma once

#include <string>
#include <vector>

#include "hyperspring/io/scenario.hpp"
#include "io/yaml_reader.hpp"

namespace hyperspring::io::detail {

// Flat sections: unknown keys are errors; each given key is checked and set, the others keep
// the struct's value (the C++ default, or the base scene's for quick overrides). `given`
// receives the keys the file gave.
void read_workspace(const Reader& r, const YAML::Node& v, const std::string& path, Workspace* out);
void read_object(const Reader& r, const YAML::Node& v, const std::string& path, ObjectSpec* out);
void read_robot(const Reader& r, const YAML::Node& v, const std::string& path, RobotSpec* out);
void read_localization(const Reader& r, const YAML::Node& v, const std::string& path, LocalizationSettings* out);
void read_controller(const Reader& r, const YAML::Node& v, const std::string& path, ControllerSettings* out,
                     std::vector<std::string>* given = nullptr);
void read_simulation(const Reader& r, const YAML::Node& v, const std::string& path, SimulationSettings* out,
                     std::vector<std::string>* given = nullptr);
void read_laser(const Reader& r, const YAML::Node& v, const std::string& path, LaserSettings* out,
                std::vector<std::string>* given = nullptr);
void read_potential(const Reader& r, const YAML::Node& v, const std::string& path, PotentialParams* out);
/// `method.optimizer` keys (k, iterations, order, levenberg, max_step, max_dtheta, tolerance).
void read_optimizer(const Reader& r, const YAML::Node& v, const std::string& path, OptimizerSettings* out,
                    std::vector<std::string>* given = nullptr);
/// `method.baseline` keys (radius, k) into optimizer.baseline_radius, baseline_k.
void read_baseline(const Reader& r, const YAML::Node& v, const std::string& path, OptimizerSettings* out);

/// `method.adaptive` (or a profile's `coefficients.adaptive`): types only; unknown keys are errors.
/// With `allow_profiles` (scenario files) also `profiles:`, a list of hyperelliptic profile files
/// (relative to the file) that fill AdaptiveSettings::candidates.
void read_adaptive(const Reader& r, const YAML::Node& v, const std::string& path, AdaptiveSettings* out,
                   std::vector<std::string>* given = nullptr, bool allow_profiles = false);
/// Copies the field named `key` (a declared key of `adaptive:`); false when there is none.
bool copy_adaptive_key(const AdaptiveSettings& from, const std::string& key, AdaptiveSettings* to);

/// `faults:` (a list) and `safety:` (scenario_faults.cpp).
void read_faults(const Reader& r, const YAML::Node& v, std::vector<FaultSpec>* out);
void read_safety(const Reader& r, const YAML::Node& v, SafetySettings* out);
/// `obstacles.movers` (a list of MoverSpec) and the `separation:` section (scenario_movers.cpp).
void read_movers(const Reader& r, const YAML::Node& v, std::vector<MoverSpec>* out);
void read_separation(const Reader& r, const YAML::Node& v, SeparationSettings* out);
void read_mover_tracking(const Reader& r, const YAML::Node& v, MoverTrackingSettings* out);

/// An obstacle set (boxes, circles, polygons, maps, unknown_is_occupied); maps are loaded.
void read_obstacle_set(const Reader& r, const YAML::Node& v, const std::string& path, ObstacleSet* out,
                       std::vector<MapSource>* maps);
/// `obstacles.maps[i].grid`: a ROS nav_msgs/OccupancyGrid given inline (scenario_grid.cpp).
OccupancyGrid read_inline_grid(const Reader& r, const YAML::Node& v, const std::string& path);
/// `prior_map`: a separate set, or moved / missing / added relative to the truth.
void read_prior_map(const Reader& r, const YAML::Node& v, const ObstacleSet& truth,
                    const std::vector<MapSource>& truth_maps, ObstacleSet* out, std::vector<MapSource>* maps);

}  // namespace hyperspring::io::detail
