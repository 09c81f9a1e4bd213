// The obstacle-model interface of the optimiser (a compile-time policy: the driver
// is a template on the model, dispatched once per optimize() call through the
// registry, so each model's push inlines into the driver's loop; the measurement
// behind the choice is in docs/obstacle_models.md). A model M supplies:
//
//   static constexpr const char* kName;      // registry key, e.g. "hyperelliptic"
//   static constexpr ObstacleModel kId;      // optional: the public enum value it answers to
//                                            // (a plug-in without one is selected by its name)
//   static constexpr const char* kParameters[] = {"gain", ...};
//                                            // optional: the model_parameters keys it reads
//   static constexpr bool kPushes;           // false: the driver skips the push step
//   static void validate(const OptimizerSettings&);  // its own fields; throws std::invalid_argument
//   explicit M(const ModelInputs&);          // builds its index once per call
//   PushShares push(Eigen::Index i, const Vector2d& P, const Vector2d& e);
//       // robot 1's and robot 2's push [m, world] on pathway point i at robot 1's
//       // point P and heading e = (cos θ, sin θ), during the updates
//   PoseDiagnostics diagnose(Eigen::Index i, const Vector2d& P, const Vector2d& e);
//       // the result's repulsion, active points and min distance at a final pose
//
// and registers itself with one line in model_registry.cpp.
#pragma once

#include <limits>

#include "hyperspring/method/spring_path_optimizer.hpp"

namespace hyperspring::detail {

/// What a model is built from, once per optimize() call.
struct ModelInputs {
  const HyperellipticPotential& potential;
  const OptimizerSettings& settings;
  const PointsRef& obstacles;  ///< M×2, world frame
  const PointsRef& P;          ///< the initial robot 1's points (N×2), for the reachable window
};

/// Pushes of one update, world frame [m]: robot 1's share moves P, robot 2's turns θ.
struct PushShares {
  Vector2d robot1 = Vector2d::Zero();
  Vector2d robot2 = Vector2d::Zero();
};

/// The result's diagnostics at one final pose, as the model defines them.
struct PoseDiagnostics {
  Vector2d force = Vector2d::Zero();  ///< normalised net push on the object, world frame [m]
  int active = 0;                     ///< obstacle points (or springs) pushing
  double min_distance = std::numeric_limits<double>::infinity();  ///< the model's distance; +inf if none in range
};

}  // namespace hyperspring::detail
