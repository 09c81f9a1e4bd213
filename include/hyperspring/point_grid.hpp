// A uniform grid over a fixed set of 2-D points for box queries: built once
// (O(M), counting sort into contiguous cells), queried without allocation.
// The optimiser uses it so that obstacle points far from the object cost nothing.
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

  /// Calls f(point, index) for every point with lo ≤ point ≤ hi (component-wise)
  /// — and possibly a few more near the box, which f must tolerate.
  template <class F>
  void for_each_in_box(const Vector2d& lo, const Vector2d& hi, F&& f) const {
    if (points_.empty()) return;
    const int cx0 = clamp_cell((lo.x() - origin_.x()) * inv_cell_, nx_), cx1 = clamp_cell((hi.x() - origin_.x()) * inv_cell_, nx_);
    const int cy0 = clamp_cell((lo.y() - origin_.y()) * inv_cell_, ny_), cy1 = clamp_cell((hi.y() - origin_.y()) * inv_cell_, ny_);
    if (hi.x() < origin_.x() || hi.y() < origin_.y() || lo.x() > max_.x() || lo.y() > max_.y()) return;
    for (int cy = cy0; cy <= cy1; ++cy) {
      const int row = cy * nx_;
      for (int k = start_[row + cx0]; k < start_[row + cx1 + 1]; ++k) f(points_[k], index_[k]);
    }
  }

  std::size_t size() const { return points_.size(); }
  double cell() const { return cell_; }

 private:
  static int clamp_cell(double v, int n) {
    if (!(v > 0.0)) return 0;
    if (v >= n - 1) return n - 1;
    return static_cast<int>(v);
  }
  double cell_ = 1.0, inv_cell_ = 1.0;
  Vector2d origin_ = Vector2d::Zero(), max_ = Vector2d::Zero();
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_;          // (nx·ny + 1) offsets into points_, row-major cells
  std::vector<Vector2d> points_;    // points sorted by cell
  std::vector<int> index_;          // original row of each sorted point
};

}  // namespace hyperspring
