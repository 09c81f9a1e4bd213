// The optimiser's working copy of the path: robot 1's points, headings, rest
// lengths and the caches e(θ_i), Q_i kept equal to the bit to what they replace.
// Private, inline.
#pragma once

#include <optional>
#include <vector>

#include "hyperspring/formation.hpp"
#include "method/spring_terms.hpp"

namespace hyperspring::detail {

struct PathState {
  RowMatrixX2d P;
  VectorXd theta;
  VectorXd l0p, l0q;
  // E[i] = e(θ_i) and Qc[i] = P_i + C e(θ_i), refreshed whenever point i is written.
  std::vector<Vector2d> E, Qc;
  double C = 1.0;

  /// Rest lengths: the preplanned segments (method.md), or the caller's (checked by the caller).
  PathState(const PointsRef& P_in, const Eigen::Ref<const VectorXd>& theta_in, double robot_distance,
            const std::optional<VectorXd>& rest_p, const std::optional<VectorXd>& rest_q)
      : P(P_in), theta(theta_in), C(robot_distance) {
    const Eigen::Index N = P.rows();
    E.resize(static_cast<std::size_t>(N));
    Qc.resize(static_cast<std::size_t>(N));
    for (Eigen::Index i = 0; i < N; ++i) refresh(i);
    l0p.resize(N - 1);
    l0q.resize(N - 1);
    for (Eigen::Index j = 0; j + 1 < N; ++j) {
      l0p[j] = rest_p ? (*rest_p)[j] : (P.row(j + 1) - P.row(j)).norm();
      l0q[j] = rest_q ? (*rest_q)[j] : (Qc[j + 1] - Qc[j]).norm();
    }
  }
  Eigen::Index size() const { return P.rows(); }
  Vector2d point(Eigen::Index i) const { return P.row(i).transpose(); }
  void refresh(Eigen::Index i) {
    E[i] = heading_vector(theta[i]);
    Qc[i] = Vector2d(P.row(i).transpose()) + C * E[i];
  }
  /// Writes point i with e1 = e(th1) already known.
  void set(Eigen::Index i, const Vector2d& P1, double th1, const Vector2d& e1) {
    P.row(i) = P1.transpose();
    theta[i] = th1;
    E[i] = e1;
    Qc[i] = support_point(P1, e1, C);  // Eq. 8: Q = P + C e
  }
  /// Spring energy of interior point i's four springs with robot points P and Q [m²].
  double local_energy(double k, Eigen::Index i, const Vector2d& Pi, const Vector2d& Qi) const {
    return spring_energy(k, Pi, P.row(i - 1).transpose(), l0p[i - 1]) +
           spring_energy(k, Pi, P.row(i + 1).transpose(), l0p[i]) + spring_energy(k, Qi, Qc[i - 1], l0q[i - 1]) +
           spring_energy(k, Qi, Qc[i + 1], l0q[i]);
  }
  /// The same at heading θ; also returns e(θ) in *e.
  double local_energy_at(double k, Eigen::Index i, const Vector2d& Pi, double th, Vector2d* e) const {
    *e = heading_vector(th);
    return local_energy(k, i, Pi, Pi + C * *e);
  }
  /// Σ U over robot 1's and robot 2's springs of the whole path [m²].
  double total_energy(double k) const {
    double sum = 0.0;
    for (Eigen::Index j = 0; j + 1 < size(); ++j) {
      sum += spring_energy(k, point(j + 1), point(j), l0p[j]);
      sum += spring_energy(k, Qc[j + 1], Qc[j], l0q[j]);
    }
    return sum;
  }
};

}  // namespace hyperspring::detail
