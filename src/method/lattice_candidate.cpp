// The lattice candidate (see the header): the given path subdivided (the in-between
// stations stand for the motion between given poses), node costs from exact clearances
// on a point grid, then a Viterbi pass with transitions limited to a lateral slope of 0.6 and a turn
// rate of 1 rad/m between neighbouring stations.
#include "method/lattice_candidate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry/point_grid.hpp"
#include "hyperspring/cancellation.hpp"

namespace hyperspring::detail {

namespace {

constexpr double kTargetClearance = 0.08;  ///< clearance beyond the margin that costs nothing more [m]
constexpr double kCollide = 1e3;           ///< cost of a station closer than the margin
constexpr double kWeightOffset = 1.0, kWeightTurn = 0.3;  ///< deviation from the given path [1/m³], [1/(m rad²)]
constexpr double kWeightSlope = 1.0, kWeightTurnRate = 0.3;  ///< smoothness [1/m], [m/rad²]
constexpr double kMaxSlope = 0.6, kMaxTurnRate = 1.0;        ///< transition limits [m/m], [rad/m]

constexpr int kSubdivide = 2;  ///< stations per given segment: the in-between ones stand for the motion

/// The given poses with kSubdivide − 1 linearly interpolated poses in every segment.
PoseMatrix subdivided(const PosesRef& given) {
  const Eigen::Index n = given.rows(), m = (n - 1) * kSubdivide + 1;
  PoseMatrix out(m, 3);
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::Index j = std::min(i / kSubdivide, n - 2);
    const double u = static_cast<double>(i - j * kSubdivide) / kSubdivide;
    out.row(i) = (1.0 - u) * given.row(j) + u * given.row(j + 1);
  }
  return out;
}

struct Lattice {
  int ko, kt, K, M;
  double step, tstep;
  double offset(int k) const { return (k - ko) * step; }
  double turn(int m) const { return (m - kt) * tstep; }
  int centre() const { return ko * M + kt; }
};

/// Signed distance from a point at local (x, y) to the centred rectangle of half-sizes hx, hy.
inline double rectangle_distance(double x, double y, double hx, double hy) {
  const double dx = std::abs(x) - hx, dy = std::abs(y) - hy;
  if (dx <= 0.0 && dy <= 0.0) return std::max(dx, dy);
  return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
}

double clearance_cost(double d, double margin, double target) {
  if (d <= margin) return kCollide * (1.0 + (margin - d) / 0.05);
  if (d >= target) return 0.0;
  const double u = (target - d) / (target - margin);
  return u * u;
}

/// Node costs of every state at every station (N × K·M, +inf where a state is not allowed).
std::vector<double> node_costs(const PosesRef& base, const PointsRef& points, const LatticeGeometry& g, const Lattice& lat,
                               double spacing) {
  const Eigen::Index n = base.rows();
  const int S = lat.K * lat.M;
  const double hx = 0.5 * g.length, hy = 0.5 * g.width, target = g.margin + kTargetClearance;
  const bool discs = g.robot_radius > hy || std::max(std::abs(g.s1), std::abs(g.s2)) + g.robot_radius > hx;
  const double extent = std::hypot(std::max(hx, std::max(std::abs(g.s1), std::abs(g.s2)) + g.robot_radius),
                                   std::max(hy, g.robot_radius));
  const double reach = extent + lat.offset(lat.K - 1) + target;
  const double ex_half = std::max(hx, std::max(std::abs(g.s1), std::abs(g.s2)) + g.robot_radius);  // object and discs
  const double ey_half = std::max(hy, g.robot_radius);
  const PointGrid grid(points, std::max(0.1, reach / 4.0));
  std::vector<double> cost(static_cast<std::size_t>(n) * S, std::numeric_limits<double>::infinity());
  std::vector<Vector2d> near;
  std::vector<double> dmin(static_cast<std::size_t>(lat.K));
  for (Eigen::Index i = 0; i < n; ++i) {
    poll_cancellation();  // once per station (the check itself runs at most every 20 ms)
    const Vector2d c(base(i, 0), base(i, 1)), nrm(-std::sin(base(i, 2)), std::cos(base(i, 2)));
    near.clear();
    grid.for_each_in_box(c - Vector2d::Constant(reach), c + Vector2d::Constant(reach),
                         [&](const Vector2d& p, int) { near.push_back(p - c); });
    const bool end = i == 0 || i == n - 1;
    for (int m = 0; m < lat.M; ++m) {
      if (end && m != lat.kt) continue;
      const double th = base(i, 2) + lat.turn(m);
      const Vector2d e(std::cos(th), std::sin(th));
      const double ex = e.dot(nrm), ey = e.x() * nrm.y() - e.y() * nrm.x();  // the normal in the turned frame
      std::fill(dmin.begin(), dmin.end(), target);
      const double o_max = lat.offset(lat.K - 1), x_reach = ex_half + target + o_max * std::abs(ex);
      for (const Vector2d& rel : near) {
        const double x0 = e.dot(rel), y0 = e.x() * rel.y() - e.y() * rel.x();
        if (std::abs(x0) > x_reach) continue;  // beyond the cap for every offset
        int k0 = 0, k1 = lat.K - 1;  // the offsets for which |y| can be within the cap
        if (std::abs(ey) > 0.1) {
          const double a0 = (y0 - (ey_half + target)) / ey, a1 = (y0 + (ey_half + target)) / ey;
          k0 = std::max(k0, static_cast<int>(std::floor(std::min(a0, a1) / lat.step)) + lat.ko);
          k1 = std::min(k1, static_cast<int>(std::ceil(std::max(a0, a1) / lat.step)) + lat.ko);
        }
        if (end) k0 = std::max(k0, lat.ko), k1 = std::min(k1, lat.ko);
        for (int k = k0; k <= k1; ++k) {
          const double o = lat.offset(k), x = x0 - o * ex, y = y0 - o * ey;
          if (std::abs(x) - hx >= dmin[k] && !discs) continue;  // cannot lower the minimum
          double d = rectangle_distance(x, y, hx, hy);
          if (discs) d = std::min({d, std::hypot(x - g.s1, y) - g.robot_radius, std::hypot(x - g.s2, y) - g.robot_radius});
          dmin[k] = std::min(dmin[k], d);
        }
      }
      for (int k = 0; k < lat.K; ++k) {
        if (end && k != lat.ko) continue;
        const double o = lat.offset(k), t = lat.turn(m);
        cost[static_cast<std::size_t>(i) * S + k * lat.M + m] =
            clearance_cost(dmin[k], g.margin, target) + (kWeightOffset * o * o + kWeightTurn * t * t) * spacing;
      }
    }
  }
  return cost;
}

}  // namespace

PoseMatrix lattice_candidate(const PosesRef& given, const PointsRef& points, const LatticeGeometry& g,
                             const AdaptiveSettings& a) {
  if (given.rows() < 3) return given;
  const PoseMatrix base = subdivided(given);
  const Eigen::Index n = base.rows();
  Lattice lat{};
  lat.ko = static_cast<int>(std::floor(a.lattice_offset / a.lattice_step));
  lat.kt = static_cast<int>(std::floor(a.lattice_turn / a.lattice_turn_step));
  lat.K = 2 * lat.ko + 1;
  lat.M = 2 * lat.kt + 1;
  lat.step = a.lattice_step;
  lat.tstep = a.lattice_turn_step;
  double spacing = 0.0;
  for (Eigen::Index i = 1; i < n; ++i) spacing += (base.row(i).head<2>() - base.row(i - 1).head<2>()).norm();
  spacing = std::max(spacing / static_cast<double>(n - 1), 1e-3);
  const int dk = std::max(1, static_cast<int>(std::ceil(kMaxSlope * spacing / lat.step)));
  const int dm = std::max(1, static_cast<int>(std::ceil(kMaxTurnRate * spacing / lat.tstep)));
  const int S = lat.K * lat.M;
  const std::vector<double> node = node_costs(base, points, g, lat, spacing);
  std::vector<double> acc(node.begin(), node.begin() + S), next(static_cast<std::size_t>(S));
  std::vector<int> from(static_cast<std::size_t>(n) * S, -1);
  const double inf = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 1; i < n; ++i) {
    poll_cancellation();
    for (int k2 = 0; k2 < lat.K; ++k2) {
      for (int m2 = 0; m2 < lat.M; ++m2) {
        const int s2 = k2 * lat.M + m2;
        const double here = node[static_cast<std::size_t>(i) * S + s2];
        double best = inf;
        int arg = -1;
        if (std::isfinite(here)) {
          for (int k1 = std::max(0, k2 - dk); k1 <= std::min(lat.K - 1, k2 + dk); ++k1) {
            const double ds = (k2 - k1) * lat.step / spacing;
            for (int m1 = std::max(0, m2 - dm); m1 <= std::min(lat.M - 1, m2 + dm); ++m1) {
              const double dt = (m2 - m1) * lat.tstep / spacing;
              const double v = acc[k1 * lat.M + m1] + (kWeightSlope * ds * ds + kWeightTurnRate * dt * dt) * spacing;
              if (v < best) best = v, arg = k1 * lat.M + m1;
            }
          }
        }
        next[s2] = best + here;
        from[static_cast<std::size_t>(i) * S + s2] = arg;
      }
    }
    acc.swap(next);
  }
  PoseMatrix out = given;
  int s = lat.centre();
  if (from[static_cast<std::size_t>(n - 1) * S + s] < 0) return out;  // unreachable (cannot happen: zero moves exist)
  for (Eigen::Index i = n - 1; i >= 1; --i) {
    if (i % kSubdivide == 0) {  // a station of the given path
      const int k = s / lat.M, m = s % lat.M;
      const double o = lat.offset(k);
      const Eigen::Index j = i / kSubdivide;
      out(j, 0) = base(i, 0) - o * std::sin(base(i, 2));
      out(j, 1) = base(i, 1) + o * std::cos(base(i, 2));
      out(j, 2) = base(i, 2) + lat.turn(m);
    }
    s = from[static_cast<std::size_t>(i) * S + s];
  }
  return out;
}

}  // namespace hyperspring::detail
