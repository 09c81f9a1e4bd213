// The SE(2) pose EKF of the `ekf` localisation model (pose_filter.hpp).
#include "sim/pose_filter.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "common/validation.hpp"

namespace hyperspring::detail {

namespace {

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

Eigen::Vector3d difference(const Pose2& z, const Pose2& x) {
  return Eigen::Vector3d(z.x() - x.x(), z.y() - x.y(), wrap(z.z() - x.z()));
}

/// One scalar Kalman update of state `x` with covariance `P` along unit direction `v`
/// (innovation y, measurement variance r), Joseph form so that P stays symmetric positive.
void scalar_update(Pose2* x, Eigen::Matrix3d* P, const Eigen::Vector3d& v, double y, double r, double S) {
  const Eigen::Vector3d K = (*P) * v / S;
  *x += K * y;
  const Eigen::Matrix3d A = Eigen::Matrix3d::Identity() - K * v.transpose();
  *P = A * (*P) * A.transpose() + r * K * K.transpose();
  *P = 0.5 * (*P + P->transpose());
}

}  // namespace

PoseFilter::PoseFilter(const PoseFilterSettings& settings, const Eigen::Matrix3d& initial)
    : settings_(settings), P_(initial) {
  require_non_negative("localization.drift_xy", settings.drift_xy);
  require_non_negative("localization.drift_theta", settings.drift_theta);
}

void PoseFilter::predict(double distance) {
  if (!std::isfinite(distance) || distance < 0.0)
    throw_invalid("distance must be finite and >= 0, got " + format_value(distance));
  const double qxy = settings_.drift_xy * settings_.drift_xy * distance;
  P_.diagonal() += Eigen::Vector3d(qxy, qxy, settings_.drift_theta * settings_.drift_theta * distance);
}

namespace {

/// Sequential scalar updates of (x, P) by the measurement z with covariance s²Λ⁻¹, one per
/// eigen-direction of Λ that passes the floor (and the gate, when gating).
FilterUpdate directional_update(const PoseFilterSettings& st, double floor_std, Pose2* x, Eigen::Matrix3d* P,
                                const Pose2& z, const Eigen::Matrix3d& information, double residual_variance) {
  FilterUpdate out;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(information);
  const double top = eig.eigenvalues().maxCoeff();
  const double floor = std::max(st.min_information, st.relative_information * top);
  const double floor2 = floor_std * floor_std;
  for (int k = 2; k >= 0; --k) {  // best observed first
    const double lambda = eig.eigenvalues()[k];
    if (!(lambda >= floor)) {
      ++out.unobserved;
      continue;
    }
    const Eigen::Vector3d v = eig.eigenvectors().col(k);
    const double y = v.dot(difference(z, *x));
    const double r = std::max(residual_variance / lambda, floor2);
    const double S = v.dot((*P) * v) + r;
    const double d2 = y * y / S;
    out.max_mahalanobis2 = std::max(out.max_mahalanobis2, d2);
    if (st.gating && d2 > st.gate) {
      ++out.gated;
      continue;
    }
    scalar_update(x, P, v, y, r, S);
    ++out.applied;
  }
  return out;
}

}  // namespace

FilterUpdate PoseFilter::update(Pose2* x, const Pose2& z, const Eigen::Matrix3d& information,
                                double residual_variance) {
  return directional_update(settings_, settings_.measurement_floor, x, &P_, z, information, residual_variance);
}

int PoseFilter::fuse_motion(Pose2* x, const Pose2& wheel, const Pose2& measured, const Eigen::Matrix3d& information,
                            double residual_variance, const Eigen::Matrix3d& added) {
  // The stretch's own covariance is the prior of its motion: x − wheel + measured is the pose
  // the scans say, and only the part of P the wheel odometry added over the stretch shrinks.
  const Eigen::Matrix3d before = P_ - added;
  Eigen::Matrix3d Q = added;
  const Pose2 z = *x - wheel + measured;
  const FilterUpdate u = directional_update(settings_, settings_.motion_floor, x, &Q, z, information, residual_variance);
  P_ = before + Q;
  return u.applied;
}

}  // namespace hyperspring::detail
