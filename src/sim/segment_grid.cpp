// The segment grid: CSR cell lists over boxes and the clipping of a segment to the grid.
#include "sim/segment_grid.hpp"

#include <limits>
#include <stdexcept>

namespace hyperspring::detail {

void SegmentGrid::build(const std::vector<Box>& boxes, double cell, std::size_t max_cells) {
  boxes_ = boxes.size();
  start_.clear();
  items_.clear();
  seen_.assign(boxes_, 0u);
  walk_id_ = 0;
  nx_ = ny_ = 0;
  if (boxes_ == 0) return;
  if (boxes_ >= std::numeric_limits<std::uint32_t>::max()) throw std::length_error("segment grid: too many boxes");
  Vector2d lo = boxes[0].lo, hi = boxes[0].hi;
  for (const Box& b : boxes) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  const Vector2d size = (hi - lo).cwiseMax(Vector2d::Constant(1e-9));
  h_ = std::max(cell, 1e-6);
  // Larger cells until the grid fits max_cells (a sparse world spread over a large area).
  while ((std::ceil(size.x() / h_) + 1.0) * (std::ceil(size.y() / h_) + 1.0) > static_cast<double>(max_cells)) h_ *= 2.0;
  lo_ = lo;
  nx_ = static_cast<int>(std::ceil(size.x() / h_)) + 1;
  ny_ = static_cast<int>(std::ceil(size.y() / h_)) + 1;
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  std::vector<std::uint32_t> count(cells + 1, 0u);
  const auto for_cells = [&](const Box& b, auto&& f) {
    const int x0 = clamp_x(b.lo.x()), x1 = clamp_x(b.hi.x()), y0 = clamp_y(b.lo.y()), y1 = clamp_y(b.hi.y());
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) f(static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x));
  };
  for (const Box& b : boxes) for_cells(b, [&](std::size_t c) { ++count[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  start_ = count;
  items_.resize(start_[cells]);
  for (std::size_t i = 0; i < boxes_; ++i)
    for_cells(boxes[i], [&](std::size_t c) { items_[count[c]++] = static_cast<std::uint32_t>(i); });
}

void SegmentGrid::next_walk() const {
  if (++walk_id_ == 0) {  // wrapped: forget every earlier walk
    std::fill(seen_.begin(), seen_.end(), 0u);
    walk_id_ = 1;
  }
}

int SegmentGrid::clamp_x(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - lo_.x()) / h_)), 0, nx_ - 1);
}

int SegmentGrid::clamp_y(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - lo_.y()) / h_)), 0, ny_ - 1);
}

// The part [s0, s1] of a + s d, s in [0, 1], inside the grid's extent, and its first cell.
bool SegmentGrid::clip(const Vector2d& a, const Vector2d& d, Span* span) const {
  double s0 = 0.0, s1 = 1.0;
  const Vector2d hi = lo_ + h_ * Vector2d(nx_, ny_);
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < lo_[k] || a[k] > hi[k]) return false;
      continue;
    }
    double u = (lo_[k] - a[k]) / d[k], v = (hi[k] - a[k]) / d[k];
    if (u > v) std::swap(u, v);
    s0 = std::max(s0, u);
    s1 = std::min(s1, v);
  }
  if (!(s0 <= s1)) return false;
  const Vector2d p = a + s0 * d;
  span->s0 = s0;
  span->s1 = s1;
  span->ix = clamp_x(p.x());
  span->iy = clamp_y(p.y());
  return true;
}

}  // namespace hyperspring::detail
