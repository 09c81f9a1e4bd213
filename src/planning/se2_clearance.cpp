// The carried system's exact clearance and the certified motion sweep (se2_clearance.hpp).
// Kernels: the collision certificate's rectangle–polygon and rectangle–circle clearances
// (exact), and the discs' exact signed distance (geometry/geometry_kernel.hpp).
#include "planning/se2_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hyperspring/geometry/collision_certificate.hpp"
#include "geometry/geometry_kernel.hpp"

namespace hyperspring::detail {

Se2Clearance::Se2Clearance(const Obstacles& obstacles, const Se2System& system, const Vector2d& lower,
                           const Vector2d& upper, double cap)
    : obstacles_(obstacles), system_(system), cap_(cap) {
  obstacles_.points = RowMatrixX2d(0, 2);
  const double R_rect = std::hypot(system.length / 2.0, system.width / 2.0);
  reach_ = std::max({R_rect, std::abs(system.s1) + system.robot_radius, std::abs(system.s2) + system.robot_radius});
  for (const ConvexPolygon& p : obstacles_.polygons) {
    Vector2d c;
    double r;
    bounding_circle(p.vertices, &c, &r);
    centre_.push_back(c);
    radius_.push_back(r);
  }
  for (const Circle& c : obstacles_.circles) {
    centre_.push_back(c.center);
    radius_.push_back(c.radius);
  }
  // A pose centred in cell (i, j) can be within cap of obstacle k only if the cell's square
  // meets the disc about k's centre of radius reach + r_k + cap.
  origin_ = lower;
  nx_ = std::max(1, static_cast<int>(std::ceil((upper.x() - lower.x()) / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((upper.y() - lower.y()) / cell_)));
  std::vector<std::vector<std::int32_t>> lists(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  const auto index = [&](double v, double o, int n) {  // clamped in double first: r may be huge
    return static_cast<int>(std::clamp(std::floor((v - o) / cell_), 0.0, static_cast<double>(n - 1)));
  };
  for (std::size_t k = 0; k < centre_.size(); ++k) {
    const double r = reach_ + radius_[k] + cap_;
    const int i0 = index(centre_[k].x() - r, origin_.x(), nx_), i1 = index(centre_[k].x() + r, origin_.x(), nx_);
    const int j0 = index(centre_[k].y() - r, origin_.y(), ny_), j1 = index(centre_[k].y() + r, origin_.y(), ny_);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double cx = std::clamp(centre_[k].x(), origin_.x() + i * cell_, origin_.x() + (i + 1) * cell_);
        const double cy = std::clamp(centre_[k].y(), origin_.y() + j * cell_, origin_.y() + (j + 1) * cell_);
        if (std::hypot(cx - centre_[k].x(), cy - centre_[k].y()) <= r)
          lists[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i)].push_back(
              static_cast<std::int32_t>(k));
      }
  }
  start_.assign(lists.size() + 1, 0);
  for (std::size_t c = 0; c < lists.size(); ++c) start_[c + 1] = start_[c] + static_cast<std::int32_t>(lists[c].size());
  items_.reserve(static_cast<std::size_t>(start_.back()));
  for (const auto& l : lists) items_.insert(items_.end(), l.begin(), l.end());
}

double Se2Clearance::obstacle_clearance(std::size_t k, const Pose2& pose, const Vector2d& p, const Vector2d& q) const {
  const double L = system_.length, H = system_.width, r = system_.robot_radius;
  const std::size_t np = obstacles_.polygons.size();
  if (k < np) {
    const RowMatrixX2d& v = obstacles_.polygons[k].vertices;
    const double rect = rectangle_polygon_clearance(pose, L, H, obstacles_.polygons[k]);
    const double dp = point_polygon_signed_distance(p, v, nullptr) - r;
    const double dq = point_polygon_signed_distance(q, v, nullptr) - r;
    return std::min({rect, dp, dq});
  }
  const Circle& c = obstacles_.circles[k - np];
  const double rect = rectangle_circle_clearance(pose, L, H, c);
  return std::min({rect, (p - c.center).norm() - c.radius - r, (q - c.center).norm() - c.radius - r});
}

double Se2Clearance::clearance(const Pose2& pose) const {
  ++evaluations_;
  const Vector2d c = pose.head<2>(), u(std::cos(pose.z()), std::sin(pose.z()));
  const Vector2d p = c + system_.s1 * u, q = c + system_.s2 * u;
  double best = cap_;
  const auto visit = [&](std::size_t k) {
    // Culling: every point of the system lies within reach of c.
    if ((centre_[k] - c).norm() - radius_[k] - reach_ >= best) return;
    best = std::min(best, obstacle_clearance(k, pose, p, q));
  };
  const int i = static_cast<int>(std::floor((c.x() - origin_.x()) / cell_));
  const int j = static_cast<int>(std::floor((c.y() - origin_.y()) / cell_));
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) {
    for (std::size_t k = 0; k < centre_.size(); ++k) visit(k);
    return best;
  }
  const std::size_t cell = static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i);
  for (std::int32_t n = start_[cell]; n < start_[cell + 1]; ++n) visit(static_cast<std::size_t>(items_[static_cast<std::size_t>(n)]));
  return best;
}

double Se2Clearance::displacement(const Pose2& a, const Pose2& b) const {
  return (b.head<2>() - a.head<2>()).norm() + reach_ * std::abs(wrap_angle(b.z() - a.z()));
}

Pose2 Se2Clearance::interpolate(const Pose2& a, const Pose2& b, double t) {
  return Pose2(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()), a.z() + t * wrap_angle(b.z() - a.z()));
}

bool Se2Clearance::sweep(const Pose2& a, const Pose2& b, double margin, double tol, double* last_valid,
                         double* min_clearance) const {
  const double D = displacement(a, b);
  double c = clearance(a), t = 0.0, lowest = c;
  bool ok = c >= margin;
  if (ok) {
    while (t < 1.0) {
      const double step = std::max(tol, c - margin);
      const double next = D > 0.0 ? std::min(1.0, t + step / D) : 1.0;
      c = clearance(interpolate(a, b, next));
      lowest = std::min(lowest, c);
      if (c < margin) {
        ok = false;
        break;
      }
      t = next;
    }
  }
  if (last_valid) *last_valid = ok ? 1.0 : t;
  if (min_clearance) *min_clearance = lowest;
  return ok;
}

}  // namespace hyperspring::detail
