// The optimiser's driver loop, a template on the obstacle model (obstacle_model.hpp):
// one update of interior point i is
//   1. Newton step on robot 1's springs (Eq. 7) with the safeguarded Hessian,
//      then a 1-D Newton step on robot 2's springs for θ_i (Eq. 9) at the new P_i;
//      the pair is backtracked until the local spring energy does not rise;
//   2. the model's push at (P_i, θ_i), split by the lever rule: robot 1's share
//      moves P_i, robot 2's share turns θ_i along Q's circle.
// Sweeps repeat the updates (sweep- or point-major); the result's diagnostics are
// the model's. Private.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>

#include "hyperspring/cancellation.hpp"
#include "hyperspring/geometry/path_utils.hpp"
#include "common/validation.hpp"

#include "method/angular_step.hpp"
#include "method/obstacle_model.hpp"
#include "method/path_state.hpp"

namespace hyperspring::detail {

/// Everything one optimize() call was given (inputs already checked).
struct OptimizeCall {
  const HyperellipticPotential& potential;
  const OptimizerSettings& settings;
  const PointsRef& P;
  const Eigen::Ref<const VectorXd>& theta;
  const PointsRef& obstacles;
  const std::optional<VectorXd>& rest_p;
  const std::optional<VectorXd>& rest_q;
};

/// Whether a model adds a step of its own after the push (`bend`, models/adaptive.hpp);
/// the built-in models do not, so their loops are unchanged.
template <class M, class = void>
struct ModelBends : std::false_type {};
template <class M>
struct ModelBends<M, std::void_t<decltype(&M::bend)>> : std::true_type {};
/// Whether a model looks at the path after each sweep and may end the sweeps
/// (`checkpoint`, models/adaptive.hpp: the adaptive self-check); the others do not.
template <class M, class = void>
struct ModelChecks : std::false_type {};
template <class M>
struct ModelChecks<M, std::void_t<decltype(&M::checkpoint)>> : std::true_type {};

template <class Model>
class Driver {
 public:
  Driver(const OptimizeCall& call, Model& model)
      : s_(call.settings), model_(model), w_(call.P, call.theta, call.potential.robot_distance(), call.rest_p, call.rest_q) {
    lim_.k = s_.k;
    lim_.C = call.potential.robot_distance();
    lim_.lambda = s_.levenberg * s_.k;
    lim_.max_step = s_.max_step;
    lim_.max_dtheta = s_.max_dtheta;
    s1_ = call.potential.s1();
  }

  /// One update of interior point i; returns the move max(|ΔP|, C|Δθ|) [m].
  double update(Eigen::Index i) {
    const double k = lim_.k, C = lim_.C;
    const Vector2d P0 = w_.point(i);
    const double th0 = w_.theta[i];
    const Vector2d dP = spring_step(k, lim_.lambda, lim_.max_step, P0, w_.point(i - 1), w_.l0p[i - 1],
                                    w_.point(i + 1), w_.l0p[i]);
    const double dth = theta_step(lim_, P0 + dP, w_.E[i], w_.Qc[i - 1], w_.l0q[i - 1], w_.Qc[i + 1], w_.l0q[i]);
    // Backtrack the spring step until the local spring energy does not rise.
    const double u0 = w_.local_energy(k, i, P0, w_.Qc[i]);
    double alpha = 1.0;
    int halvings = 0;
    Vector2d e1;  // e(th1), from the accepted trial
    while (w_.local_energy_at(k, i, P0 + alpha * dP, th0 + alpha * dth, &e1) > u0) {
      if (++halvings > 30) {
        alpha = 0.0;
        e1 = heading_vector(th0 + alpha * dth);
        break;
      }
      alpha *= 0.5;
    }
    Vector2d P1 = P0 + alpha * dP;
    double th1 = th0 + alpha * dth;
    const double th_accepted = th1;
    if constexpr (Model::kPushes) {  // Eq. 7's F term; robot 2's share along its circle (method.md)
      const PushShares f = model_.push(i, P1, e1);
      apply_push(lim_, f.robot1, f.robot2, e1, &P1, &th1);
    }
    if constexpr (ModelBends<Model>::value) model_.bend(w_, i, lim_, &P1, &th1);
    // Reuse e(th1) when the push did not change th1's bits.
    if (th1 != th_accepted) e1 = heading_vector(th1);
    w_.set(i, P1, th1, e1);
    ++updates_;
    return std::max((P1 - P0).norm(), C * std::abs(th1 - th0));
  }

  /// The sweeps; returns the last sweep's largest move.
  double sweep_all(int* sweeps) {
    const Eigen::Index N = w_.size();
    double last = 0.0;
    *sweeps = 0;
    if (N <= 2) return last;
    if (s_.order == IterationOrder::sweep_major) {
      for (int sweep = 0; sweep < s_.iterations; ++sweep) {
        double move = 0.0;
        for (Eigen::Index i = 1; i + 1 < N; ++i) {
          poll_cancellation();
          move = std::max(move, update(i));
        }
        ++*sweeps;
        last = move;
        if (move <= s_.tolerance) break;
        if constexpr (ModelChecks<Model>::value)
          if (*sweeps < s_.iterations && model_.checkpoint(w_, *sweeps)) break;
      }
      return last;
    }
    // Point-major: the last "sweep" is the final iteration on each point.
    for (Eigen::Index i = 1; i + 1 < N; ++i) {
      double move = 0.0;
      poll_cancellation();
      for (int it = 0; it < s_.iterations; ++it) {
        move = update(i);
        if (move <= s_.tolerance) break;
      }
      last = std::max(last, move);
    }
    *sweeps = s_.iterations;
    return last;
  }

  OptimizerResult run() {
    OptimizerResult out;
    const double last = sweep_all(&out.sweeps);
    out.updates = updates_;
    unwrap_headings();
    fill_result(&out);
    out.max_move_last_sweep = last;
    out.converged = last <= s_.tolerance;
    check_finite(out);
    return out;
  }

  const PathState& state() const { return w_; }

 private:
  /// Continuous headings on output: where sweeps turned neighbours more than π apart,
  /// later headings are shifted by whole turns (the same poses; the goal heading may
  /// then differ from the input's by 2πk). Without such a jump nothing changes.
  void unwrap_headings() {
    bool jump = false;
    for (Eigen::Index i = 0; i + 1 < w_.size(); ++i) jump = jump || std::abs(w_.theta[i + 1] - w_.theta[i]) > kPi;
    if (jump && w_.theta.allFinite()) w_.theta = unwrap_angles(w_.theta);
  }

  /// A NaN or inf anywhere in what is reported is an error, never a result.
  void check_finite(const OptimizerResult& out) const {
    const char* bad = !out.P.allFinite()              ? "P"
                      : !out.theta.allFinite()        ? "theta"
                      : !out.Q.allFinite()            ? "Q"
                      : !out.repulsion.allFinite()    ? "repulsion"
                      : !std::isfinite(out.spring_energy) ? "spring_energy"
                      : !std::isfinite(out.max_move_last_sweep) ? "max_move_last_sweep"
                      : nullptr;
    if (out.min_distance.hasNaN()) bad = "min_distance";
    if (bad == nullptr) return;
    throw_invalid(std::string("optimize: the result is not finite (") + bad + " after " + std::to_string(out.sweeps) +
                  " sweeps): the settings (k = " + format_value(s_.k) + ", levenberg = " + format_value(s_.levenberg) +
                  ") or the path's scale are outside what double arithmetic represents here");
  }

  void fill_result(OptimizerResult* out) {
    const Eigen::Index N = w_.size();
    out->P = w_.P;
    out->theta = w_.theta;
    out->Q.resize(N, 2);
    out->object_poses.resize(N, 3);
    out->repulsion = RowMatrixX2d::Zero(N, 2);
    out->min_distance.resize(N);
    out->active_points = 0;
    for (Eigen::Index i = 0; i < N; ++i) {
      const Vector2d& e = w_.E[i];
      out->Q.row(i) = w_.Qc[i].transpose();
      const Vector2d c = centre_from_support(w_.point(i), e, s1_);
      out->object_poses.row(i) << c.x(), c.y(), w_.theta[i];
      const PoseDiagnostics r = model_.diagnose(i, w_.point(i), e);
      out->repulsion.row(i) = r.force.transpose();
      out->min_distance[i] = r.min_distance;
      out->active_points = std::max(out->active_points, r.active);
    }
    out->spring_energy = w_.total_energy(lim_.k);
    out->smallest_distance = out->min_distance.minCoeff();
  }

  const OptimizerSettings& s_;
  Model& model_;
  PathState w_;
  StepLimits lim_;
  double s1_ = 0.0;
  int updates_ = 0;
};

/// Builds the model and runs the driver: what a registry entry calls.
template <class Model>
OptimizerResult run_driver(const OptimizeCall& call) {
  Model model(ModelInputs{call.potential, call.settings, call.obstacles, call.P});
  return Driver<Model>(call, model).run();
}
/// run_driver with the model configured before the sweeps (e.g. its checkpoint).
template <class Model, class Configure>
OptimizerResult run_driver(const OptimizeCall& call, Configure&& configure) {
  Model model(ModelInputs{call.potential, call.settings, call.obstacles, call.P});
  configure(model);
  return Driver<Model>(call, model).run();
}

}  // namespace hyperspring::detail
