// Occupancy grid queries, box merging, boundary extraction, disc inflation and
// the supercover segment test. All index arithmetic is done in cell units
// u = (p − origin)/resolution, so cell (r, c) is [c, c+1) × [r, r+1).
#include "hyperspring/planning/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/validation.hpp"
#include "geometry/geometry_kernel.hpp"

namespace hyperspring {

namespace {

constexpr double kIndexLimit = 1073741824.0;  // 2^30: clamp before casting to int
constexpr double kCellEps = 1e-9;            // supercover widening [cells]

int floor_index(double u) { return static_cast<int>(std::floor(std::clamp(u, -kIndexLimit, kIndexLimit))); }

std::string cell_string(int row, int col) { return "(" + std::to_string(row) + ", " + std::to_string(col) + ")"; }

// True when a blocked cell has an in-bounds, non-blocked 8-neighbour.
bool on_boundary(const OccupancyGrid& g, int r, int c, bool unknown_is_occupied) {
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      if (dr == 0 && dc == 0) continue;
      const int rr = r + dr, cc = c + dc;
      if (g.in_bounds(rr, cc) && !g.blocked(rr, cc, unknown_is_occupied)) return true;
    }
  return false;
}

}  // namespace

OccupancyGrid OccupancyGrid::filled(int rows, int cols, double resolution, const Vector2d& origin, std::int8_t value) {
  if (rows < 0) throw_invalid("rows must be >= 0, got " + std::to_string(rows));
  if (cols < 0) throw_invalid("cols must be >= 0, got " + std::to_string(cols));
  OccupancyGrid g;
  g.rows = rows;
  g.cols = cols;
  g.resolution = resolution;
  g.origin = origin;
  g.cells.assign(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols), value);
  g.validate();
  return g;
}

void OccupancyGrid::validate() const {
  if (rows < 0) throw_invalid("rows must be >= 0, got " + std::to_string(rows));
  if (cols < 0) throw_invalid("cols must be >= 0, got " + std::to_string(cols));
  const std::size_t expected = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  if (cells.size() != expected)
    throw_invalid("cells must hold rows*cols = " + std::to_string(rows) + "*" + std::to_string(cols) + " = " +
                  std::to_string(expected) + " values, got " + std::to_string(cells.size()));
  require_positive("resolution", resolution);
  if (!origin.allFinite())
    throw_invalid("origin must be finite, got (" + format_value(origin.x()) + ", " + format_value(origin.y()) + ")");
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::int8_t v = cells[i];
    if (v != kFree && v != kOccupied && v != kUnknown)
      throw_invalid("cells must be 0 (free), 100 (occupied) or -1 (unknown), got " + std::to_string(int(v)) +
                    " at (row, col) = " + cell_string(int(i / std::size_t(cols)), int(i % std::size_t(cols))));
  }
}

Eigen::Vector2i OccupancyGrid::cell_of(const Vector2d& point) const {
  if (!point.allFinite())
    throw_invalid("point must be finite, got (" + format_value(point.x()) + ", " + format_value(point.y()) + ")");
  const Vector2d u = (point - origin) / resolution;
  return Eigen::Vector2i(floor_index(u.y()), floor_index(u.x()));
}

Vector2d OccupancyGrid::cell_center(int row, int col) const {
  return origin + resolution * Vector2d(col + 0.5, row + 0.5);
}

bool OccupancyGrid::blocked(int row, int col, bool unknown_is_occupied) const {
  if (!in_bounds(row, col)) return true;
  const std::int8_t v = at(row, col);
  return v == kOccupied || (unknown_is_occupied && v == kUnknown);
}

BoxMatrix merge_occupied_boxes(const OccupancyGrid& grid, bool unknown_is_occupied) {
  grid.validate();
  std::vector<char> claimed(grid.cells.size(), 0);
  auto free_to_claim = [&](int r, int c) {
    return grid.blocked(r, c, unknown_is_occupied) && !claimed[std::size_t(r) * grid.cols + c];
  };
  std::vector<Eigen::Vector4i> boxes;  // (row0, col0, row1, col1), inclusive
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) {
      if (!free_to_claim(r, c)) continue;
      int c1 = c;
      while (c1 + 1 < grid.cols && free_to_claim(r, c1 + 1)) ++c1;
      int r1 = r;
      // Extend upwards while the whole run [c, c1] of the next row is blocked and unclaimed.
      while (r1 + 1 < grid.rows) {
        bool full = true;
        for (int k = c; k <= c1 && full; ++k) full = free_to_claim(r1 + 1, k);
        if (!full) break;
        ++r1;
      }
      for (int rr = r; rr <= r1; ++rr)
        for (int k = c; k <= c1; ++k) claimed[std::size_t(rr) * grid.cols + k] = 1;
      boxes.emplace_back(r, c, r1, c1);
      c = c1;
    }
  }
  BoxMatrix out(static_cast<Eigen::Index>(boxes.size()), 4);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Eigen::Vector4i& b = boxes[i];
    const Vector2d lo = grid.origin + grid.resolution * Vector2d(b[1], b[0]);
    const Vector2d hi = grid.origin + grid.resolution * Vector2d(b[3] + 1, b[2] + 1);
    out.row(Eigen::Index(i)) << lo.x(), lo.y(), hi.x(), hi.y();
  }
  return out;
}

std::vector<ConvexPolygon> merge_occupied_cells(const OccupancyGrid& grid, bool unknown_is_occupied) {
  const BoxMatrix boxes = merge_occupied_boxes(grid, unknown_is_occupied);
  std::vector<ConvexPolygon> out(static_cast<std::size_t>(boxes.rows()));
  for (Eigen::Index i = 0; i < boxes.rows(); ++i) {
    const double x0 = boxes(i, 0), y0 = boxes(i, 1), x1 = boxes(i, 2), y1 = boxes(i, 3);
    RowMatrixX2d v(4, 2);
    v << x0, y0, x1, y0, x1, y1, x0, y1;  // counter-clockwise
    out[std::size_t(i)].vertices = std::move(v);
  }
  return out;
}

RowMatrixX2d occupied_boundary_points(const OccupancyGrid& grid, bool unknown_is_occupied) {
  grid.validate();
  std::vector<Vector2d> pts;
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c)
      if (grid.blocked(r, c, unknown_is_occupied) && on_boundary(grid, r, c, unknown_is_occupied))
        pts.push_back(grid.cell_center(r, c));
  RowMatrixX2d out(static_cast<Eigen::Index>(pts.size()), 2);
  for (std::size_t i = 0; i < pts.size(); ++i) out.row(Eigen::Index(i)) = pts[i].transpose();
  return out;
}

OccupancyGrid inflate(const OccupancyGrid& grid, double radius, bool unknown_is_occupied) {
  grid.validate();
  require_non_negative("radius", radius);
  OccupancyGrid out = grid;
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c)
      if (grid.blocked(r, c, unknown_is_occupied)) out.set(r, c, OccupancyGrid::kOccupied);
  if (radius == 0.0) return out;

  // Offsets whose square lies strictly closer than radius to the source square: the gap
  // between squares k cells apart is (|k| − 1)·res along that axis.
  const double rc = radius / grid.resolution;  // radius in cells
  const int reach = static_cast<int>(std::min(std::ceil(rc) + 1.0, double(std::max(grid.rows, grid.cols))));
  std::vector<Eigen::Vector2i> disc;
  for (int dr = -reach; dr <= reach; ++dr)
    for (int dc = -reach; dc <= reach; ++dc) {
      const double gx = std::max(std::abs(dc) - 1, 0), gy = std::max(std::abs(dr) - 1, 0);
      if (gx * gx + gy * gy < rc * rc) disc.emplace_back(dr, dc);
    }
  // Only sources on the boundary of the blocked set matter: any point near an interior
  // blocked cell is at least as near to a boundary cell on the way out.
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c) {
      if (!grid.blocked(r, c, unknown_is_occupied) || !on_boundary(grid, r, c, unknown_is_occupied)) continue;
      for (const Eigen::Vector2i& d : disc) {
        const int rr = r + d.x(), cc = c + d.y();
        if (grid.in_bounds(rr, cc)) out.set(rr, cc, OccupancyGrid::kOccupied);
      }
    }
  return out;
}

bool segment_free(const OccupancyGrid& grid, const Vector2d& a, const Vector2d& b, bool unknown_is_occupied) {
  if (!a.allFinite()) throw_invalid("a must be finite, got (" + format_value(a.x()) + ", " + format_value(a.y()) + ")");
  if (!b.allFinite()) throw_invalid("b must be finite, got (" + format_value(b.x()) + ", " + format_value(b.y()) + ")");
  const Vector2d ua = (a - grid.origin) / grid.resolution, ub = (b - grid.origin) / grid.resolution;
  // Both ends must lie on the grid (this also bounds the loops below by the grid size).
  const Eigen::Vector2i ca = grid.cell_of(a), cb = grid.cell_of(b);
  if (!grid.in_bounds(ca.x(), ca.y()) || !grid.in_bounds(cb.x(), cb.y())) return false;
  const double xmin = std::min(ua.x(), ub.x()), xmax = std::max(ua.x(), ub.x());
  const double dx = ub.x() - ua.x(), dy = ub.y() - ua.y();
  const int c0 = floor_index(xmin - kCellEps), c1 = floor_index(xmax + kCellEps);
  for (int c = c0; c <= c1; ++c) {
    // Part of the segment inside column c: x ∈ [max(xmin, c), min(xmax, c + 1)].
    double y_lo, y_hi;
    if (std::abs(dx) <= kCellEps) {
      y_lo = std::min(ua.y(), ub.y());
      y_hi = std::max(ua.y(), ub.y());
    } else {
      const double xl = std::max(xmin, double(c) - kCellEps), xr = std::min(xmax, double(c + 1) + kCellEps);
      const double tl = std::clamp((xl - ua.x()) / dx, 0.0, 1.0), tr = std::clamp((xr - ua.x()) / dx, 0.0, 1.0);
      const double yl = ua.y() + tl * dy, yr = ua.y() + tr * dy;
      y_lo = std::min(yl, yr);
      y_hi = std::max(yl, yr);
    }
    const int r0 = floor_index(y_lo - kCellEps), r1 = floor_index(y_hi + kCellEps);
    for (int r = r0; r <= r1; ++r)
      if (grid.blocked(r, c, unknown_is_occupied)) return false;
  }
  return true;
}

namespace {

// The base grid of rasterize: the first map's cells, or a free grid over [lower, upper].
OccupancyGrid raster_base(const std::vector<OccupancyGrid>& maps, const Vector2d& lower, const Vector2d& upper,
                          double resolution) {
  if (!maps.empty()) {
    maps.front().validate();
    return maps.front();
  }
  require_positive("resolution", resolution);
  if (!lower.allFinite() || !upper.allFinite() || !(upper.x() > lower.x()) || !(upper.y() > lower.y()))
    throw_invalid("rasterize: upper must exceed lower in x and y, got lower (" + format_value(lower.x()) + ", " +
                  format_value(lower.y()) + "), upper (" + format_value(upper.x()) + ", " + format_value(upper.y()) +
                  ")");
  const double cols = std::ceil((upper.x() - lower.x()) / resolution - 1e-9);
  const double rows = std::ceil((upper.y() - lower.y()) / resolution - 1e-9);
  if (cols * rows > 4e8) throw_invalid("rasterize: the grid would have more than 4e8 cells; raise resolution");
  return OccupancyGrid::filled(static_cast<int>(rows), static_cast<int>(cols), resolution, lower);
}

// Marks every cell whose centre lies within `margin` of the polygon (signed distance).
void burn_polygon(OccupancyGrid* g, const ConvexPolygon& poly, double margin) {
  const Eigen::Array2d lo = poly.vertices.colwise().minCoeff().transpose().array() - margin;
  const Eigen::Array2d hi = poly.vertices.colwise().maxCoeff().transpose().array() + margin;
  const Eigen::Vector2i c0 = g->cell_of(lo.matrix()), c1 = g->cell_of(hi.matrix());
  for (int r = std::max(0, c0.x()); r <= std::min(g->rows - 1, c1.x()); ++r)
    for (int c = std::max(0, c0.y()); c <= std::min(g->cols - 1, c1.y()); ++c) {
      const Vector2d p = g->cell_center(r, c);
      if ((p.array() < lo).any() || (p.array() > hi).any()) continue;
      if (detail::point_polygon_signed_distance(p, poly.vertices, nullptr) <= margin) g->set(r, c, OccupancyGrid::kOccupied);
    }
}

void burn_circle(OccupancyGrid* g, const Circle& circle, double margin) {
  const double reach = circle.radius + margin;
  const Eigen::Vector2i c0 = g->cell_of(circle.center - Vector2d::Constant(reach));
  const Eigen::Vector2i c1 = g->cell_of(circle.center + Vector2d::Constant(reach));
  for (int r = std::max(0, c0.x()); r <= std::min(g->rows - 1, c1.x()); ++r)
    for (int c = std::max(0, c0.y()); c <= std::min(g->cols - 1, c1.y()); ++c) {
      const Vector2d d = g->cell_center(r, c) - circle.center;
      if (std::hypot(d.x(), d.y()) <= reach) g->set(r, c, OccupancyGrid::kOccupied);
    }
}

// Marks the cells whose centres fall on a blocked cell of another map.
void burn_map(OccupancyGrid* g, const OccupancyGrid& other, bool unknown_is_occupied) {
  other.validate();
  for (int r = 0; r < g->rows; ++r)
    for (int c = 0; c < g->cols; ++c) {
      const Eigen::Vector2i rc = other.cell_of(g->cell_center(r, c));
      if (!other.in_bounds(rc.x(), rc.y())) continue;
      const std::int8_t v = other.at(rc.x(), rc.y());
      if (v == OccupancyGrid::kOccupied || (unknown_is_occupied && v == OccupancyGrid::kUnknown))
        g->set(r, c, OccupancyGrid::kOccupied);
    }
}

}  // namespace

OccupancyGrid rasterize(const Obstacles& shapes, const std::vector<OccupancyGrid>& maps, bool unknown_is_occupied,
                        const Vector2d& lower, const Vector2d& upper, double resolution) {
  Obstacles checked = shapes;
  checked.points.resize(0, 2);
  validate_obstacles(checked);
  OccupancyGrid g = raster_base(maps, lower, upper, resolution);
  const double margin = g.resolution * std::sqrt(0.5);
  for (const ConvexPolygon& p : shapes.polygons) burn_polygon(&g, p, margin);
  for (const Circle& c : shapes.circles) burn_circle(&g, c, margin);
  for (std::size_t i = 1; i < maps.size(); ++i) burn_map(&g, maps[i], unknown_is_occupied);
  if (unknown_is_occupied)
    for (std::int8_t& v : g.cells)
      if (v == OccupancyGrid::kUnknown) v = OccupancyGrid::kOccupied;
  return g;
}

}  // namespace hyperspring
