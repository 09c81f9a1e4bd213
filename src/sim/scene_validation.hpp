// Scene::validate with the settings sections named as given (the scenario loader
// names `quick:` overrides "quick.laser", ...), and the obstacle-set rules alone
// (so the loader can name a set by its file key path). Private.
#pragma once

#include <string>

#include "hyperspring/sim/scene.hpp"

namespace hyperspring::detail {

/// Key paths of a scene's settings sections in messages (the defaults are a scenario file's).
struct SceneKeys {
  std::string laser = "sensor.laser";
  std::string optimizer = "method.optimizer";
  std::string controller = "controller";
  std::string simulation = "simulation";
};

/// Scene::validate is validate_scene(scene, SceneKeys{}).
void validate_scene(const Scene& scene, const SceneKeys& keys);
/// The rules for one obstacle set, named `name` ("obstacles", "prior_map.added").
/// Faults and safety settings (fault_validation.cpp).
void validate_faults(const Scene& scene);
/// Movers and speed and separation monitoring (mover_validation.cpp).
void validate_movers(const Scene& scene);
void validate_obstacle_set(const ObstacleSet& set, const std::string& name);

}  // namespace hyperspring::detail
