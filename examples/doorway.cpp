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
#include <cstdio>
#include <vector>

#include "hyperspring/hyperspring.hpp"  // the umbrella header: the whole public API

#ifndef HYPERSPRING_EXAMPLE_SCENARIO
#define HYPERSPRING_EXAMPLE_SCENARIO "scenarios/doorway.yaml"
#endif

using namespace hyperspring;

namespace {

// Boundary points of the true obstacles (and the walls' inner faces) within `range` of a robot point.
RowMatrixX2d laser_points(const Scene& s, const PreplannedPath& pre, double spacing) {
  const RowMatrixX2d all = boundary_points(s.obstacles, s.workspace, spacing);
  std::vector<Vector2d> near;
  for (Eigen::Index k = 0; k < all.rows(); ++k) {
    const Vector2d p = all.row(k).transpose();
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
    scene = scenario.build_scene("hyperelliptic");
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
