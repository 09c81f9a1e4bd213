// The angular (θ) step of Eq. 9 and the push step of Eq. 7's F term: how robot 2's
// springs and the two robots' push shares move (P_i, θ_i). Private, inline.
#pragma once

#include <algorithm>

#include "method/spring_terms.hpp"

namespace hyperspring::detail {

/// The parameters both steps use.
struct StepLimits {
  double k = 3.0;           ///< spring constant
  double C = 1.0;           ///< robot distance [m]
  double lambda = 3e-3;     ///< Levenberg term λ = levenberg·k
  double max_step = 0.05;   ///< bound on |ΔP| [m]
  double max_dtheta = 0.1;  ///< bound on |Δθ| [rad]
};

/// Eq. 9 at robot 1's point P with heading e0 = e(θ): Newton on robot 2's springs
/// U_Q(θ) to neighbours Qm, Qp (rest lengths l0m, l0p), or a bounded gradient step
/// where U'' ≤ λC²; |Δθ| ≤ max_dtheta.
inline double theta_step(const StepLimits& s, const Vector2d& P, const Vector2d& e0, const Vector2d& Qm, double l0m,
                         const Vector2d& Qp, double l0p) {
  double d1 = 0.0, d2 = 0.0;
  add_angular_spring(s.k, s.C, P, e0, Qm, l0m, &d1, &d2);
  add_angular_spring(s.k, s.C, P, e0, Qp, l0p, &d1, &d2);
  const double curvature_floor = s.lambda * s.C * s.C;
  const double dth = d2 > curvature_floor ? -d1 / d2 : -d1 / (s.k * s.C * s.C);
  return std::clamp(dth, -s.max_dtheta, s.max_dtheta);
}

/// Eq. 7's push: robot 1's share f1 (bounded by max_step) moves P; robot 2's share
/// f2 turns θ along Q's circle by f2·t/C (bounded by max_dtheta), t = e(θ)⊥ at the
/// heading e1 the push was evaluated at (method.md).
inline void apply_push(const StepLimits& s, Vector2d f1, const Vector2d& f2, const Vector2d& e1, Vector2d* P,
                       double* theta) {
  if (f1.norm() > s.max_step) f1 *= s.max_step / f1.norm();
  const Vector2d t(-e1.y(), e1.x());
  const double dth_push = std::clamp(f2.dot(t) / s.C, -s.max_dtheta, s.max_dtheta);
  *P += f1;
  *theta += dth_push;
}

}  // namespace hyperspring::detail
