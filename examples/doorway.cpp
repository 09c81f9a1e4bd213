// Optimise a preplanned path through an offset doorway and certify it (the C++
// twin of examples/doorway.py and of scenarios/doorway.yaml). A wall at x = 3 m
// has a 1.0 m doorway whose real position (y in [1.9, 2.9] m) is 0.40 m above
// the mapped one, so the straight preplanned path at y = 2 m drives the
// 2.0 m x 0.4 m object into the lower jamb. The hyperelliptic potential and the
// virtual springs (paper's coefficients) bend the path through the real door;
// the exact collision certificate decides. Exit 0 when the preplanned path
// collides and the optimised one is certified collision-free, 1 otherwise.
#include <cmath>
#include <cstdio>
#include <vector>

#include "hyperspring/geometry/collision_certificate.hpp"
#include "hyperspring/method/hyperelliptic_potential.hpp"
#include "hyperspring/geometry/obstacles.hpp"
#include "hyperspring/geometry/path_utils.hpp"
#include "hyperspring/method/spring_path_optimizer.hpp"

using namespace hyperspring;

namespace {

// Points every `spacing` metres along the edges of a polygon: stand-ins for laser returns.
void sample_edges(const ConvexPolygon& poly, double spacing, std::vector<Vector2d>* out) {
  const Eigen::Index k = poly.vertices.rows();
  for (Eigen::Index i = 0; i < k; ++i) {
    const Vector2d a = poly.vertices.row(i).transpose(), b = poly.vertices.row((i + 1) % k).transpose();
    const int n = std::max(1, int(std::ceil((b - a).norm() / spacing)));
    for (int j = 0; j < n; ++j) out->push_back(a + (b - a) * (double(j) / n));
  }
}

}  // namespace

int main() {
  const double L = 2.0, H = 0.4, C = 1.5;  // object [m] and robot distance [m], supports at ±C/2
  Obstacles truth;
  truth.polygons.push_back(make_box(Vector2d(3.0, 0.45), 0.2, 2.9));   // wall below the door, y in [-1.0, 1.9]
  truth.polygons.push_back(make_box(Vector2d(3.0, 3.95), 0.2, 2.1));   // wall above the door, y in [2.9, 5.0]

  // Preplanned path: the centre line of the mapped door, 30 points, heading 0.
  RowMatrixX2d line(2, 2);
  line << 0.0, 2.0, 6.0, 2.0;
  const RowMatrixX2d centres = resample_polyline(line, 30);
  const VectorXd theta = VectorXd::Zero(centres.rows());
  PoseMatrix pre(centres.rows(), 3);
  RowMatrixX2d P(centres.rows(), 2);
  for (Eigen::Index i = 0; i < centres.rows(); ++i) {
    pre.row(i) << centres(i, 0), centres(i, 1), theta[i];
    P.row(i) << centres(i, 0) - C / 2.0, centres(i, 1);  // robot 1 at s1 = -C/2
  }

  std::vector<Vector2d> pts;
  for (const ConvexPolygon& p : truth.polygons) sample_edges(p, 0.02, &pts);
  RowMatrixX2d points(Eigen::Index(pts.size()), 2);
  for (std::size_t i = 0; i < pts.size(); ++i) points.row(Eigen::Index(i)) = pts[i].transpose();

  PotentialParams params;  // n = 10, B = 0.020 m, d_max = 1, d_min = 1.25 (Sec. IV-A)
  params.length = L;
  params.width = H;
  params.robot_distance = C;
  OptimizerSettings settings;  // k = 3, 30 iterations, hyperelliptic model
  const SpringPathOptimizer optimizer(HyperellipticPotential(params), settings);
  const OptimizerResult result = optimizer.optimize(P, theta, points);

  const CertificateResult before = certify_path(pre, L, H, truth);
  const CertificateResult after = certify_path(result.object_poses, L, H, truth);
  std::printf("preplanned: min clearance %+.4f m (%s)\n", before.min_clearance,
              before.collision_free ? "collision-free" : "collides");
  std::printf("optimised:  min clearance %+.4f m (%s), %d sweeps, %zu obstacle points\n", after.min_clearance,
              after.collision_free ? "collision-free" : "collides", result.sweeps, pts.size());
  return (!before.collision_free && after.collision_free) ? 0 : 1;
}
