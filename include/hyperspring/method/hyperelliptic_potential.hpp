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
#include <memory>
#include <optional>

#include "hyperspring/types.hpp"

namespace hyperspring {

class HyperellipticPotential;
namespace detail {
class PotentialKernel;  // the per-point kernel, private (src/method/potential_kernel.hpp)
inline const PotentialKernel& kernel_of(const HyperellipticPotential& potential);
}  // namespace detail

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
  friend const detail::PotentialKernel& detail::kernel_of(const HyperellipticPotential&);
  PotentialParams params_;  // validated, s1/s2/robot_distance resolved
  double s1_ = 0.0, s2_ = 0.0;
  double a_ = 0.0, b_ = 0.0;
  std::shared_ptr<const detail::PotentialKernel> kernel_;  // immutable, shared by copies
};

/// Rotation by θ (object-local → world).
Matrix2d rotation(double theta);

}  // namespace hyperspring
