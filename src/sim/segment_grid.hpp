// Private: a uniform grid over axis-aligned boxes, walked along a segment cell by cell in the
// order the segment enters them (a 2-D DDA). The laser's static obstacle index
// (laser_index.hpp) lists the candidates of a ray with it: every box that overlaps a cell the
// segment crosses is named once, at the first such cell, together with the segment parameter at
// which that cell is entered, so a caller can stop once nothing farther can matter.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "hyperspring/types.hpp"

namespace hyperspring::detail {

class SegmentGrid {
 public:
  struct Box {
    Vector2d lo = Vector2d::Zero(), hi = Vector2d::Zero();  ///< corners [m], lo <= hi
  };

  /// Indexes `boxes` (index = position in the vector) with cells of about `cell` metres, at
  /// most `max_cells` cells (larger cells then). No boxes: an empty grid that names nothing.
  void build(const std::vector<Box>& boxes, double cell, std::size_t max_cells = std::size_t{1} << 20);

  bool empty() const { return boxes_ == 0; }
  std::size_t boxes() const { return boxes_; }
  double cell_size() const { return h_; }

  /// Walks the segment a + s (b − a), s in [0, 1]: for each cell it crosses, in order of entry,
  /// calls enter(s_entry) (false stops the walk) and then visit(index) for every box listed in
  /// the cell that no earlier cell of this walk listed. A box that overlaps the segment is
  /// always named (up to rounding at cell borders well below a box's margin: callers inflate).
  template <class Enter, class Visit>
  void walk(const Vector2d& a, const Vector2d& b, Enter&& enter, Visit&& visit) const;

  /// Calls visit(index) once for every box listed in a cell that the rectangle [lo, hi] overlaps
  /// (every box that overlaps the rectangle, and some near it).
  template <class Visit>
  void for_each_in(const Vector2d& lo, const Vector2d& hi, Visit&& visit) const;

 private:
  struct Span {
    double s0 = 0.0, s1 = 0.0;
    int ix = 0, iy = 0;
  };
  bool clip(const Vector2d& a, const Vector2d& d, Span* span) const;
  void next_walk() const;
  int clamp_x(double x) const;
  int clamp_y(double y) const;

  Vector2d lo_ = Vector2d::Zero();
  double h_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::size_t boxes_ = 0;
  std::vector<std::uint32_t> start_;  // CSR: cell c lists items_[start_[c] .. start_[c + 1])
  std::vector<std::uint32_t> items_;
  mutable std::vector<std::uint32_t> seen_;  // per box: the walk that last named it
  mutable std::uint32_t walk_id_ = 0;
};

template <class Enter, class Visit>
void SegmentGrid::walk(const Vector2d& a, const Vector2d& b, Enter&& enter, Visit&& visit) const {
  if (boxes_ == 0) return;
  const Vector2d d = b - a;
  Span sp;
  if (!clip(a, d, &sp)) return;
  next_walk();
  const int step_x = d.x() > 0.0 ? 1 : (d.x() < 0.0 ? -1 : 0);
  const int step_y = d.y() > 0.0 ? 1 : (d.y() < 0.0 ? -1 : 0);
  constexpr double kNever = 1e300;
  // Segment parameter at which the walk crosses the next cell border in x and in y.
  const auto next_border = [&](int i, int step, double a0, double d0, double lo) {
    if (step == 0) return kNever;
    const double border = lo + h_ * static_cast<double>(step > 0 ? i + 1 : i);
    return (border - a0) / d0;
  };
  double t_x = next_border(sp.ix, step_x, a.x(), d.x(), lo_.x());
  double t_y = next_border(sp.iy, step_y, a.y(), d.y(), lo_.y());
  const double dt_x = step_x != 0 ? h_ / std::abs(d.x()) : kNever;
  const double dt_y = step_y != 0 ? h_ / std::abs(d.y()) : kNever;
  double s = sp.s0;
  int ix = sp.ix, iy = sp.iy;
  while (true) {
    if (!enter(s)) return;
    const std::size_t c = static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix);
    for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
      const std::uint32_t i = items_[k];
      if (seen_[i] == walk_id_) continue;
      seen_[i] = walk_id_;
      visit(static_cast<std::size_t>(i));
    }
    if (t_x <= t_y) {
      s = t_x;
      ix += step_x;
      t_x += dt_x;
    } else {
      s = t_y;
      iy += step_y;
      t_y += dt_y;
    }
    if (s > sp.s1 || ix < 0 || ix >= nx_ || iy < 0 || iy >= ny_) return;
  }
}

template <class Visit>
void SegmentGrid::for_each_in(const Vector2d& lo, const Vector2d& hi, Visit&& visit) const {
  if (boxes_ == 0 || !(lo.x() <= lo_.x() + h_ * nx_ && lo.y() <= lo_.y() + h_ * ny_ && hi.x() >= lo_.x() &&
                       hi.y() >= lo_.y()))
    return;
  next_walk();
  const int x0 = clamp_x(lo.x()), x1 = clamp_x(hi.x()), y0 = clamp_y(lo.y()), y1 = clamp_y(hi.y());
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const std::size_t c = static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x);
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
        const std::uint32_t i = items_[k];
        if (seen_[i] == walk_id_) continue;
        seen_[i] = walk_id_;
        visit(static_cast<std::size_t>(i));
      }
    }
}

}  // namespace hyperspring::detail
