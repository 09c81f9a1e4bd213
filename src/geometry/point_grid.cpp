// Uniform grid over points: counting sort by cell, row-major, contiguous. A
// windowed grid is the grid of the kept points alone (its lattice follows them).
#include "geometry/point_grid.hpp"

#include <algorithm>

#include "common/validation.hpp"

namespace hyperspring {

PointGrid::PointGrid(const PointsRef& points, double cell) { build(points, cell, nullptr, nullptr); }

PointGrid::PointGrid(const PointsRef& points, double cell, const Vector2d& window_lo, const Vector2d& window_hi) {
  build(points, cell, &window_lo, &window_hi);
}

void PointGrid::build(const PointsRef& points, double cell, const Vector2d* window_lo, const Vector2d* window_hi) {
  require_positive("cell", cell);
  // The kept points: all, or those inside the window (one pass, two comparisons each).
  std::vector<int> kept;
  Eigen::Index m = points.rows();
  if (window_lo) {
    const double x0 = window_lo->x(), x1 = window_hi->x(), y0 = window_lo->y(), y1 = window_hi->y();
    kept.reserve(static_cast<std::size_t>(std::min<Eigen::Index>(m, 4096)));
    const double* p = points.data();
    const Eigen::Index stride = points.outerStride();
    for (Eigen::Index i = 0; i < m; ++i, p += stride)
      if (p[0] >= x0 && p[0] <= x1 && p[1] >= y0 && p[1] <= y1) kept.push_back(static_cast<int>(i));
    m = static_cast<Eigen::Index>(kept.size());
  }
  if (m == 0) return;
  auto row = [&](Eigen::Index j) -> Eigen::Index { return window_lo ? kept[j] : j; };
  // Bounds in locals (the members would be stored back on every iteration).
  double x_lo = points(row(0), 0), y_lo = points(row(0), 1), x_hi = x_lo, y_hi = y_lo;
  for (Eigen::Index j = 1; j < m; ++j) {
    const Eigen::Index i = row(j);
    const double x = points(i, 0), y = points(i, 1);
    x_lo = std::min(x_lo, x);
    x_hi = std::max(x_hi, x);
    y_lo = std::min(y_lo, y);
    y_hi = std::max(y_hi, y);
  }
  origin_ = Vector2d(x_lo, y_lo);
  max_ = Vector2d(x_hi, y_hi);
  const Vector2d extent = (max_ - origin_).cwiseMax(1e-9);
  const double max_cells = std::max<double>(4096.0, 4.0 * double(m));
  cell_ = std::max(cell, std::sqrt(extent.x() * extent.y() / max_cells));
  // Keep each axis below max_cells too (a long thin cloud).
  cell_ = std::max({cell_, extent.x() / max_cells, extent.y() / max_cells});
  inv_cell_ = 1.0 / cell_;
  nx_ = std::max(1, static_cast<int>(std::floor(extent.x() * inv_cell_)) + 1);
  ny_ = std::max(1, static_cast<int>(std::floor(extent.y() * inv_cell_)) + 1);
  std::vector<int> cell_of(static_cast<std::size_t>(m));
  start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (Eigen::Index j = 0; j < m; ++j) {
    const Eigen::Index i = row(j);
    const int cx = clamp_cell((points(i, 0) - origin_.x()) * inv_cell_, nx_);
    const int cy = clamp_cell((points(i, 1) - origin_.y()) * inv_cell_, ny_);
    cell_of[j] = cy * nx_ + cx;
    ++start_[cell_of[j] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  points_.resize(static_cast<std::size_t>(m));
  index_.resize(static_cast<std::size_t>(m));
  for (Eigen::Index j = 0; j < m; ++j) {
    const Eigen::Index i = row(j);
    const int k = fill[cell_of[j]]++;
    points_[k] = points.row(i).transpose();
    index_[k] = static_cast<int>(i);
  }
}

}  // namespace hyperspring
