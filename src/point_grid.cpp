// Uniform grid over points: counting sort by cell, row-major, contiguous.
#include "hyperspring/point_grid.hpp"

#include "hyperspring/validation.hpp"

namespace hyperspring {

PointGrid::PointGrid(const PointsRef& points, double cell) {
  require_positive("cell", cell);
  const Eigen::Index m = points.rows();
  if (m == 0) return;
  origin_ = points.colwise().minCoeff().transpose();
  max_ = points.colwise().maxCoeff().transpose();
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
  for (Eigen::Index i = 0; i < m; ++i) {
    const int cx = clamp_cell((points(i, 0) - origin_.x()) * inv_cell_, nx_);
    const int cy = clamp_cell((points(i, 1) - origin_.y()) * inv_cell_, ny_);
    cell_of[i] = cy * nx_ + cx;
    ++start_[cell_of[i] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  points_.resize(static_cast<std::size_t>(m));
  index_.resize(static_cast<std::size_t>(m));
  for (Eigen::Index i = 0; i < m; ++i) {
    const int k = fill[cell_of[i]]++;
    points_[k] = points.row(i).transpose();
    index_[k] = static_cast<int>(i);
  }
}

}  // namespace hyperspring
