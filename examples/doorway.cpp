// Loads scenarios/doorway.yaml with hyperspring::io, optimises its preplanned path
// against laser stand-in points and certifies the result (the C++ twin of
// `hyperspring optimize scenarios/doorway.yaml`). The scenario: a wall at x = 3 m
// with a 1.0 m doorway that the prior map puts 0.40 m low, so the preplanned path
// drives the 2.0 m x 0.4 m object into the lower jamb; the hyperelliptic potential
// and the virtual springs bend it through the real door, the exact certificate
// decides. The laser stand-ins are points every 2 cm on the true obstacles'
// boundaries (and the walls' inner faces) within the laser's range of a robot.
//
// Usage: example_doorway [scenario.yaml]   (default: the repository's scenarios/doorway.yaml)
// Exit 0 when the optimised path is certified collision-free (and the preplanned one
// collides, as the scenario says), 1 otherwise, 2 on a bad scenario file.
#include <cmath>
#include <cstdio>
#include <vector>

#include "hyperspring/geometry/collision_certificate.hpp"
#include "hyperspring/io/scenario.hpp"
#include "hyperspring/method/spring_path_optimizer.hpp"

#ifndef HYPERSPRING_EXAMPLE_SCENARIO
#define HYPERSPRING_EXAMPLE_SCENARIO "scenarios/doorway.yaml"
#endif

using namespace hyperspring;

namespace {

void sample_loop(const RowMatrixX2d& v, double spacing, std::vector<Vector2d>* out) {
  for (Eigen::Index i = 0; i < v.rows(); ++i) {
    const Vector2d a = v.row(i).transpose(), b = v.row((i + 1) % v.rows()).transpose();
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int j = 0; j < n; ++j) out->push_back(a + (b - a) * (static_cast<double>(j) / n));
  }
}

// Boundary points of the true obstacles (and the walls' inner faces) within `range` of a robot point.
RowMatrixX2d laser_points(const Scene& s, const PreplannedPath& pre, double spacing) {
  std::vector<Vector2d> pts;
  for (const BoxObstacle& b : s.obstacles.boxes) sample_loop(make_box(b.center, b.size_x, b.size_y, b.theta).vertices, spacing, &pts);
  for (const ConvexPolygon& p : s.obstacles.polygons) sample_loop(p.vertices, spacing, &pts);
  for (const Circle& c : s.obstacles.circles) {
    const int n = std::max(8, static_cast<int>(std::ceil(2.0 * kPi * c.radius / spacing)));
    for (int j = 0; j < n; ++j) {
      const double a = j * 2.0 * kPi / n;
      pts.push_back(c.center + c.radius * Vector2d(std::cos(a), std::sin(a)));
    }
  }
  for (const OccupancyGrid& g : s.obstacles.grids) {
    const RowMatrixX2d cells = occupied_boundary_points(g, s.obstacles.grid_unknown_is_occupied);
    for (Eigen::Index i = 0; i < cells.rows(); ++i) pts.push_back(cells.row(i).transpose());
  }
  if (s.workspace.walls) {
    RowMatrixX2d box(4, 2);
    box << s.workspace.lower.x(), s.workspace.lower.y(), s.workspace.upper.x(), s.workspace.lower.y(),
        s.workspace.upper.x(), s.workspace.upper.y(), s.workspace.lower.x(), s.workspace.upper.y();
    sample_loop(box, spacing, &pts);
  }
  std::vector<Vector2d> near;
  for (const Vector2d& p : pts) {
    bool seen = false;
    for (Eigen::Index i = 0; i < pre.P.rows() && !seen; ++i)
      seen = (pre.P.row(i).transpose() - p).norm() <= s.laser.range_max ||
             (pre.Q.row(i).transpose() - p).norm() <= s.laser.range_max;
    if (seen) near.push_back(p);
  }
  RowMatrixX2d out(static_cast<Eigen::Index>(near.size()), 2);
  for (std::size_t i = 0; i < near.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = near[i].transpose();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : HYPERSPRING_EXAMPLE_SCENARIO;
  io::Scenario scenario;
  Scene scene;
  try {
    scenario = io::load_scenario(path);
    scene = scenario.build_scene(io::Method::hyperelliptic);
  } catch (const io::ScenarioError& e) {
    std::fprintf(stderr, "example_doorway: %s\n", e.what());
    return 2;
  }
  const PreplannedPath pre = scene.preplanned_path();
  const RowMatrixX2d points = laser_points(scene, pre, 0.02);
  const SpringPathOptimizer optimizer(HyperellipticPotential(scene.potential_params()), scene.optimizer);
  const OptimizerResult result = optimizer.optimize(pre.P, pre.theta, points);

  const Obstacles truth = scene.true_obstacles();
  const double L = scene.object.length, H = scene.object.width;
  const CertificateResult before = certify_path(pre.object_poses, L, H, truth);
  const CertificateResult after = certify_path(result.object_poses, L, H, truth);
  std::printf("%s (%s): %zu obstacle points\n", scenario.name.c_str(), path.c_str(),
              static_cast<std::size_t>(points.rows()));
  std::printf("preplanned: min clearance %+.4f m (%s)\n", before.min_clearance,
              before.collision_free ? "collision-free" : "collides");
  std::printf("optimised:  min clearance %+.4f m (%s), %d sweeps\n", after.min_clearance,
              after.collision_free ? "collision-free" : "collides", result.sweeps);
  const auto claim = scenario.expected.find("hyperelliptic");
  const bool expected_free = claim == scenario.expected.end() || !claim->second.optimize_collision_free ||
                             *claim->second.optimize_collision_free;
  return (after.collision_free == expected_free && !before.collision_free) ? 0 : 1;
}
