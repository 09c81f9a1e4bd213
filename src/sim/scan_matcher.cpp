// Scan-to-scan point-to-line registration (scan_matcher.hpp).
#include "sim/scan_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace hyperspring::detail {

namespace {

constexpr double kRelativeFloor = 1e-3;  // as MapMatcher: unobserved below this fraction of the top eigenvalue
constexpr double kAbsoluteFloor = 2.0;   // … or below a couple of returns' worth of unit normals
const double kFlat = std::cos(20.0 * kPi / 180.0);

}  // namespace

void ScanToScan::set_reference(const std::vector<Vector2d>& local, const Pose2& pose, const ScanMatchSettings& st) {
  const double link = st.link;
  points_.clear();
  normals_.clear();
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  std::vector<Vector2d> world;
  world.reserve(local.size());
  for (const Vector2d& p : local) world.push_back(pose.head<2>() + Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y()));
  const std::size_t n = world.size();
  for (std::size_t i = 0; i < n; ++i) {
    // The local surface: the chord between the neighbours on the same surface (beam order).
    const Vector2d& p = world[i];
    const Vector2d& prev = world[(i + n - 1) % n];
    const Vector2d& next = world[(i + 1) % n];
    // Only where both neighbours continue the same flat surface (chords within 20°): a corner's
    // chord normal is nobody's normal, and registering onto it biases the motion.
    if (n < 3 || (prev - p).norm() > link || (next - p).norm() > link) continue;
    const Vector2d a = p - prev, b = next - p;
    if (a.dot(b) < kFlat * a.norm() * b.norm()) continue;
    const Vector2d t = next - prev;
    if (t.norm() < 1e-6) continue;
    points_.push_back(p);
    normals_.push_back(Vector2d(-t.y(), t.x()) / t.norm());
  }
  cells_.clear();
  if (points_.empty()) return;
  Vector2d lo = points_[0], hi = points_[0];
  for (const Vector2d& p : points_) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  cell_ = std::max(link, st.max_distance);  // the gate lies within the 3 × 3 cells
  origin_ = lo;
  nx_ = static_cast<long>((hi.x() - lo.x()) / cell_) + 1;
  ny_ = static_cast<long>((hi.y() - lo.y()) / cell_) + 1;
  cells_.assign(static_cast<std::size_t>(nx_ * ny_), {});
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const long ix = static_cast<long>((points_[k].x() - lo.x()) / cell_);
    const long iy = static_cast<long>((points_[k].y() - lo.y()) / cell_);
    cells_[static_cast<std::size_t>(iy * nx_ + ix)].push_back(k);
  }
}

std::size_t ScanToScan::nearest(const Vector2d& q, double gate2) const {
  const double fx = std::floor((q.x() - origin_.x()) / cell_), fy = std::floor((q.y() - origin_.y()) / cell_);
  std::size_t best_k = points_.size();
  if (!(fx >= -1.0 && fy >= -1.0 && fx <= static_cast<double>(nx_) && fy <= static_cast<double>(ny_))) return best_k;
  const long cx = static_cast<long>(fx), cy = static_cast<long>(fy);
  double best = gate2;
  for (long iy = std::max(0L, cy - 1); iy <= std::min(ny_ - 1, cy + 1); ++iy)
    for (long ix = std::max(0L, cx - 1); ix <= std::min(nx_ - 1, cx + 1); ++ix)
      for (std::size_t k : cells_[static_cast<std::size_t>(iy * nx_ + ix)]) {
        const double d2 = (points_[k] - q).squaredNorm();
        if (d2 < best || (d2 == best && k < best_k)) best = d2, best_k = k;
      }
  return best_k;
}

ScanMatch ScanToScan::match(const std::vector<Vector2d>& local, const Pose2& guess, const ScanMatchSettings& st) const {
  ScanMatch out;
  out.pose = guess;
  if (points_.empty()) return out;
  Pose2 x = guess;
  const double gate2 = st.max_distance * st.max_distance;
  bool converged = false;
  for (int it = 0; it < st.iterations && !converged; ++it) {
    const double c = std::cos(x.z()), sn = std::sin(x.z());
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    double wsum = 0.0, wsum2 = 0.0;
    int matched = 0;
    for (const Vector2d& p : local) {
      const Vector2d rp(c * p.x() - sn * p.y(), sn * p.x() + c * p.y());
      const Vector2d q = x.head<2>() + rp;
      const std::size_t j = nearest(q, gate2);
      if (j == points_.size()) continue;
      const Vector2d& n = normals_[j];
      const double r = n.dot(q - points_[j]);
      const double w = 1.0 / (1.0 + (r / st.kernel) * (r / st.kernel));
      const Eigen::Vector3d J(n.x(), n.y(), n.dot(Vector2d(-rp.y(), rp.x())));
      H.noalias() += w * J * J.transpose();
      g.noalias() += w * r * J;
      wsum += w;
      wsum2 += w * r * r;
      ++matched;
    }
    out.matched = matched;
    out.information = H;
    out.weighted_variance = wsum > 0.0 ? wsum2 / wsum : 0.0;
    if (matched < st.min_points) return out;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(H);
    const double floor = std::max(kAbsoluteFloor, kRelativeFloor * eig.eigenvalues().maxCoeff());
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
      if (eig.eigenvalues()[k] >= floor) step -= (eig.eigenvectors().col(k).dot(g) / eig.eigenvalues()[k]) * eig.eigenvectors().col(k);
    x += step;
    converged = step.head<2>().norm() < 1e-5 && std::abs(step.z()) < 1e-5;
  }
  out.ok = (x.head<2>() - guess.head<2>()).norm() <= st.max_distance;
  if (out.ok) out.pose = x;
  return out;
}

}  // namespace hyperspring::detail
