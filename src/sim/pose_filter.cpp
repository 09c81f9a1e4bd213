// The SE(2) pose EKF with a keyframe clone of the `ekf` localisation model (pose_filter.hpp).
#include "sim/pose_filter.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "common/validation.hpp"

namespace hyperspring::detail {

namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix36d = Eigen::Matrix<double, 3, 6>;

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

Eigen::Vector3d difference(const Pose2& z, const Pose2& x) {
  return Eigen::Vector3d(z.x() - x.x(), z.y() - x.y(), wrap(z.z() - x.z()));
}

/// How to weigh one registration.
struct Measurement {
  Eigen::Vector3d innovation;  // z − h(state)
  Matrix36d H;                 // ∂h/∂(c, k)
  double floor_std;            // smallest σ per direction
  double min_information;      // eigenvalue floor
  bool gating;
};

/// Sequential scalar updates of the state (c, k) by a registration with covariance s²Λ⁻¹, one
/// per eigen-direction of Λ that passes the floor (and the gate, when gating); Joseph form.
FilterUpdate directional_update(const PoseFilterSettings& st, const Measurement& m, Vector6d* dx, Matrix6d* P,
                                const Eigen::Matrix3d& information, double residual_variance) {
  FilterUpdate out;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(information);
  const double top = eig.eigenvalues().maxCoeff();
  const double floor = std::max(m.min_information, st.relative_information * top);
  const double floor2 = m.floor_std * m.floor_std;
  dx->setZero();
  for (int k = 2; k >= 0; --k) {  // best observed first
    const double lambda = eig.eigenvalues()[k];
    if (!(lambda >= floor)) {
      ++out.unobserved;
      continue;
    }
    const Eigen::Vector3d v = eig.eigenvectors().col(k);
    const Eigen::Matrix<double, 1, 6> h = v.transpose() * m.H;
    const double y = v.dot(m.innovation) - h.dot(dx->transpose());  // linear h: the innovation after the earlier updates
    const double r = std::max(residual_variance / lambda, floor2);
    const Vector6d Ph = (*P) * h.transpose();
    const double S = h.dot(Ph.transpose()) + r;
    const double d2 = y * y / S;
    out.max_mahalanobis2 = std::max(out.max_mahalanobis2, d2);
    if (m.gating && d2 > st.gate) {
      ++out.gated;
      continue;
    }
    const Vector6d K = Ph / S;
    *dx += K * y;
    const Matrix6d A = Matrix6d::Identity() - K * h;
    *P = A * (*P) * A.transpose() + r * K * K.transpose();
    *P = 0.5 * (*P + P->transpose());
    ++out.applied;
  }
  return out;
}

}  // namespace

PoseFilter::PoseFilter(const PoseFilterSettings& settings, const Eigen::Matrix3d& initial)
    : settings_(settings), P_(Matrix6d::Zero()) {
  require_non_negative("localization.drift_xy", settings.drift_xy);
  require_non_negative("localization.drift_theta", settings.drift_theta);
  P_.topLeftCorner<3, 3>() = initial;
}

void PoseFilter::predict(double distance) {
  if (!std::isfinite(distance) || distance < 0.0)
    throw_invalid("distance must be finite and >= 0, got " + format_value(distance));
  const double qxy = settings_.drift_xy * settings_.drift_xy * distance;
  P_.diagonal().head<3>() += Eigen::Vector3d(qxy, qxy, settings_.drift_theta * settings_.drift_theta * distance);
}

FilterUpdate PoseFilter::update(Pose2* x, const Pose2& z, const Eigen::Matrix3d& information,
                                double residual_variance) {
  Measurement m{difference(z, *x), Matrix36d::Zero(), settings_.measurement_floor, settings_.min_information,
                settings_.gating};
  m.H.leftCols<3>().setIdentity();
  Vector6d dx;
  const FilterUpdate u = directional_update(settings_, m, &dx, &P_, information, residual_variance);
  *x += dx.head<3>();
  k_ += dx.tail<3>();
  return u;
}

void PoseFilter::set_keyframe(const Pose2& x, const Eigen::Matrix3d& information, double residual_variance,
                              double unobserved_variance) {
  k_ = x;
  has_keyframe_ = true;
  const Eigen::Matrix3d Pcc = P_.topLeftCorner<3, 3>();
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(information);
  const double floor = std::max(settings_.motion_min_information, settings_.relative_information * eig.eigenvalues().maxCoeff());
  for (int k = 0; k < 3; ++k) {
    const double lambda = eig.eigenvalues()[k];
    const double r = lambda >= floor ? residual_variance / lambda : unobserved_variance;
    R += r * eig.eigenvectors().col(k) * eig.eigenvectors().col(k).transpose();
  }
  P_.topRightCorner<3, 3>() = Pcc;
  P_.bottomLeftCorner<3, 3>() = Pcc;
  P_.bottomRightCorner<3, 3>() = Pcc + R;
}

FilterUpdate PoseFilter::keyframe_update(Pose2* x, const Pose2& placed, const Pose2& z,
                                         const Eigen::Matrix3d& information, double residual_variance) {
  if (!has_keyframe_) throw_invalid("keyframe_update: no keyframe set");
  // h(c, k) = K₀ ⊕ (k⁻¹ ⊕ c): c seen from the keyframe k, placed where the reference scan was put.
  const double a = placed.z() - k_.z();
  const double ca = std::cos(a), sa = std::sin(a);
  Eigen::Matrix2d Rd;
  Rd << ca, -sa, sa, ca;
  const Vector2d d = x->head<2>() - k_.head<2>();
  const Vector2d h_xy = placed.head<2>() + Rd * d;
  const Pose2 h(h_xy.x(), h_xy.y(), placed.z() + wrap(x->z() - k_.z()));
  Measurement m{difference(z, h), Matrix36d::Zero(), settings_.motion_floor, settings_.motion_min_information, true};
  m.H.block<2, 2>(0, 0) = Rd;
  m.H(2, 2) = 1.0;
  m.H.block<2, 2>(0, 3) = -Rd;
  const Vector2d Rdd = Rd * d;
  m.H.block<2, 1>(0, 5) = Vector2d(Rdd.y(), -Rdd.x());  // ∂(Rd d)/∂k_θ = −J Rd d
  m.H(2, 5) = -1.0;
  Vector6d dx;
  const FilterUpdate u = directional_update(settings_, m, &dx, &P_, information, residual_variance);
  *x += dx.head<3>();
  k_ += dx.tail<3>();
  return u;
}

}  // namespace hyperspring::detail
