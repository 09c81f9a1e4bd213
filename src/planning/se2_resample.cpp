// Post-processing of the SE(2) planner's path (se2_resample.hpp).
#include "planning/se2_resample.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hyperspring::detail {

namespace {

Pose2 row(const PoseMatrix& m, Eigen::Index i) { return m.row(i).transpose(); }

// Spacing measure of a chord: the larger of the two robots' displacements, as the tracker's
// carrot measures progress (docs/simulator.md, "Tracking").
double chord_measure(const Pose2& a, const Pose2& b, const Se2System& sys) {
  const Vector2d ua(std::cos(a.z()), std::sin(a.z())), ub(std::cos(b.z()), std::sin(b.z()));
  const Vector2d dc = b.head<2>() - a.head<2>();
  return std::max((dc + sys.s1 * (ub - ua)).norm(), (dc + sys.s2 * (ub - ua)).norm());
}

// Intervals per segment: one each, then one at a time to the segment of largest spacing
// (ties: the first), until there are `total`.
std::vector<int> distribute(const std::vector<double>& measure, int total) {
  std::vector<int> n(measure.size(), 1);
  for (int have = static_cast<int>(measure.size()); have < total; ++have) {
    std::size_t best = 0;
    for (std::size_t j = 1; j < measure.size(); ++j)
      if (measure[j] / n[j] > measure[best] / n[best]) best = j;
    ++n[best];
  }
  return n;
}

}  // namespace

PoseMatrix greedy_shortcut(const PoseMatrix& v, const Se2Clearance& field, const Se2PlannerSettings& s) {
  std::vector<Eigen::Index> keep{0};
  const Eigen::Index n = v.rows();
  Eigen::Index i = 0;
  while (i + 1 < n) {
    Eigen::Index j = n - 1;
    while (j > i + 1 && !field.sweep(row(v, i), row(v, j), s.margin, s.motion_tolerance, nullptr, nullptr)) --j;
    keep.push_back(j);
    i = j;
  }
  PoseMatrix out(static_cast<Eigen::Index>(keep.size()), 3);
  for (std::size_t k = 0; k < keep.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = v.row(keep[k]);
  // Headings stay continuous: each kept vertex is re-unwrapped against the previous one.
  for (Eigen::Index k = 1; k < out.rows(); ++k)
    out(k, 2) = out(k - 1, 2) + std::remainder(out(k, 2) - out(k - 1, 2), 2.0 * kPi);
  return out;
}

void fill_output(Se2PlanResult& r, const Se2Clearance& field, const Se2System& sys, const Se2PlannerSettings& s) {
  const PoseMatrix& v = r.raw_path;
  const Eigen::Index K = v.rows(), N = s.points;
  PoseMatrix out(N, 3);
  if (K >= 2 && K <= N) {
    std::vector<double> m;
    for (Eigen::Index j = 0; j + 1 < K; ++j) m.push_back(std::max(chord_measure(row(v, j), row(v, j + 1), sys), 1e-12));
    const std::vector<int> per = distribute(m, static_cast<int>(N - 1));
    Eigen::Index k = 0;
    for (Eigen::Index j = 0; j + 1 < K; ++j)
      for (int q = 0; q < per[static_cast<std::size_t>(j)]; ++q)
        out.row(k++) = Se2Clearance::interpolate(row(v, j), row(v, j + 1), static_cast<double>(q) / per[static_cast<std::size_t>(j)]).transpose();
    out.row(N - 1) = v.row(K - 1);
  } else {
    // More vertices than points: equal spacing along the path (chords are checked below).
    std::vector<double> cum{0.0};
    for (Eigen::Index j = 0; j + 1 < K; ++j) cum.push_back(cum.back() + chord_measure(row(v, j), row(v, j + 1), sys));
    Eigen::Index j = 0;
    for (Eigen::Index k = 0; k < N; ++k) {
      const double target = cum.back() * static_cast<double>(k) / static_cast<double>(N - 1);
      while (j + 2 < K && cum[static_cast<std::size_t>(j + 1)] < target) ++j;
      const double seg = cum[static_cast<std::size_t>(j + 1)] - cum[static_cast<std::size_t>(j)];
      const double t = seg > 0.0 ? std::clamp((target - cum[static_cast<std::size_t>(j)]) / seg, 0.0, 1.0) : 0.0;
      out.row(k) = Se2Clearance::interpolate(row(v, j), row(v, j + 1), t).transpose();
    }
    out.row(0) = v.row(0);
    out.row(N - 1) = v.row(K - 1);
  }
  r.object_poses = out;
  r.P.resize(N, 2);
  r.Q.resize(N, 2);
  r.length = 0.0;
  r.min_clearance = field.clearance(row(out, 0));
  for (Eigen::Index k = 0; k < N; ++k) {
    const Vector2d u(std::cos(out(k, 2)), std::sin(out(k, 2)));
    r.P.row(k) = (out.row(k).head<2>().transpose() + sys.s1 * u).transpose();
    r.Q.row(k) = (out.row(k).head<2>().transpose() + sys.s2 * u).transpose();
    if (k + 1 < N) {
      r.length += field.displacement(row(out, k), row(out, k + 1));
      double lowest = 0.0;
      field.sweep(row(out, k), row(out, k + 1), s.margin, s.motion_tolerance, nullptr, &lowest);
      r.min_clearance = std::min(r.min_clearance, lowest);
    }
  }
}

}  // namespace hyperspring::detail
