// The hyperelliptic potential of the paper (Eqs. 1–5): the carried L×H
// rectangle is approximated by the hyperellipse (x/a)^2n + (y/b)^2n = 1 through
// its corners, and every obstacle point near it pushes the object away along
// the curve's normal with a magnitude that depends on the pseudo-distance d.
// Units: metres for lengths and pushes (the push is a displacement that Eq. 7
// adds to a pathway point), radians for angles; n, d, d_max, d_min are
// non-dimensional. Object-local frame: origin at the rectangle's centre, x along
// its length L. See ../docs/method.md for the choices the paper leaves open.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "method/integer_root.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring {

/// How the summed push of all obstacle points is normalised (Sec. III-A-3).
enum class Normalization {
  active,      ///< divide by the number of points with a non-zero push (default; see method.md)
  all_points,  ///< divide by every obstacle point given (the paper's literal wording)
  sum,         ///< no division: the raw sum
};

/// Parameters of a HyperellipticPotential. Defaults are the paper's (Sec. IV-A).
struct PotentialParams {
  double length = 1.0;   ///< L, object length along its local x-axis [m], > 0
  double width = 0.5;    ///< H, object width [m], > 0
  double n = 10.0;       ///< shape exponent (Eq. 1), non-dimensional, ≥ 1
  double B = 0.020;      ///< push coefficient (Eq. 4) [m], ≥ 0 (the paper's B = 20 mm)
  double d_max = 1.0;    ///< inner bound of d where the push saturates (Eq. 4), > 0
  double d_min = 1.25;   ///< outer cut-off of d beyond which there is no push (Eq. 4), ≥ d_max
  /// Support positions of robots 1 and 2 on the local x-axis [m], s1 < s2.
  /// Unset: ±C/2 with C = robot_distance, or ±L/4 if that is unset too.
  std::optional<double> s1;
  std::optional<double> s2;
  std::optional<double> robot_distance;  ///< C [m] > 0, used only when s1/s2 are unset
  Normalization normalization = Normalization::active;
};

/// The normalised net push of a set of obstacle points on the object.
struct NetRepulsion {
  Vector2d force = Vector2d::Zero();  ///< normalised total push, world frame [m]
  /// Moment about the centre of the pushes applied at each obstacle point's
  /// projection on the long axis, clamp(x_j, −L/2, L/2) [m²], counter-clockwise positive.
  double torque = 0.0;
  /// Lever-rule shares, world frame [m]: row 0 robot 1 (at s1), row 1 robot 2 (at s2).
  /// The rows sum to `force` and reproduce `torque` about the centre.
  Matrix2d support_forces = Matrix2d::Zero();
  int active = 0;  ///< obstacle points with a non-zero push
  double min_distance = std::numeric_limits<double>::infinity();  ///< smallest d; +inf for no points
};

class HyperellipticPotential {
 public:
  /// Throws std::invalid_argument naming the parameter for any invalid value.
  explicit HyperellipticPotential(const PotentialParams& params);
  /// Shorthand: supports at ±C/2, the other parameters the paper's unless given.
  HyperellipticPotential(double length, double width, double robot_distance);

  // ---- Eq. 1–3 -----------------------------------------------------------------
  /// F(x, y) = (x/a)^2n + (y/b)^2n (Eq. 1), object-local point [m]. Overflows
  /// to +inf for far points: use distance() for anything but small inputs.
  double value(const Vector2d& point_local) const;
  /// ∇F = 2n((x/a)^(2n−1)/a, (y/b)^(2n−1)/b), object-local [1/m].
  Vector2d gradient(const Vector2d& point_local) const;
  /// d = F^(1/2n) − 1 (Eq. 3), computed as m(1 + r^2n)^(1/2n) − 1 with
  /// m = max(|x|/a, |y|/b), r = min/max: finite for every finite input.
  double distance_at(const Vector2d& point_local) const;
  VectorXd distance(const PointsRef& points_local) const;

  // ---- Eq. 4 -------------------------------------------------------------------
  /// |F| = B/d_max³ (d < d_max), B/d³ (d_max ≤ d ≤ d_min), 0 (d > d_min) [m].
  double magnitude(double d) const;
  VectorXd magnitude(const Eigen::Ref<const VectorXd>& d) const;

  // ---- Eq. 5 -------------------------------------------------------------------
  /// ∇F/|∇F|, the unit outward normal of the level curve through the point,
  /// computed in scaled form (no overflow). At the exact centre the gradient
  /// vanishes; by convention the result is +y (the short axis: the object's
  /// quickest way out), so the push there is along −y of the object.
  Vector2d unit_gradient_at(const Vector2d& point_local) const;
  RowMatrixX2d unit_gradient(const PointsRef& points_local) const;

  /// Per-point push on the object, world frame [m] (Eq. 5):
  /// −∇F/|∇F| · |F(d)|, rotated by the pose. pose = (x, y, θ) of the object's centre.
  RowMatrixX2d repulsion(const PointsRef& points_world, const Pose2& pose) const;
  /// Sum of the per-point pushes, normalised, with its torque and lever-rule split.
  NetRepulsion net_repulsion(const PointsRef& points_world, const Pose2& pose) const;

  /// Per-point kernel for hot loops. Returns false, touching nothing, when a cheap
  /// bound (max(|x|/a, |y|/b) > 1 + d_min) proves d > d_min; otherwise writes d
  /// and the push (object-local, [m], zero when d > d_min) and returns true.
  /// Defined inline below, as is push_only_local: they are the optimiser's innermost loop.
  bool push_local(const Vector2d& point_local, Vector2d* push, double* d) const;
  /// push_local without d: returns true and writes the push exactly when push_local
  /// would return true with d ≤ d_min, bit for bit the same push. For integer 2n it
  /// decides most points by comparing F with (1 + d_max)^2n and (1 + d_min)^2n
  /// (with a 1e-12 margin; the root decides the rest), so the root is only taken
  /// where B/d³ needs d.
  bool push_only_local(const Vector2d& point_local, Vector2d* push) const;
  /// push_only_local of two points at once (bit 0: the first was pushed, bit 1: the
  /// second), bit for bit the same pushes: both points go through the direct form's
  /// powers, square root and division side by side; a point outside it sends both
  /// to push_only_local.
  int push_only_pair(const Vector2d& p0, const Vector2d& p1, Vector2d* push0, Vector2d* push1) const;

  /// Lever rule (method.md): robot 2's share w = (clamp(x, −L/2, L/2) − s1)/C of a
  /// push at local x; robot 1's share is 1 − w.
  double lever_share_robot2(double x_local) const;

  const PotentialParams& params() const { return params_; }
  double length() const { return params_.length; }
  double width() const { return params_.width; }
  double n() const { return params_.n; }
  double B() const { return params_.B; }
  double d_max() const { return params_.d_max; }
  double d_min() const { return params_.d_min; }
  double s1() const { return s1_; }
  double s2() const { return s2_; }
  double robot_distance() const { return s2_ - s1_; }
  Normalization normalization() const { return params_.normalization; }
  double a() const { return a_; }  ///< semi-axis along x, (L/2)·2^(1/2n) [m] (Eq. 2)
  double b() const { return b_; }  ///< semi-axis along y, (H/2)·2^(1/2n) [m] (Eq. 2)

 private:
  PotentialParams params_;
  double s1_ = 0.0, s2_ = 0.0;
  double a_ = 0.0, b_ = 0.0;
  double two_n_ = 20.0;
  double cutoff_m_ = 2.25;  // 1 + d_min: beyond this scaled max-norm there is no push

  // Two evaluations of d and ∇F, with u = x/a, v = y/b (taken as x·(1/a), y·(1/b)),
  // m = max(|u|, |v|) and, for integer 2n, p_u = |u|^(2n−1), p_v = |v|^(2n−1):
  //  * direct, for integer 2n and direct_min_m_ ≤ m ≤ 1 + d_min: F = p_u|u| + p_v|v|,
  //    d = F^(1/2n) − 1, ∇F ∝ (sgn(u) p_u/a, sgn(v) p_v/b). In that range F is at most
  //    2(1 + d_min)^2n and |∇F|² at most 2((1 + d_min)^(2n−1)/min(a, b))², both
  //    checked below 1e290, and direct_min_m_ keeps F and |∇F|² above 1e-280, so
  //    nothing overflows and the larger term is a normal number (the smaller may
  //    underflow: it is then far below rounding of the larger). No division but the last;
//    the root is detail::IntegerRoot (within 3 ulp, about 4× cheaper than std::pow).
  //  * scaled (method.md), everywhere else: r = min/m ∈ [0, 1], d = m(1 + r^2n)^(1/2n) − 1,
  //    ∇F ∝ the same with the larger ratio replaced by exactly 1: finite for every input.
  double distance_scaled(double m, double r) const {
    return m * std::pow(1.0 + pow_2n(r), inv_two_n_) - 1.0;
  }
  Vector2d unit_gradient_scaled(double u, double v, bool u_is_max, double r) const;
  bool direct(double m) const { return m >= direct_min_m_ && m <= cutoff_m_; }
  // The kernel shared by push_local (kNeedDistance) and push_only_local.
  template <bool kNeedDistance>
  bool kernel(const Vector2d& p, Vector2d* push, double* d) const;
  bool kernel_scaled(double u, double v, double au, double av, double m, Vector2d* push, double* d) const;
  // The direct form's magnitude from F: |push| = num/den before ∇F is normalised.
  // False when d > d_min (no push). With d, the root is always taken and d written;
  // without, F's thresholds skip it where they decide.
  bool direct_magnitude(double F, double* num, double* den, double* d) const;
  double inv_a_ = 1.0, inv_b_ = 1.0, inv_two_n_ = 0.05, inv_c_ = 1.0;  // 1/a, 1/b, 1/2n, 1/C
  double direct_min_m_ = std::numeric_limits<double>::infinity();  // +inf: direct form off
  detail::IntegerRoot root_2n_{1};  // F^(1/2n) of the direct form (2n when it is on)
  // push_only_local's thresholds on F: below f_inner_ certainly d < d_max, above
  // f_outer_ certainly d > d_min; both 0 (shortcut off) unless 2n is an integer and they are finite.
  double f_inner_ = 0.0, f_outer_ = 0.0;
  double saturated_ = 0.0;  // B/d_max³
  // r^(2n−1) and r^2n. When 2n is a whole number ≤ kMaxIntegerPower (n = 10: 2n = 20)
  // they are products by binary exponentiation, r^2n = r^(2n−1)·r: 5–7 multiplications
  // instead of two std::pow calls, within a few ulp of them (docs/performance.md).
  // Otherwise std::pow, the general path.
  static constexpr int kMaxIntegerPower = 128;
  static double ipow(double x, int e) {
    double result = 1.0;
    for (;;) {
      if (e & 1) result *= x;
      e >>= 1;
      if (!e) return result;
      x *= x;
    }
  }
  // ipow(x, e) and ipow(y, e) at once, two lanes of the same multiplications (the
  // same bits as two ipow calls). E > 0 fixes the exponent at compile time so that
  // the loop unrolls; E = 0 takes it from `e`.
  template <int E, class A = Eigen::Array2d>
  static A ipow_pair(A x, int e) {
    if (E > 0) e = E;
    A result = A::Ones();
    for (;;) {
      if (e & 1) result *= x;
      e >>= 1;
      if (!e) return result;
      x *= x;
    }
  }
  /// Every lane of x to the power 2n − 1 for the direct form; common 2n unrolled.
  template <class A>
  A direct_powers(const A& x) const {
    switch (int_e_) {
      case 19: return ipow_pair<19, A>(x, 0);  // n = 10, the paper's
      case 3: return ipow_pair<3, A>(x, 0);
      case 5: return ipow_pair<5, A>(x, 0);
      case 7: return ipow_pair<7, A>(x, 0);
      case 9: return ipow_pair<9, A>(x, 0);
      case 11: return ipow_pair<11, A>(x, 0);
      case 15: return ipow_pair<15, A>(x, 0);
      case 29: return ipow_pair<29, A>(x, 0);
      case 39: return ipow_pair<39, A>(x, 0);
      default: return ipow_pair<0, A>(x, int_e_);
    }
  }
  double pow_2n(double r) const { return int_e_ > 0 ? ipow(r, int_e_) * r : std::pow(r, two_n_); }
  double pow_2n_minus_1(double r) const { return int_e_ > 0 ? ipow(r, int_e_) : std::pow(r, two_n_ - 1.0); }
  int int_e_ = 19;  // 2n − 1 when 2n is a whole number ≤ kMaxIntegerPower, else 0
};

/// Accumulates the pushes of obstacle points on one object pose (the body of
/// net_repulsion, shared with the optimiser's culled inner loop). No allocation.
class RepulsionAccumulator {
 public:
  explicit RepulsionAccumulator(const HyperellipticPotential& potential) : pot_(&potential) {}
  void reset();
  /// Adds one obstacle point in the object's local frame [m]. Points that the
  /// cheap bound rules out cost two divisions; with `exact_min_distance` their
  /// d is still computed so that min_distance is exact over every point.
  void add_local(const Vector2d& point_local, bool exact_min_distance);
  /// As add_local(point, false) for the push, torque, shares and active count (the
  /// same bits), but min_distance is not updated: for loops that need only the push.
  void add_local_push_only(const Vector2d& point_local) {
    Vector2d push;
    if (pot_->push_only_local(point_local, &push)) accumulate(point_local.x(), push);
  }
  /// add_local_push_only(p0) then add_local_push_only(p1), the same bits, faster.
  void add_pair_push_only(const Vector2d& p0, const Vector2d& p1) {
    Vector2d push0, push1;
    const int pushed = pot_->push_only_pair(p0, p1, &push0, &push1);
    if (pushed & 1) accumulate(p0.x(), push0);
    if (pushed & 2) accumulate(p1.x(), push1);
  }
  /// The normalised result in the world frame of an object with heading θ;
  /// `total_points` is the divisor of Normalization::all_points.
  NetRepulsion finish(double theta, Eigen::Index total_points) const;
  /// finish() with the heading given as (cos θ, sin θ), for callers that have it.
  NetRepulsion finish(const Vector2d& heading, Eigen::Index total_points) const;
  int active() const { return active_; }

 private:
  /// Adds one in-range point's push (object-local, [m]) at local x with the lever-rule split.
  void accumulate(double x_local, const Vector2d& push) {
    ++active_;
    // Lever rule (method.md): the push acts at the point's projection on the long
    // axis; robot 2 takes w, robot 1 takes 1 − w. Torque of the normal component.
    const double half = 0.5 * pot_->length();
    const double w = pot_->lever_share_robot2(x_local);
    sum_ += push;
    share1_ += (1.0 - w) * push;
    share2_ += w * push;
    torque_ += std::clamp(x_local, -half, half) * push.y();
  }
  const HyperellipticPotential* pot_;
  Vector2d sum_ = Vector2d::Zero(), share1_ = Vector2d::Zero(), share2_ = Vector2d::Zero();
  double torque_ = 0.0;
  double min_distance_ = std::numeric_limits<double>::infinity();
  int active_ = 0;
};

/// Rotation by θ (object-local → world).
Matrix2d rotation(double theta);

// ---- inline kernels -------------------------------------------------------------

inline double HyperellipticPotential::lever_share_robot2(double x_local) const {
  const double half = 0.5 * params_.length;
  const double s = std::clamp(x_local, -half, half);
  return (s - s1_) * inv_c_;
}

template <bool kNeedDistance>
inline bool HyperellipticPotential::kernel(const Vector2d& p, Vector2d* push, double* d) const {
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

inline bool HyperellipticPotential::direct_magnitude(double F, double* num, double* den, double* d) const {
  *num = saturated_;
  *den = 1.0;
  if (!d && F < f_inner_) return true;  // d < d_max without the root
  if (!d && F > f_outer_) return false;
  const double dist = root_2n_(F) - 1.0;
  if (d) *d = dist;
  if (dist > params_.d_min) return false;
  if (!(dist < params_.d_max)) {
    *num = params_.B;
    *den = dist * dist * dist;
  }
  return true;
}

inline int HyperellipticPotential::push_only_pair(const Vector2d& p0, const Vector2d& p1, Vector2d* push0,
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

inline bool HyperellipticPotential::push_local(const Vector2d& p, Vector2d* push, double* d) const {
  return kernel<true>(p, push, d);
}

inline bool HyperellipticPotential::push_only_local(const Vector2d& p, Vector2d* push) const {
  return kernel<false>(p, push, nullptr);
}

}  // namespace hyperspring
