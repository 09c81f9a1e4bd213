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
  bool push_local(const Vector2d& point_local, Vector2d* push, double* d) const;
  /// push_local without d: returns true and writes the push exactly when push_local
  /// would return true with d ≤ d_min, bit for bit the same push. For integer 2n it
  /// decides most points by comparing the scaled F = m^2n(1 + r^2n) with
  /// (1 + d_max)^2n and (1 + d_min)^2n (with a 1e-12 margin; the root decides
  /// the rest), so the root is only taken where B/d³ needs d.
  /// Defined inline below: it is the optimiser's innermost kernel.
  bool push_only_local(const Vector2d& point_local, Vector2d* push) const;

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

  // The scaled forms (method.md), for m = max(|x|/a, |y|/b) > 0 and r = min/m ∈ [0, 1]:
  // d = m(1 + r^2n)^(1/2n) − 1, and the unit gradient from u = x/a, v = y/b.
  double distance_scaled(double m, double r) const {
    return m * std::pow(1.0 + pow_2n(r), 1.0 / two_n_) - 1.0;
  }
  Vector2d unit_gradient_scaled(double u, double v, bool u_is_max, double r) const;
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
  double pow_2n(double r) const { return int_e_ > 0 ? ipow(r, int_e_) * r : std::pow(r, two_n_); }
  double pow_2n_minus_1(double r) const { return int_e_ > 0 ? ipow(r, int_e_) : std::pow(r, two_n_ - 1.0); }
  int int_e_ = 19;  // 2n − 1 when 2n is a whole number ≤ kMaxIntegerPower, else 0
  bool push_only_local_general(const Vector2d& point_local, Vector2d* push) const;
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
  return (s - s1_) / (s2_ - s1_);
}

inline bool HyperellipticPotential::push_only_local(const Vector2d& p, Vector2d* push) const {
  if (f_outer_ == 0.0) return push_only_local_general(p, push);
  const double u = p.x() / a_, v = p.y() / b_;
  const double au = std::abs(u), av = std::abs(v);
  const double m = std::max(au, av);
  if (m > cutoff_m_) return false;
  if (m == 0.0) return push_only_local_general(p, push);
  const double r = std::min(au, av) / m;
  // Scaled F = m^2n (1 + r^2n), within ~2n ulp: far from both thresholds it decides
  // what d would; near them the root does, exactly as push_local. r^(2n−1) is
  // kept for the unit gradient (r^2n = r^(2n−1)·r, the same bits as pow_2n).
  const double r_2n_minus_1 = ipow(r, int_e_);
  const double r_2n = r_2n_minus_1 * r;
  const double F = pow_2n(m) * (1.0 + r_2n);
  if (F > f_outer_) return false;
  double mag;
  if (F < f_inner_) {
    mag = saturated_;  // d < d_max: magnitude(d) = B/d_max³
  } else {
    const double dist = m * std::pow(1.0 + r_2n, 1.0 / two_n_) - 1.0;  // distance_scaled(m, r)
    if (dist > params_.d_min) return false;
    mag = dist < params_.d_max ? saturated_ : params_.B / (dist * dist * dist);  // magnitude(dist)
  }
  if (mag == 0.0) {
    *push = Vector2d::Zero();
    return true;
  }
  // unit_gradient_scaled(u, v, au >= av, r) with r^(2n−1) reused.
  const bool u_is_max = au >= av;
  Vector2d g(std::copysign(u_is_max ? 1.0 : r_2n_minus_1, u) / a_, std::copysign(u_is_max ? r_2n_minus_1 : 1.0, v) / b_);
  *push = -mag * (g / g.norm());
  return true;
}

}  // namespace hyperspring
