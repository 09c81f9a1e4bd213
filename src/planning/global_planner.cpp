// Global planner: A* over the inflated occupancy grid, greedy line-of-sight
// shortcutting with supercover segment tests, arc-length resampling and
// headings. Search costs are in cells (1 and √2); the result is in metres.
#include "hyperspring/planning/global_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <string>
#include <vector>

#include "common/validation.hpp"
#include "hyperspring/cancellation.hpp"

namespace hyperspring {

namespace {

constexpr double kSqrt2 = 1.4142135623730951;

std::string point_string(const Vector2d& p) { return "(" + format_value(p.x()) + ", " + format_value(p.y()) + ")"; }

// ---- search ---------------------------------------------------------------------------------

struct Node {
  double f, h;
  int index;
  // Min-heap order: lower f, then lower h (nearer the goal), then lower index.
  bool operator>(const Node& o) const {
    if (f != o.f) return f > o.f;
    if (h != o.h) return h > o.h;
    return index > o.index;
  }
};

double heuristic(int r, int c, int gr, int gc, bool diagonal) {
  const double dr = std::abs(r - gr), dc = std::abs(c - gc);
  if (!diagonal) return dr + dc;
  return std::max(dr, dc) + (kSqrt2 - 1.0) * std::min(dr, dc);  // octile
}

// Step-cost factor for entering a cell inside the margin zone (free in g, blocked in `margin`).
constexpr double kMarginPenalty = 4.0;

// A* cell path from start to goal (inclusive), or empty when none exists. With `margin`, steps into
// its blocked-but-free-in-g cells cost (1 + kMarginPenalty) times more: the path keeps away from
// obstacles where there is room and still passes narrow gaps. Costs only grow, so the octile
// heuristic stays admissible.
std::vector<int> astar(const OccupancyGrid& g, const OccupancyGrid* margin, bool unknown_is_occupied, bool diagonal,
                       int start, int goal, Eigen::Index* expanded) {
  const int cols = g.cols;
  const std::size_t n = g.cells.size();
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<char> closed(n, 0);
  std::priority_queue<Node, std::vector<Node>, std::greater<Node>> open;
  const int gr = goal / cols, gc = goal % cols;
  cost[std::size_t(start)] = 0.0;
  open.push({heuristic(start / cols, start % cols, gr, gc, diagonal), 0.0, start});
  static const int kDr[8] = {0, 1, 0, -1, 1, 1, -1, -1};
  static const int kDc[8] = {1, 0, -1, 0, 1, -1, -1, 1};
  const int moves = diagonal ? 8 : 4;
  while (!open.empty()) {
    const Node node = open.top();
    open.pop();
    if (closed[std::size_t(node.index)]) continue;
    closed[std::size_t(node.index)] = 1;
    if ((++*expanded & 4095) == 0) poll_cancellation();  // a caller's check (Ctrl-C) every 4096 cells
    if (node.index == goal) break;
    const int r = node.index / cols, c = node.index % cols;
    for (int k = 0; k < moves; ++k) {
      const int rr = r + kDr[k], cc = c + kDc[k];
      if (g.blocked(rr, cc, unknown_is_occupied)) continue;
      // No corner cutting: a diagonal step needs both orthogonal neighbours free, so the
      // straight move between the two centres stays inside free cells.
      if (k >= 4 && (g.blocked(r, cc, unknown_is_occupied) || g.blocked(rr, c, unknown_is_occupied))) continue;
      const int next = rr * cols + cc;
      if (closed[std::size_t(next)]) continue;
      double step = k >= 4 ? kSqrt2 : 1.0;
      if (margin && margin->blocked(rr, cc, unknown_is_occupied)) step *= 1.0 + kMarginPenalty;
      const double tentative = cost[std::size_t(node.index)] + step;
      if (tentative < cost[std::size_t(next)]) {
        cost[std::size_t(next)] = tentative;
        parent[std::size_t(next)] = node.index;
        const double h = heuristic(rr, cc, gr, gc, diagonal);
        open.push({tentative + h, h, next});
      }
    }
  }
  if (!closed[std::size_t(goal)]) return {};
  std::vector<int> cells;
  for (int v = goal; v != -1; v = parent[std::size_t(v)]) cells.push_back(v);
  std::reverse(cells.begin(), cells.end());
  return cells;
}

// Greedy line of sight: from each anchor, extend to the farthest vertex reachable in a straight
// segment. When `preferred` is given, segments free in it are tried first (they keep a margin
// for the resampled chords); otherwise (or where it admits no step) segments free in `base`.
RowMatrixX2d shortcut_path(const RowMatrixX2d& verts, const OccupancyGrid& base, const OccupancyGrid* preferred,
                           bool unknown_is_occupied) {
  const Eigen::Index n = verts.rows();
  std::vector<Eigen::Index> keep{0};
  Eigen::Index i = 0;
  auto reach = [&](const OccupancyGrid& g, Eigen::Index from) {
    Eigen::Index j = from + 1;
    while (j + 1 < n && segment_free(g, verts.row(from).transpose(), verts.row(j + 1).transpose(), unknown_is_occupied))
      ++j;
    return j;
  };
  while (i < n - 1) {
    Eigen::Index j = i + 1;
    if (preferred && segment_free(*preferred, verts.row(i).transpose(), verts.row(i + 1).transpose(), unknown_is_occupied))
      j = reach(*preferred, i);
    else
      j = reach(base, i);
    keep.push_back(j);
    i = j;
  }
  RowMatrixX2d out(static_cast<Eigen::Index>(keep.size()), 2);
  for (std::size_t k = 0; k < keep.size(); ++k) out.row(Eigen::Index(k)) = verts.row(keep[k]);
  return out;
}

// Number of resampled points or chords not entirely in free cells.
int blocked_pieces(const RowMatrixX2d& path, const OccupancyGrid& g, bool unknown_is_occupied) {
  int bad = 0;
  for (Eigen::Index i = 0; i + 1 < path.rows(); ++i)
    if (!segment_free(g, path.row(i).transpose(), path.row(i + 1).transpose(), unknown_is_occupied)) ++bad;
  return bad;
}

void check_endpoint(const char* name, const Vector2d& p, const OccupancyGrid& inflated, bool unknown_is_occupied,
                    double clearance) {
  const Eigen::Vector2i cell = inflated.cell_of(p);
  if (!inflated.in_bounds(cell.x(), cell.y())) {
    const Vector2d hi = inflated.origin + inflated.extent();
    throw_invalid(std::string(name) + " " + point_string(p) + " is outside the grid, which covers x in [" +
                  format_value(inflated.origin.x()) + ", " + format_value(hi.x()) + "), y in [" +
                  format_value(inflated.origin.y()) + ", " + format_value(hi.y()) + ") [m]");
  }
  if (inflated.blocked(cell.x(), cell.y(), unknown_is_occupied))
    throw_invalid(std::string(name) + " " + point_string(p) + " lies in cell (" + std::to_string(cell.x()) + ", " +
                  std::to_string(cell.y()) + "), which is blocked after inflating the map by clearance = " +
                  format_value(clearance) + " m");
}

}  // namespace

void PlannerSettings::validate() const {
  require_non_negative("clearance", clearance);
  if (points < 2) throw_invalid("points must be >= 2, got " + std::to_string(points));
  if (heading_rule != HeadingRule::tangent && heading_rule != HeadingRule::interpolate)
    throw_invalid("heading_rule must be tangent or interpolate, got " + std::to_string(int(heading_rule)));
}

PlannerResult plan_path(const OccupancyGrid& grid, const Vector2d& start, const Vector2d& goal,
                        const PlannerSettings& settings, std::optional<double> start_heading,
                        std::optional<double> goal_heading) {
  grid.validate();
  settings.validate();
  if (!start.allFinite()) throw_invalid("start must be finite, got " + point_string(start));
  if (!goal.allFinite()) throw_invalid("goal must be finite, got " + point_string(goal));
  if (start_heading) require_finite("start_heading", *start_heading);
  if (goal_heading) require_finite("goal_heading", *goal_heading);
  if (settings.heading_rule == HeadingRule::interpolate && !(start_heading && goal_heading))
    throw_invalid(std::string("heading_rule interpolate needs both start_heading and goal_heading, got ") +
                  (start_heading ? "" : "no start_heading") + (!start_heading && !goal_heading ? " and " : "") +
                  (goal_heading ? "" : "no goal_heading"));
  if (start == goal) throw_invalid("goal must differ from start, got both " + point_string(start));

  const bool unk = settings.unknown_is_occupied;
  PlannerResult result;
  result.inflated = inflate(grid, settings.clearance, unk);
  const OccupancyGrid& g = result.inflated;
  check_endpoint("start", start, g, unk, settings.clearance);
  check_endpoint("goal", goal, g, unk, settings.clearance);

  const Eigen::Vector2i sc = g.cell_of(start), gc = g.cell_of(goal);
  const int s_idx = sc.x() * g.cols + sc.y(), g_idx = gc.x() * g.cols + gc.y();

  // One attempt: search (optionally keeping a margin), shortcut, resample, count blocked chords.
  struct Attempt {
    RowMatrixX2d grid_path, shortcut, path;
    int bad = 0;
  };
  auto run = [&](const OccupancyGrid* margin) {
    Attempt a;
    const std::vector<int> cells = astar(g, margin, unk, settings.diagonal, s_idx, g_idx, &result.expanded);
    if (cells.empty())
      throw NoPathError("no path from start " + point_string(start) + " to goal " + point_string(goal) +
                        " in the map inflated by clearance = " + format_value(settings.clearance) + " m (" +
                        std::to_string(result.expanded) + " cells reachable from start)");
    // Cell centres, with the start and goal cells' centres replaced by the exact points: the segment
    // from a point of a cell to a neighbour's centre stays in the two cells (or in a free 2×2 block
    // for a diagonal step), so the polyline keeps to free cells.
    const Eigen::Index m = std::max<Eigen::Index>(2, Eigen::Index(cells.size()));
    a.grid_path.resize(m, 2);
    for (std::size_t k = 0; k < cells.size(); ++k)
      a.grid_path.row(Eigen::Index(k)) = g.cell_center(cells[k] / g.cols, cells[k] % g.cols).transpose();
    a.grid_path.row(0) = start.transpose();
    a.grid_path.row(m - 1) = goal.transpose();
    a.shortcut = settings.shortcut ? shortcut_path(a.grid_path, g, margin, unk) : a.grid_path;
    a.path = resample_polyline(a.shortcut, settings.points);
    a.bad = blocked_pieces(a.path, g, unk);
    return a;
  };

  // The first attempt is the shortest grid path. The resampled chords cut the shortcut's corners
  // by up to half a spacing; when one crosses a blocked cell, search again keeping a margin of
  // (a fraction of) half a spacing plus a cell diagonal where there is room, and shortcut
  // preferring segments that keep it. The first clear attempt (else the one with the fewest
  // blocked chords, earliest first) is returned.
  Attempt best = run(nullptr);
  if (best.bad > 0) {
    const VectorXd along = arc_length(best.shortcut);
    const double spacing = along[along.size() - 1] / double(settings.points - 1);
    const double full = 0.625 * spacing + kSqrt2 * grid.resolution;
    for (double fraction : {1.0, 0.5, 0.25}) {
      const OccupancyGrid wide = inflate(grid, settings.clearance + fraction * full, unk);
      Attempt a = run(&wide);
      if (a.bad < best.bad) best = std::move(a);
      if (best.bad == 0) break;
    }
  }
  const int bad = best.bad;
  result.grid_path = std::move(best.grid_path);
  result.shortcut = std::move(best.shortcut);
  result.path = std::move(best.path);
  result.path_clear = bad == 0;
  const VectorXd s = arc_length(result.path);
  result.length = s[s.size() - 1];
  result.headings = path_headings(result.path, settings.heading_rule, start_heading, goal_heading);
  return result;
}

}  // namespace hyperspring
