// Private: the motion models of the movers (docs/movers.md), chosen by name from a registry.
// A model turns a mover's state and what it sees (the formation, the workspace, the true
// obstacles) into its velocity for the next physics step; the mover system integrates it.
// Everything is double; a model's randomness is its own stream, seeded from the scene seed and
// the mover's index, so a run is deterministic for a seed.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/registry.hpp"
#include "hyperspring/geometry/obstacles.hpp"
#include "hyperspring/sim/movers.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring::detail {

/// A mover's true state: position [m], heading [rad], velocity [m/s].
struct MoverState {
  Vector2d position = Vector2d::Zero();
  double heading = 0.0;
  Vector2d velocity = Vector2d::Zero();
};

/// What a mover sees of the world at one step (true geometry).
struct MoverView {
  Pose2 object = Pose2::Zero();  ///< the carried object's pose
  double length = 2.0, width = 0.4;  ///< the object [m]
  std::array<Vector2d, 2> robots{{Vector2d::Zero(), Vector2d::Zero()}};
  double robot_radius = 0.2;  ///< [m]
  Vector2d lower = Vector2d::Zero(), upper = Vector2d::Zero();  ///< the workspace
  const Obstacles* obstacles = nullptr;  ///< the true static obstacles
};

class MotionModel {
 public:
  virtual ~MotionModel() = default;
  /// The velocity [m/s] for the step of `dt` [s] that begins at `time` [s].
  virtual Vector2d velocity(double time, double dt, const MoverState& state, const MoverView& view) = 0;

 protected:
  MotionModel() = default;
  MotionModel(const MotionModel&) = default;
  MotionModel& operator=(const MotionModel&) = default;
};

struct MotionModelEntry {
  std::string name;  ///< what MoverSpec::model names
  std::string doc;   ///< one line
  std::unique_ptr<MotionModel> (*make)(const MoverSpec& spec, std::uint64_t seed);
};

/// Every registered motion model, in registration order (the built-ins first).
const Registry<MotionModelEntry>& motion_model_registry();
/// Adds a motion model (a plug-in: one line in its own file); std::invalid_argument for an
/// empty or taken name or no `make`.
const MotionModelEntry& register_motion_model(MotionModelEntry entry);
/// The entry named `name`; throws std::invalid_argument naming `key` and listing the names.
const MotionModelEntry& find_motion_model(const std::string& name, const std::string& key = "model");

/// Half the diagonal of a box mover, the radius of a person [m].
double mover_bound_radius(const MoverSpec& spec);
/// Signed distance from a mover's exact shape at `state` to the object and both robots [m].
double mover_formation_distance(const MoverSpec& spec, const MoverState& state, const MoverView& view);

}  // namespace hyperspring::detail
