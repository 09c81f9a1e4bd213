// Benchmark fixtures shared by the benchmark programs: the doorway scene of the
// paper-like configuration (9 × 9 m workspace, start (0, 0), goal (6, 6), an
// L = 2 m, H = 0.4 m object held at s = ±0.75 m) and its laser points, cast
// analytically (1000 beams, 4 m range, from both robots) against axis-aligned
// wall boxes, so that the optimiser's benchmarks do not depend on the simulator.
// Deliberately NOT read from scenarios/doorway.yaml (the one doorway everything else
// uses): bench_scene.hpp, result_fingerprint.cpp and optimize_timer.cpp must compile
// against pre-refactor revisions (no hyperspring::io there) for A/B timing with
// benchmarks/ab_compare.sh, so their scene is spelled out here.
#pragma once

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "hyperspring/geometry/path_utils.hpp"
#include "hyperspring/method/spring_path_optimizer.hpp"

namespace hyperspring::bench {

struct AxisBox {
  double x0, y0, x1, y1;  ///< lower-left and upper-right corners [m]
};

/// The doorway scene: the workspace's four walls (0.2 m thick, just outside
/// [−1.5, 7.5]²), a wall across the diagonal at x ∈ [2.9, 3.1] with a 1.4 m
/// door at y ∈ [2.3, 3.7], and a wall at y ∈ [3.8, 4.0] closing the start room
/// [−1.5, 2.9] × [−1.5, 3.8]. At the preplanned heading π/4 the object spans
/// 1.70 m in y: it does not fit the door.
inline std::vector<AxisBox> doorway_boxes() {
  return {
      {-1.7, -1.7, 7.7, -1.5}, {-1.7, 7.5, 7.7, 7.7}, {-1.7, -1.5, -1.5, 7.5}, {7.5, -1.5, 7.7, 7.5},  // walls
      {2.9, -1.5, 3.1, 2.3},   {2.9, 3.7, 3.1, 7.5},                                                    // door
      {-1.5, 3.8, 2.9, 4.0},                                                                            // room's top wall
  };
}

/// Range along a unit ray from o to the first box it hits (slab method), or +inf.
inline double ray_cast(const std::vector<AxisBox>& boxes, const Vector2d& o, const Vector2d& dir, double range_max) {
  double best = std::numeric_limits<double>::infinity();
  for (const AxisBox& b : boxes) {
    double t0 = 0.0, t1 = range_max;
    const double lo[2] = {b.x0, b.y0}, hi[2] = {b.x1, b.y1};
    bool hit = true;
    for (int a = 0; a < 2 && hit; ++a) {
      if (std::abs(dir[a]) < 1e-15) {
        if (o[a] < lo[a] || o[a] > hi[a]) hit = false;
        continue;
      }
      double ta = (lo[a] - o[a]) / dir[a], tb = (hi[a] - o[a]) / dir[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (t0 > t1) hit = false;
    }
    if (hit) best = std::min(best, t0);
  }
  return best;
}

/// World points of a 360° scan of `beams` beams (beam k at −π + 2πk/beams) from `o`, returns only.
inline void scan_points(const std::vector<AxisBox>& boxes, const Vector2d& o, int beams, double range_max,
                        std::vector<Vector2d>* out) {
  for (int k = 0; k < beams; ++k) {
    const double a = -kPi + 2.0 * kPi * k / beams;
    const Vector2d dir(std::cos(a), std::sin(a));
    const double r = ray_cast(boxes, o, dir, range_max);
    if (std::isfinite(r)) out->push_back(o + r * dir);
  }
}

inline RowMatrixX2d to_matrix(const std::vector<Vector2d>& pts) {
  RowMatrixX2d m(static_cast<Eigen::Index>(pts.size()), 2);
  for (std::size_t i = 0; i < pts.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = pts[i].transpose();
  return m;
}

/// The paper's configuration on the doorway scene.
struct DoorwayProblem {
  HyperellipticPotential potential = HyperellipticPotential([] {
    PotentialParams p;  // n = 10, B = 0.020 m, d_max = 1, d_min = 1.25 (Sec. IV-A)
    p.length = 2.0;
    p.width = 0.4;
    p.s1 = -0.75;
    p.s2 = 0.75;
    return p;
  }());
  RowMatrixX2d P;          ///< 30×2 robot 1's preplanned points
  VectorXd theta;          ///< 30 headings (π/4)
  RowMatrixX2d obstacles;  ///< two 1000-beam scans
  Pose2 scan_pose = Pose2(1.8, 1.8, kPi / 4);  ///< object pose the two scans are taken from
};

/// Builds the problem: object centre on the straight line (0, 0) → (6, 6), N points,
/// heading π/4; scans from both robots with the object at `scan_pose`.
inline DoorwayProblem doorway_problem(int N = 30, int beams = 1000) {
  DoorwayProblem d;
  const Vector2d e(std::cos(kPi / 4), std::sin(kPi / 4));
  d.P.resize(N, 2);
  d.theta = VectorXd::Constant(N, kPi / 4);
  for (int i = 0; i < N; ++i) {
    const Vector2d c = (6.0 * i / (N - 1)) * Vector2d(1.0, 1.0);
    d.P.row(i) = (c + d.potential.s1() * e).transpose();
  }
  const auto boxes = doorway_boxes();
  std::vector<Vector2d> pts;
  const Vector2d sc = d.scan_pose.head<2>(), se(std::cos(d.scan_pose.z()), std::sin(d.scan_pose.z()));
  scan_points(boxes, sc + d.potential.s1() * se, beams, 4.0, &pts);
  scan_points(boxes, sc + d.potential.s2() * se, beams, 4.0, &pts);
  d.obstacles = to_matrix(pts);
  return d;
}

/// `count` extra points uniformly in a square of side `side` centred at (3, 3) but at
/// least `keep_out` from the preplanned centre line (a warehouse map far from the path).
inline RowMatrixX2d far_points(Eigen::Index count, double side, double keep_out, std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5 * side, 0.5 * side);
  RowMatrixX2d m(count, 2);
  Eigen::Index k = 0;
  while (k < count) {
    const Vector2d p(3.0 + u(rng), 3.0 + u(rng));
    // distance to the segment (0,0)–(6,6)
    const double t = std::clamp((p.x() + p.y()) / 12.0, 0.0, 1.0);
    if ((p - t * Vector2d(6.0, 6.0)).norm() < keep_out) continue;
    m.row(k++) = p.transpose();
  }
  return m;
}

}  // namespace hyperspring::bench
