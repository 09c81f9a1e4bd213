// A uniform grid over a fixed set of 2-D points for box queries: built once
// (O(M), counting sort into contiguous cells), queried without allocation.
// The optimiser and the collision certificate use it so that obstacle points far
// from the object cost nothing.
// A `window` keeps only the points inside a box, so that points which can never
// be queried cost one comparison at build time and nothing after.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "hyperspring/types.hpp"

namespace hyperspring {

class PointGrid {
 public:
  PointGrid() = default;
  /// `cell` [m] > 0 is the preferred cell size; it grows when the points' extent
  /// would need more than max(4096, 4·M) cells, so memory stays O(M).
  PointGrid(const PointsRef& points, double cell);
  /// The grid of the points with window_lo ≤ point ≤ window_hi only (component-wise):
  /// queries see no other point. Beyond one pass over all points, memory and build
  /// time are those of a grid over the kept points; `index` still names input rows.
  PointGrid(const PointsRef& points, double cell, const Vector2d& window_lo, const Vector2d& window_hi);

  /// Calls f(point, index) for every point with lo ≤ point ≤ hi (component-wise)
  /// — and possibly a few more near the box, which f must tolerate. Cells are
  /// visited row by row (increasing y), each row by increasing x, the points of a
  /// cell in input order.
  template <class F>
  void for_each_in_box(const Vector2d& lo, const Vector2d& hi, F&& f) const {
    if (points_.empty()) return;
    if (hi.x() < origin_.x() || hi.y() < origin_.y() || lo.x() > max_.x() || lo.y() > max_.y()) return;
    const int cx0 = clamp_cell((lo.x() - origin_.x()) * inv_cell_, nx_), cx1 = clamp_cell((hi.x() - origin_.x()) * inv_cell_, nx_);
    const int cy0 = clamp_cell((lo.y() - origin_.y()) * inv_cell_, ny_), cy1 = clamp_cell((hi.y() - origin_.y()) * inv_cell_, ny_);
    for (int cy = cy0; cy <= cy1; ++cy) {
      const int row = cy * nx_;
      for (int k = start_[row + cx0]; k < start_[row + cx1 + 1]; ++k) f(points_[k], index_[k]);
    }
  }

  /// Calls f(point, index) for every point in the rectangle centred at `center`
  /// with unit axis `axis` (and its normal), half-sizes half_x along it and half_y
  /// across [m] — and possibly a few more near it. Visits only the cells that
  /// overlap the rectangle (a rotated rectangle's bounding box holds up to twice
  /// its area), in the order of for_each_in_box over its bounding box: the points
  /// both visit inside the rectangle come in the same sequence.
  template <class F>
  void for_each_in_rectangle(const Vector2d& center, const Vector2d& axis, double half_x, double half_y,
                             F&& f) const {
    if (points_.empty()) return;
    const Vector2d u = half_x * axis, v = half_y * Vector2d(-axis.y(), axis.x());
    const Vector2d half(std::abs(u.x()) + std::abs(v.x()), std::abs(u.y()) + std::abs(v.y()));
    const Vector2d lo = center - half, hi = center + half;
    if (hi.x() < origin_.x() || hi.y() < origin_.y() || lo.x() > max_.x() || lo.y() > max_.y()) return;
    const int cx0 = clamp_cell((lo.x() - origin_.x()) * inv_cell_, nx_), cx1 = clamp_cell((hi.x() - origin_.x()) * inv_cell_, nx_);
    const int cy0 = clamp_cell((lo.y() - origin_.y()) * inv_cell_, ny_), cy1 = clamp_cell((hi.y() - origin_.y()) * inv_cell_, ny_);
    // Per cell row, the x-range where the row's band [y0, y1] meets both slabs
    // |e·d| ≤ half_x and |e⊥·d| ≤ half_y (d = point − center): each slab's x-range
    // is linear in y, so over the band it is spanned by its values at y0 and y1.
    // The intersection of the two spans holds the rectangle's part in the band.
    const double ex = axis.x(), ey = axis.y();
    constexpr double kTiny = 1e-12;
    const bool slab_a = std::abs(ex) > kTiny, slab_b = std::abs(ey) > kTiny;
    const double ka = slab_a ? -ey / ex : 0.0, wa = slab_a ? half_x / std::abs(ex) : 0.0;
    const double kb = slab_b ? ex / ey : 0.0, wb = slab_b ? half_y / std::abs(ey) : 0.0;
    // Slack for rounding in the cell assignment and in these bounds [m].
    const double pad = 1e-9 * (cell_ + half.x() + half.y() + std::abs(center.x()) + std::abs(center.y()));
    for (int cy = cy0; cy <= cy1; ++cy) {
      const double dy0 = origin_.y() + cy * cell_ - pad - center.y();
      const double dy1 = origin_.y() + (cy + 1) * cell_ + pad - center.y();
      double xmin = lo.x(), xmax = hi.x();
      if (slab_a) {
        const double t0 = ka * dy0, t1 = ka * dy1;
        xmin = std::max(xmin, center.x() + std::min(t0, t1) - wa);
        xmax = std::min(xmax, center.x() + std::max(t0, t1) + wa);
      }
      if (slab_b) {
        const double t0 = kb * dy0, t1 = kb * dy1;
        xmin = std::max(xmin, center.x() + std::min(t0, t1) - wb);
        xmax = std::min(xmax, center.x() + std::max(t0, t1) + wb);
      }
      if (xmin > xmax + pad) continue;
      const int ca = std::max(clamp_cell((xmin - pad - origin_.x()) * inv_cell_, nx_), cx0);
      const int cb = std::min(clamp_cell((xmax + pad - origin_.x()) * inv_cell_, nx_), cx1);
      if (ca > cb) continue;
      const int row = cy * nx_;
      for (int k = start_[row + ca]; k < start_[row + cb + 1]; ++k) f(points_[k], index_[k]);
    }
  }

  /// Calls f(point, index) for exactly the points within `radius` [m] of the segment
  /// a–b (a == b: of the point a; radius may be +inf: every point), in the order of
  /// for_each_in_box over the segment's bounding box grown by `radius`.
  template <class F>
  void for_each_near_segment(const Vector2d& a, const Vector2d& b, double radius, F&& f) const {
    if (points_.empty() || !(radius >= 0.0)) return;
    const Vector2d lo = a.cwiseMin(b).array() - radius, hi = a.cwiseMax(b).array() + radius;
    const double ex = b.x() - a.x(), ey = b.y() - a.y(), ee = ex * ex + ey * ey;
    const double r2 = radius * radius;
    for_each_in_box(lo, hi, [&](const Vector2d& p, int index) {
      const double px = p.x() - a.x(), py = p.y() - a.y();
      const double t = ee > 0.0 ? std::clamp((px * ex + py * ey) / ee, 0.0, 1.0) : 0.0;
      const double dx = px - t * ex, dy = py - t * ey;
      if (dx * dx + dy * dy <= r2) f(p, index);
    });
  }

  std::size_t size() const { return points_.size(); }
  double cell() const { return cell_; }

 private:
  static int clamp_cell(double v, int n) {
    if (!(v > 0.0)) return 0;
    if (v >= n - 1) return n - 1;
    return static_cast<int>(v);
  }
  void build(const PointsRef& points, double cell, const Vector2d* window_lo, const Vector2d* window_hi);
  double cell_ = 1.0, inv_cell_ = 1.0;
  Vector2d origin_ = Vector2d::Zero(), max_ = Vector2d::Zero();
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_;          // (nx·ny + 1) offsets into points_, row-major cells
  std::vector<Vector2d> points_;    // kept points sorted by cell
  std::vector<int> index_;          // original row of each sorted point
};

}  // namespace hyperspring
