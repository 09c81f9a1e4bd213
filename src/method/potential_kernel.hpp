// The hyperelliptic potential's per-point kernel (Eqs. 3–5), private to the
// library: HyperellipticPotential's public API and the optimiser's inner loop both
// evaluate through it. Everything here is inline so that the optimiser's TU
// inlines the kernel into its loops (the hot path of BM_OptimizeDoorway).
// Object-local frame as in hyperspring/method/hyperelliptic_potential.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "hyperspring/method/hyperelliptic_potential.hpp"
#include "method/integer_root.hpp"

namespace hyperspring::detail {

/// r^e by binary exponentiation (e ≥ 1): 5–7 multiplications for e = 19, within a
/// few ulp of std::pow (docs/performance.md).
inline double ipow(double x, int e) {
  double result = 1.0;
  for (;;) {
    if (e & 1) result *= x;
    e >>= 1;
    if (!e) return result;
    x *= x;
  }
}

/// ipow on every lane at once (the same bits as one ipow per lane). E > 0 fixes the
/// exponent at compile time so that the loop unrolls; E = 0 takes it from `e`.
template <int E, class A = Eigen::Array2d>
inline A ipow_lanes(A x, int e) {
  if (E > 0) e = E;
  A result = A::Ones();
  for (;;) {
    if (e & 1) result *= x;
    e >>= 1;
    if (!e) return result;
    x *= x;
  }
}

/// The precomputed constants of one potential and the kernel on them. Built by
/// HyperellipticPotential from validated parameters (s1, s2 resolved).
class PotentialKernel {
 public:
  explicit PotentialKernel(const PotentialParams& resolved);

  /// Returns false, touching nothing, when a cheap bound (max(|x|/a, |y|/b) > 1 + d_min)
  /// proves d > d_min; otherwise writes d and the push (object-local, [m], zero when
  /// d > d_min) and returns true.
  bool push_local(const Vector2d& p, Vector2d* push, double* d) const { return kernel<true>(p, push, d); }
  /// push_local without d: returns true and writes the push exactly when push_local
  /// would return true with d ≤ d_min, bit for bit the same push. For integer 2n it
  /// decides most points by comparing F with (1 + d_max)^2n and (1 + d_min)^2n (with
  /// a 1e-12 margin; the root decides the rest).
  bool push_only_local(const Vector2d& p, Vector2d* push) const { return kernel<false>(p, push, nullptr); }
  /// push_only_local of two points at once (bit 0: the first was pushed, bit 1: the
  /// second), bit for bit the same pushes.
  int push_only_pair(const Vector2d& p0, const Vector2d& p1, Vector2d* push0, Vector2d* push1) const;

  /// d (Eq. 3) in the form the kernel uses (finite for every finite input).
  double distance_at(const Vector2d& p) const;
  /// ∇F/|∇F| (Eq. 5), +y at the centre.
  Vector2d unit_gradient_at(const Vector2d& p) const;
  /// Eq. 4 without the NaN check (NaN gives 0).
  double magnitude(double d) const {
    if (d < d_max_) return B_ / (d_max_ * d_max_ * d_max_);
    if (d <= d_min_) return B_ / (d * d * d);
    return 0.0;
  }
  /// Robot 2's lever-rule share of a push at local x (method.md).
  double lever_share_robot2(double x_local) const {
    const double s = std::clamp(x_local, -half_length_, half_length_);
    return (s - s1_) * inv_c_;
  }

  double half_length() const { return half_length_; }
  double d_min() const { return d_min_; }
  double a() const { return a_; }
  double b() const { return b_; }
  Normalization normalization() const { return normalization_; }

 private:
  // Two evaluations of d and ∇F, with u = x/a, v = y/b (taken as x·(1/a), y·(1/b)),
  // m = max(|u|, |v|) and, for integer 2n, p_u = |u|^(2n−1), p_v = |v|^(2n−1):
  //  * direct, for integer 2n and direct_min_m_ ≤ m ≤ 1 + d_min: F = p_u|u| + p_v|v|,
  //    d = F^(1/2n) − 1, ∇F ∝ (sgn(u) p_u/a, sgn(v) p_v/b). In that range F is at most
  //    2(1 + d_min)^2n and |∇F|² at most 2((1 + d_min)^(2n−1)/min(a, b))², both
  //    checked below 1e290, and direct_min_m_ keeps F and |∇F|² above 1e-280, so
  //    nothing overflows and the larger term is a normal number. No division but the
  //    last; the root is IntegerRoot (within 3 ulp, about 4× cheaper than std::pow).
  //  * scaled (method.md), everywhere else: r = min/m ∈ [0, 1], d = m(1 + r^2n)^(1/2n) − 1,
  //    ∇F ∝ the same with the larger ratio replaced by exactly 1: finite for every input.
  double distance_scaled(double m, double r) const { return m * std::pow(1.0 + pow_2n(r), inv_two_n_) - 1.0; }
  Vector2d unit_gradient_scaled(double u, double v, bool u_is_max, double r) const;
  bool direct(double m) const { return m >= direct_min_m_ && m <= cutoff_m_; }
  template <bool kNeedDistance>
  bool kernel(const Vector2d& p, Vector2d* push, double* d) const;
  bool kernel_scaled(double u, double v, double au, double av, double m, Vector2d* push, double* d) const;
  // The direct form's magnitude from F: |push| = num/den before ∇F is normalised.
  // False when d > d_min (no push). With d, the root is always taken and d written;
  // without, F's thresholds skip it where they decide.
  bool direct_magnitude(double F, double* num, double* den, double* d) const;
  /// Every lane of x to the power 2n − 1 for the direct form; common 2n unrolled.
  template <class A>
  A direct_powers(const A& x) const {
    switch (int_e_) {
      case 19: return ipow_lanes<19, A>(x, 0);  // n = 10, the paper's
      case 3: return ipow_lanes<3, A>(x, 0);
      case 5: return ipow_lanes<5, A>(x, 0);
      case 7: return ipow_lanes<7, A>(x, 0);
      case 9: return ipow_lanes<9, A>(x, 0);
      case 11: return ipow_lanes<11, A>(x, 0);
      case 15: return ipow_lanes<15, A>(x, 0);
      case 29: return ipow_lanes<29, A>(x, 0);
      case 39: return ipow_lanes<39, A>(x, 0);
      default: return ipow_lanes<0, A>(x, int_e_);
    }
  }
  double pow_2n(double r) const { return int_e_ > 0 ? ipow(r, int_e_) * r : std::pow(r, two_n_); }
  double pow_2n_minus_1(double r) const { return int_e_ > 0 ? ipow(r, int_e_) : std::pow(r, two_n_ - 1.0); }

  // When 2n is a whole number ≤ kMaxIntegerPower the powers are ipow products.
  static constexpr int kMaxIntegerPower = 128;
  double B_ = 0.02, d_max_ = 1.0, d_min_ = 1.25, half_length_ = 0.5, s1_ = -0.25;
  Normalization normalization_ = Normalization::active;
  double a_ = 0.0, b_ = 0.0;
  double two_n_ = 20.0;
  double cutoff_m_ = 2.25;  // 1 + d_min: beyond this scaled max-norm there is no push
  double inv_a_ = 1.0, inv_b_ = 1.0, inv_two_n_ = 0.05, inv_c_ = 1.0;  // 1/a, 1/b, 1/2n, 1/C
  double direct_min_m_ = std::numeric_limits<double>::infinity();  // +inf: direct form off
  IntegerRoot root_2n_{1};  // F^(1/2n) of the direct form (2n when it is on)
  // push_only_local's thresholds on F: below f_inner_ certainly d < d_max, above
  // f_outer_ certainly d > d_min; both 0 (shortcut off) unless 2n is an integer and they are finite.
  double f_inner_ = 0.0, f_outer_ = 0.0;
  double saturated_ = 0.0;  // B/d_max³
  int int_e_ = 19;          // 2n − 1 when 2n is a whole number ≤ kMaxIntegerPower, else 0
};

/// The kernel of a potential (the optimiser's and the accumulator's access to it).
inline const PotentialKernel& kernel_of(const HyperellipticPotential& potential) { return *potential.kernel_; }

// ---- inline kernels -------------------------------------------------------------

template <bool kNeedDistance>
inline bool PotentialKernel::kernel(const Vector2d& p, Vector2d* push, double* d) const {
  const double u = p.x() * inv_a_, v = p.y() * inv_b_;
  const double au = std::abs(u), av = std::abs(v);
  const double m = std::max(au, av);
  if (m > cutoff_m_) return false;  // d ≥ m − 1 > d_min: certainly no push
  if (!(m >= direct_min_m_)) return kernel_scaled(u, v, au, av, m, push, kNeedDistance ? d : nullptr);
  // The direct form (see the members' comment).
  const Eigen::Array2d powers = direct_powers(Eigen::Array2d(au, av));
  const double pu = powers[0], pv = powers[1];
  double num, den;
  if (!direct_magnitude(pu * au + pv * av, &num, &den, kNeedDistance ? d : nullptr)) {
    if (!kNeedDistance) return false;
    *push = Vector2d::Zero();
    return true;
  }
  if (num == 0.0) {
    *push = Vector2d::Zero();
    return true;
  }
  const double gx = std::copysign(pu, u) * inv_a_, gy = std::copysign(pv, v) * inv_b_;
  const double scale = num / (den * std::sqrt(gx * gx + gy * gy));  // |push| / |∇F|, one division
  *push = Vector2d(-scale * gx, -scale * gy);
  return true;
}

inline bool PotentialKernel::direct_magnitude(double F, double* num, double* den, double* d) const {
  *num = saturated_;
  *den = 1.0;
  if (!d && F < f_inner_) return true;  // d < d_max without the root
  if (!d && F > f_outer_) return false;
  const double dist = root_2n_(F) - 1.0;
  if (d) *d = dist;
  if (dist > d_min_) return false;
  if (!(dist < d_max_)) {
    *num = B_;
    *den = dist * dist * dist;
  }
  return true;
}

inline int PotentialKernel::push_only_pair(const Vector2d& p0, const Vector2d& p1, Vector2d* push0,
                                           Vector2d* push1) const {
  // kernel<false> on two points, lane by lane the same operations.
  const Eigen::Array4d inv(inv_a_, inv_b_, inv_a_, inv_b_);
  const Eigen::Array4d uv = Eigen::Array4d(p0.x(), p0.y(), p1.x(), p1.y()) * inv;
  const Eigen::Array4d au = uv.abs();
  if (!direct(std::max(au[0], au[1])) || !direct(std::max(au[2], au[3])))
    return int(push_only_local(p0, push0)) | (int(push_only_local(p1, push1)) << 1);
  const Eigen::Array4d pw = direct_powers(au);
  double num[2], den[2];
  const bool ok[2] = {direct_magnitude(pw[0] * au[0] + pw[1] * au[1], &num[0], &den[0], nullptr),
                      direct_magnitude(pw[2] * au[2] + pw[3] * au[3], &num[1], &den[1], nullptr)};
  if (!ok[0] && !ok[1]) return 0;
  const Eigen::Array4d g(std::copysign(pw[0], uv[0]), std::copysign(pw[1], uv[1]), std::copysign(pw[2], uv[2]),
                         std::copysign(pw[3], uv[3]));
  const Eigen::Array4d gs = g * inv;
  const Eigen::Array4d g2 = gs * gs;
  const Eigen::Array2d norm = Eigen::Array2d(g2[0] + g2[1], g2[2] + g2[3]).sqrt();
  const Eigen::Array2d scale = Eigen::Array2d(num[0], num[1]) / (Eigen::Array2d(den[0], den[1]) * norm);
  if (ok[0]) *push0 = num[0] == 0.0 ? Vector2d::Zero() : Vector2d(-scale[0] * gs[0], -scale[0] * gs[1]);
  if (ok[1]) *push1 = num[1] == 0.0 ? Vector2d::Zero() : Vector2d(-scale[1] * gs[2], -scale[1] * gs[3]);
  return int(ok[0]) | (int(ok[1]) << 1);
}

}  // namespace hyperspring::detail
