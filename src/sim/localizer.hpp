// Private: the localisation seam. A Localizer owns how each robot's
// believed pose comes about. The simulator asks it for believed poses, tells it how
// far each robot travelled after every control period, and offers it a chance to
// correct itself at every control step (the model decides its own rate).
//   open_loop_drift  today's odometry: believed = true + OdometryDrift error
//   map_correction   the same odometry, registered against the prior map from the
//                    robot's own scan (map_matcher.hpp) at localization.correction_rate
// A new model is one class derived from Localizer and one registration line,
// register_localizer({name, {}, parameters, doc, &make}) (localizer_registry.hpp),
// in its own file.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "hyperspring/sim/scene.hpp"
#include "hyperspring/types.hpp"
#include "sim/box2d_world.hpp"
#include "sim/odometry.hpp"

namespace hyperspring::detail {

/// Counts of registrations (both robots together).
struct LocalizationStats {
  long corrections = 0;           ///< registrations accepted
  long rejected_few_points = 0;   ///< too few matched returns: odometry kept
  long rejected_map_mismatch = 0; ///< the map disagrees with the scan around the robot: odometry kept
  long rejected_degenerate = 0;   ///< nothing observable: odometry kept
  long partial = 0;               ///< accepted, but some direction unobserved (kept from odometry)
  long rejected() const { return rejected_few_points + rejected_map_mismatch + rejected_degenerate; }
};

class Localizer {
 public:
  virtual ~Localizer() = default;
  virtual const char* name() const = 0;
  /// Believed pose of robot i (0 or 1) given its true pose.
  virtual Pose2 believed(int robot, const Pose2& true_pose) const = 0;
  /// After a control period: robot i travelled distance[i] [m] (≥ 0).
  virtual void advance(const std::array<double, 2>& distance) = 0;
  /// At control step `step` (before the replan): corrects if due. Returns whether any
  /// believed pose changed; `rejected` gets how many robots' corrections were rejected.
  virtual bool correct(long step, const Box2dWorld& world, const std::array<Pose2, 2>& truth, int* rejected) = 0;
  virtual const LocalizationStats& stats() const = 0;
  /// Variance of robot i's believed position per axis [m²], as the model knows it
  /// (σ_xy² × distance since the last accepted registration, plus the registration's own).
  virtual double variance(int robot) const = 0;
};

/// The model of scene.localization.model (streams drift_robot1/2 and, for map
/// correction, correction_robot1/2 of scene.seed). `control_rate` [Hz] sets the
/// correction period in control steps.
std::unique_ptr<Localizer> make_localizer(const Scene& scene);

/// Open-loop drift only (the paper's setting, and the behaviour before issue 17).
std::unique_ptr<Localizer> make_open_loop_localizer(const Scene& scene);
/// Odometry + scan-to-prior-map registration (map_correction_localizer.cpp).
std::unique_ptr<Localizer> make_map_correction_localizer(const Scene& scene);

}  // namespace hyperspring::detail
