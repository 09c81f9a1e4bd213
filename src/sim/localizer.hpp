// Private: the localisation seam. A Localizer owns how each robot's
// believed pose comes about. The simulator asks it for believed poses, tells it how
// far each robot travelled after every control period, and offers it a chance to
// correct itself at every control step (the model decides its own rate).
//   open_loop_drift  today's odometry: believed = true + OdometryDrift error
//   map_correction   the same odometry, registered against the prior map from the
//                    robot's own scan (map_matcher.hpp) at localization.correction_rate
//   ekf              the same odometry and registration weighed by an SE(2) EKF with
//                    χ² gating and scan-to-scan laser odometry (ekf_localizer.cpp)
// A new model is one class derived from Localizer and one registration line: in localizer.cpp
// for a built-in, register_localizer({name, doc, make}) in its own file for a plug-in.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "hyperspring/sim/scene.hpp"
#include "hyperspring/sim/simulator.hpp"
#include "hyperspring/types.hpp"
#include "sim/localizer_registry.hpp"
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
  long gated = 0;                 ///< ekf: directions of accepted registrations rejected by the χ² gate
  long unobserved = 0;            ///< ekf: directions of accepted registrations left to odometry
  long laser_odometry = 0;        ///< ekf: scan-to-scan motions fused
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
  /// Covariance of robot i's believed pose in (x [m], y [m], θ [rad]); models that track
  /// only the position report diag(variance, variance, 0).
  virtual Eigen::Matrix3d covariance(int robot) const {
    const double v = variance(robot);
    return Eigen::Vector3d(v, v, 0.0).asDiagonal();
  }
};

/// σ_x, σ_y, σ_θ of robot 1, then robot 2 (square roots of the covariances' diagonals).
std::array<double, 6> localization_std(const Localizer& localizer);
/// The localisation counters and the final covariance into the result.
void report_localization(const Localizer& localizer, SimulationResult& result);

/// The registration scan: returns of every stride-th beam of `laser` from the true `pose`, in the
/// sensor frame (x forward), with the laser's dropouts and noise drawn from `rng`.
std::vector<Vector2d> registration_scan(const Box2dWorld& world, const LaserSettings& laser, int stride,
                                        const Pose2& pose, std::mt19937_64& rng);

/// A plug-in localiser: its name (localization.model), a one-line doc and its factory.
struct LocalizerEntry {
  std::string name;
  std::string doc;
  std::unique_ptr<Localizer> (*make)(const Scene&);
};
/// Adds a plug-in localiser (its name and doc to localizer_infos(), its factory here);
/// std::invalid_argument for a taken or empty name or a missing factory.
void register_localizer(const LocalizerEntry& entry);

/// The model named by scene.localization.model (streams drift_robot1/2 and, for the
/// correcting models, correction_robot1/2 of scene.seed). While both drift σ are zero the
/// odometry is exact and every model is the open-loop one: there is nothing to correct.
std::unique_ptr<Localizer> make_localizer(const Scene& scene);

/// Open-loop drift only (the paper's setting: no correction from the map).
std::unique_ptr<Localizer> make_open_loop_localizer(const Scene& scene);
/// Odometry + scan-to-prior-map registration (map_correction_localizer.cpp).
std::unique_ptr<Localizer> make_map_correction_localizer(const Scene& scene);
/// Odometry + registration weighed by an SE(2) EKF, gated, with laser odometry (ekf_localizer.cpp).
std::unique_ptr<Localizer> make_ekf_localizer(const Scene& scene);

}  // namespace hyperspring::detail
