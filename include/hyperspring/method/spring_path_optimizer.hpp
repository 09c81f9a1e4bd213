// The virtual-spring path optimiser of the paper (Eqs. 6–9) with the
// hyperelliptic repulsion (Eqs. 1–5), and the baseline it improves on
// (Motoyashiki et al.'s shape-blind compression springs). Robot 1's pathway
// points P_i are corrected by safeguarded Newton steps on their pre- and
// post-springs plus robot 1's share of the push; robot 2 follows at the fixed
// distance C, Q_i = P_i + C(cos θ_i, sin θ_i) (Eq. 8), θ_i corrected by a 1-D
// Newton step on robot 2's springs plus robot 2's share of the push (Eq. 9).
// Units: metres and radians; energies in m² (k is non-dimensional).
// Every choice the paper leaves open follows ../docs/method.md.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hyperspring/method/adaptive_settings.hpp"
#include "hyperspring/method/hyperelliptic_potential.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring {

/// What pushes the pathway points away from obstacle points.
enum class ObstacleModel {
  hyperelliptic,       ///< the paper's method: the object's hyperelliptic potential (Eqs. 1–5)
  compression_spring,  ///< the baseline: each robot point pushed by k_c(r0 − r) from points within r0
  none,                ///< springs only (the preplanned path, smoothed)
  adaptive,            ///< adapted coefficients, self-check, escalation (AdaptiveSettings)
};

/// The obstacle model a settings object selects: a registered model's name
/// (obstacle_model_names(), plug-ins included). A built-in may be given by its enum value.
class ModelChoice {
 public:
  ModelChoice() : ModelChoice(ObstacleModel::hyperelliptic) {}
  ModelChoice(ObstacleModel model)  // NOLINT(google-explicit-constructor): a built-in by value
      : name_(kBuiltinNames[static_cast<int>(model)]) {}
  ModelChoice(std::string name) : name_(std::move(name)) {}  // NOLINT(google-explicit-constructor)
  ModelChoice(const char* name) : name_(name) {}             // NOLINT(google-explicit-constructor)
  const std::string& name() const { return name_; }
  friend bool operator==(const ModelChoice& a, const ModelChoice& b) { return a.name_ == b.name_; }
  friend bool operator!=(const ModelChoice& a, const ModelChoice& b) { return a.name_ != b.name_; }

 private:
  /// The registry names of the ObstacleModel values, in enum order (each model's kName).
  static constexpr const char* kBuiltinNames[] = {"hyperelliptic", "compression_spring", "none", "adaptive"};
  std::string name_;
};

/// "30 pathway points, 30 iterations per pathway point" read two ways.
enum class IterationOrder {
  point_major,  ///< all iterations on point i, then on point i + 1
  sweep_major,  ///< `iterations` Gauss–Seidel sweeps, each updating every interior point once
};

/// Most iterations a settings object accepts (a typo such as 2³¹ − 1 would run for days).
inline constexpr int kMaxOptimizerIterations = 100'000;

struct OptimizerSettings {
  double k = 3.0;              ///< spring constant k_i (Eq. 6), > 0. Non-dimensional: U = ½k(l − l0)² [m²]
  int iterations = 30;         ///< Newton iterations per pathway point (Sec. IV-A), in [1, kMaxOptimizerIterations]
  IterationOrder order = IterationOrder::sweep_major;
  /// The obstacle model, by registered name (plug-ins included); files give it as method.default.
  ModelChoice model = ObstacleModel::hyperelliptic;
  /// Levenberg term added to the 2×2 spring Hessian, relative to k (λ = levenberg·k), > 0.
  double levenberg = 1e-3;
  double max_step = 0.05;      ///< bound on |ΔP| of one update [m], > 0
  double max_dtheta = 0.1;     ///< bound on |Δθ| of one update [rad], > 0
  /// An update counts as converged when the largest move in a sweep is below this [m], ≥ 0.
  double tolerance = 1e-6;
  /// Baseline (compression_spring): influence radius r0 [m] > 0 and spring constant k_c
  /// (non-dimensional: push = k_c(r0 − r) [m]) ≥ 0.
  double baseline_radius = 0.6;
  double baseline_k = 0.05;
  /// Coefficients of a plug-in model, by name; each model lists the names it accepts and
  /// validates their values. The built-in models take none (their fields are above).
  std::map<std::string, double> model_parameters;
  /// The `adaptive` method's settings (read by it only; docs/method.md).
  AdaptiveSettings adaptive;
};

struct OptimizerResult {
  RowMatrixX2d P;          ///< N×2 robot 1's pathway points [m]
  RowMatrixX2d Q;          ///< N×2 robot 2's pathway points, Q_i = P_i + C(cos θ_i, sin θ_i) [m]
  VectorXd theta;          ///< N object headings, continuous [rad]
  PoseMatrix object_poses; ///< N×3 object centre and heading, centre = P_i − s1(cos θ_i, sin θ_i)
  /// N×2 final normalised push on the object at each pose, world frame [m], as the
  /// model defines it: hyperelliptic the potential's net push; compression_spring the
  /// sum of both robots' spring pushes; none zero.
  RowMatrixX2d repulsion;
  /// N smallest distance at each final pose (+inf if none in range): hyperelliptic
  /// the pseudo-distance d; compression_spring the distance r [m] of the closest
  /// compressed spring (r ≤ r0); none +inf.
  VectorXd min_distance;
  int updates = 0;                 ///< point updates made
  int sweeps = 0;                  ///< sweeps made (point_major: iterations)
  double spring_energy = 0.0;      ///< final Σ U over robot 1's and robot 2's springs [m²]
  double max_move_last_sweep = 0.0;///< largest |ΔP| or C|Δθ| in the last sweep [m]
  bool converged = false;          ///< max_move_last_sweep ≤ tolerance
  /// Most pushing obstacle points at any one final pose: hyperelliptic points with
  /// d ≤ d_min; compression_spring springs in compression (robot 1's plus robot 2's); none 0.
  int active_points = 0;
  double smallest_distance = 0.0;  ///< min over min_distance (+inf if no point is in range)
  /// `adaptive` only (empty otherwise): every attempt made, in order; the result is
  /// attempts[certified_attempt] if one certified, else the attempt with the best clearance.
  std::vector<AdaptiveAttempt> attempts;
  int certified_attempt = -1;       ///< index into attempts of the certified one returned, −1 if none
  int returned_attempt = -1;        ///< index into attempts of the one returned, −1 for other methods
  double correction_seconds = 0.0;  ///< `adaptive`: wall time of the whole correction [s]
  /// `adaptive`: the time_budget ended the correction before an attempt certified (between
  /// attempts, or inside one: its sweeps, its certificate or the lattice search cut short)
  bool budget_exhausted = false;
};

class SpringPathOptimizer {
 public:
  /// The potential fixes the object (L, H), supports s1, s2 (C = s2 − s1) and Eqs. 1–5.
  SpringPathOptimizer(const HyperellipticPotential& potential, const OptimizerSettings& settings = {});

  /// Optimises robot 1's pathway points P (N×2, N ≥ 2) with object headings θ (N)
  /// against obstacle points (M×2, M ≥ 0, world frame). Start and goal (P_0,
  /// θ_0, P_{N−1}, θ_{N−1}) are fixed. Rest lengths l0 default to the segment
  /// lengths of the given P and Q; pass them (N−1 each) to keep the preplanned
  /// ones while optimising a corrected path. Re-entrant: const, no shared state.
  OptimizerResult optimize(const PointsRef& P, const Eigen::Ref<const VectorXd>& theta, const PointsRef& obstacles,
                           const std::optional<VectorXd>& rest_lengths_p = std::nullopt,
                           const std::optional<VectorXd>& rest_lengths_q = std::nullopt) const;

  const HyperellipticPotential& potential() const { return potential_; }
  const OptimizerSettings& settings() const { return settings_; }

 private:
  HyperellipticPotential potential_;
  OptimizerSettings settings_;
};

/// Validates settings; throws std::invalid_argument naming the field.
void validate(const OptimizerSettings& settings);

/// The registered obstacle models' names, e.g. "hyperelliptic", "compression_spring", "none".
std::vector<std::string> obstacle_model_names();
/// The registry name of an enum value ("hyperelliptic" for ObstacleModel::hyperelliptic).
const char* obstacle_model_name(ObstacleModel model);
/// The enum value of a registered name; throws std::invalid_argument listing the names,
/// or naming the model when it is a plug-in without an enum value.
ObstacleModel obstacle_model_from_name(const std::string& name);
/// The registry name of the model `settings` select (settings.model.name()).
std::string selected_model_name(const OptimizerSettings& settings);

}  // namespace hyperspring
