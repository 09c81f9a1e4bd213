// Neighbour and candidate lists of the optimiser's obstacle queries: the hit
// buffer that orders a grid query's points by input row, the obstacle grid over
// the window any update can reach, and the per-pathway-point candidate (Verlet)
// lists of the hyperelliptic model. Private; no allocation after construction.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/point_grid.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring::detail {

/// One point a query found: its input row and (local or world) coordinates.
struct Hit {
  int index;
  double x, y;
};

/// The points a query finds, sorted by input row before they are summed: the sum's
/// order (and so every bit of the result) is the input order, whatever the grid's
/// cells and whatever points outside the window were dropped. A query never finds
/// more points than the grid holds: sized once, no allocation after.
class HitBuffer {
 public:
  explicit HitBuffer(std::size_t capacity = 0) : storage_(capacity) {}
  void clear() { n_ = 0; }
  void push_back(const Hit& h) { storage_[n_++] = h; }
  Hit* begin() { return storage_.data(); }
  Hit* end() { return storage_.data() + n_; }
  std::size_t size() const { return n_; }
  void sort_by_index() { std::sort(begin(), end(), [](const Hit& p, const Hit& q) { return p.index < q.index; }); }

 private:
  std::vector<Hit> storage_;
  std::size_t n_ = 0;
};

/// The grid of the obstacle points some update could ever see. A point P_i moves at
/// most 2·max_step per update (spring step + push, each bounded) and is updated at
/// most `iterations` times; `reach` [m] is how far from P_i the model's queries
/// reach. Dropping the other points changes nothing. `cell` is clamped to ≥ 1e-3.
inline PointGrid reachable_obstacle_grid(const PointsRef& obstacles, const PointsRef& P, double max_step,
                                         int iterations, double reach, double cell) {
  if (obstacles.rows() == 0) return PointGrid();
  const double travel = 2.0 * max_step * iterations;
  const double inflate = (travel + reach) * (1.0 + 1e-9) + 1e-9;
  const Vector2d window_lo = P.colwise().minCoeff().transpose().array() - inflate;
  const Vector2d window_hi = P.colwise().maxCoeff().transpose().array() + inflate;
  return PointGrid(obstacles, std::max(cell, 1e-3), window_lo, window_hi);
}

/// An obstacle point in the frame of the object centred at c with heading e. Every
/// query uses this same expression, so a point gets the same bits on every path.
inline Vector2d to_local(const Vector2d& o, const Vector2d& c, const Vector2d& e) {
  const Vector2d rel = o - c;
  return Vector2d(e.x() * rel.x() + e.y() * rel.y(), -e.y() * rel.x() + e.x() * rel.y());
}

/// The object-local rectangle |x| ≤ cull_x, |y| ≤ cull_y, optionally grown.
struct CullBox {
  double cull_x = 0.0, cull_y = 0.0;
  bool inside(const Vector2d& local, double grow_x = 0.0, double grow_y = 0.0) const {
    return std::abs(local.x()) <= cull_x + grow_x && std::abs(local.y()) <= cull_y + grow_y;
  }
};

/// Per-point candidate (Verlet) lists. The list of point i holds, in input order,
/// the obstacle points within the cull box grown by (margin_x, margin_y) around the
/// pose it was built at. It stays valid while the current cull box lies inside that
/// grown one (the test is exact for rectangles, with a small slack for rounding):
/// no point can then have entered the box from outside the list. Margins of
/// 0.25–3 max_step along and across were tried: the cost was flat between 0.25 and
/// 1 (docs/performance.md). Storage is reserved at a list's first build; a later
/// list that would not fit is refused (the caller falls back to the grid query).
class CandidateLists {
 public:
  CandidateLists(std::size_t points, const CullBox& box, double margin_x, double margin_y)
      : lists_(points), box_(box), margin_x_(margin_x), margin_y_(margin_y) {}

  std::size_t size() const { return lists_.size(); }
  double margin_x() const { return margin_x_; }
  double margin_y() const { return margin_y_; }

  /// Is the cull box at (c, e) inside list i's grown box? In the list's frame the
  /// current one is centred at d with axes turned by Δ (cos Δ = e·e0, sin Δ = e0 × e);
  /// its extent along x is |d_x| + cull_x|cos Δ| + cull_y|sin Δ|.
  bool covers(std::size_t i, const Vector2d& c, const Vector2d& e) const {
    const List& L = lists_[i];
    if (!L.valid) return false;
    const double cull_x = box_.cull_x, cull_y = box_.cull_y;
    const Vector2d rel = c - L.c;
    const double dx = L.e.x() * rel.x() + L.e.y() * rel.y(), dy = -L.e.y() * rel.x() + L.e.x() * rel.y();
    const double cosd = std::abs(L.e.x() * e.x() + L.e.y() * e.y()), sind = std::abs(L.e.x() * e.y() - L.e.y() * e.x());
    const double slack = 1e-9 * (1.0 + cull_x + cull_y + std::abs(c.x()) + std::abs(c.y()));
    return std::abs(dx) + cull_x * cosd + cull_y * sind <= cull_x + margin_x_ - slack &&
           std::abs(dy) + cull_x * sind + cull_y * cosd <= cull_y + margin_y_ - slack;
  }

  /// Rebuilds list i at (c, e) from hits holding world coordinates in input order.
  /// False (the list invalidated) when they do not fit its storage; `max_points`
  /// bounds the storage reserved at the first build.
  bool rebuild(std::size_t i, HitBuffer& hits, std::size_t max_points, const Vector2d& c, const Vector2d& e) {
    List& L = lists_[i];
    if (L.points.empty()) L.points.resize(std::min(max_points, 2 * hits.size() + 64));  // first build
    if (hits.size() > L.points.size()) {
      L.valid = false;
      return false;
    }
    L.n = hits.size();
    Candidate* out = L.points.data();
    for (const Hit& h : hits) *out++ = {h.x, h.y, h.index};
    L.c = c;
    L.e = e;
    L.valid = true;
    return true;
  }

  /// Calls f(local) for the points of list i inside the cull box at (c, e), in list order.
  template <class F>
  void for_each_listed(std::size_t i, const Vector2d& c, const Vector2d& e, F&& f) const {
    const List& L = lists_[i];
    for (const Candidate* it = L.points.data(); it != L.points.data() + L.n; ++it) {
      const Vector2d local = to_local(Vector2d(it->x, it->y), c, e);
      if (box_.inside(local)) f(local);
    }
  }

 private:
  struct Candidate {
    double x, y;
    int index;
  };
  struct List {
    std::vector<Candidate> points;  // sized at the first build; the first n are the list
    std::size_t n = 0;
    Vector2d c = Vector2d::Zero(), e = Vector2d(1.0, 0.0);  // the pose it was built at
    bool valid = false;
  };
  std::vector<List> lists_;
  CullBox box_;
  double margin_x_, margin_y_;
};

}  // namespace hyperspring::detail
