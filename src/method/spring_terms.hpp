// The spring terms of the optimiser (Eqs. 6, 7, 9): energy, gradient and
// safeguarded Hessian of one spring on robot 1's point P, the first and second
// θ-derivatives of one spring on robot 2's point Q(θ) = P + C e(θ) (Eq. 8), and
// robot 1's safeguarded Newton step. Private; every function is inline (the
// driver's inner loop) and tested against finite differences
// (cpp_tests/method/test_spring_terms.cpp).
#pragma once

#include <algorithm>
#include <cmath>

#include "hyperspring/formation.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring::detail {

// Below this length a spring has no direction: it contributes no gradient and
// an isotropic stiffness k (method.md: coincident points must not divide by zero).
constexpr double kTinyLength = 1e-12;

/// ½k(|X − R| − l0)² [m²].
inline double spring_energy(double k, const Vector2d& X, const Vector2d& R, double l0) {
  const double e = (X - R).norm() - l0;
  return 0.5 * k * e * e;
}

/// Adds one spring's gradient k(l − l0)u and safeguarded Hessian
/// k[uuᵀ + max(0, 1 − l0/l)(I − uuᵀ)] at X (neighbour R, rest length l0). The
/// transverse term is the exact Hessian's where l ≥ l0 and clipped to 0 below.
inline void add_spring(double k, const Vector2d& X, const Vector2d& R, double l0, Vector2d* g, Matrix2d* H) {
  const Vector2d diff = X - R;
  const double l = diff.norm();
  if (l < kTinyLength) {
    *H += k * Matrix2d::Identity();
    return;
  }
  const double inv_l = 1.0 / l;
  const Vector2d u = diff * inv_l;
  *g += k * (l - l0) * u;
  const Matrix2d uu = u * u.transpose();
  const double transverse = std::max(0.0, 1.0 - l0 * inv_l);
  *H += k * (uu + transverse * (Matrix2d::Identity() - uu));
}

// Deliberately written side by side with add_spring above: the same spring ½k(l − l0)², its
// derivatives in the point X there and in the heading θ here, each kept as the formula it states.
/// Adds U'(θ) to *d1 and U''(θ) to *d2 of one spring ½k(l − l0)² between
/// Q(θ) = P + C e(θ) and R, at the θ with e = e(θ) = (cos θ, sin θ).
inline void add_angular_spring(double k, double C, const Vector2d& P, const Vector2d& e, const Vector2d& R, double l0,
                               double* d1, double* d2) {
  const Vector2d dQ(-C * e.y(), C * e.x());  // dQ/dθ = C t
  const Vector2d Q = support_point(P, e, C);  // Eq. 8
  const Vector2d diff = Q - R;
  const double l = diff.norm();
  if (l < kTinyLength) {
    *d2 += k * C * C;
    return;
  }
  const double inv_l = 1.0 / l;
  const Vector2d u = diff * inv_l;
  const double ldot = u.dot(dQ);                                     // dl/dθ
  const double lddot = (C * C - ldot * ldot) * inv_l - C * u.dot(e);  // d²l/dθ², with d²Q/dθ² = −C e
  *d1 += k * (l - l0) * ldot;
  *d2 += k * (ldot * ldot + (l - l0) * lddot);
}

/// Robot 1's spring step of Eq. 7 at P0 between neighbours Pm and Pp (rest lengths
/// l0m, l0p): ΔP = −H⁻¹∇U with the safeguarded Hessian plus λI, |ΔP| ≤ max_step.
inline Vector2d spring_step(double k, double lambda, double max_step, const Vector2d& P0, const Vector2d& Pm,
                            double l0m, const Vector2d& Pp, double l0p) {
  Vector2d g = Vector2d::Zero();
  Matrix2d H = lambda * Matrix2d::Identity();
  add_spring(k, P0, Pm, l0m, &g, &H);
  add_spring(k, P0, Pp, l0p, &g, &H);
  // H is symmetric positive definite with eigenvalues ≥ λ > 0: solve in closed form.
  const double det = H(0, 0) * H(1, 1) - H(0, 1) * H(1, 0);
  Vector2d dP(-(H(1, 1) * g.x() - H(0, 1) * g.y()) / det, -(H(0, 0) * g.y() - H(1, 0) * g.x()) / det);
  if (dP.norm() > max_step) dP *= max_step / dP.norm();
  return dP;
}

}  // namespace hyperspring::detail
