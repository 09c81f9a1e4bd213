// The doorway (scenarios/doorway.yaml, read with hyperspring::io), certified exactly:
// the preplanned path collides, the paper's method (sweep-major, the file's
// coefficients) clears it, the baseline and point-major order do not (outcomes
// asserted as measured; the same claims as the file's `expected` and tests/test_doorway.py).
// The obstacle points are boundary_points of the truth (every 2 cm, walls' inner faces
// included): all of them lie within the laser's 4 m of the path.
#include <gtest/gtest.h>

#include <string>

#include "hyperspring/geometry/collision_certificate.hpp"
#include "hyperspring/io/scenario.hpp"
#include "hyperspring/method/spring_path_optimizer.hpp"

using namespace hyperspring;

namespace {

const Scene& doorway() {
  static const Scene scene =
      io::load_scenario(std::string(HYPERSPRING_SCENARIO_DIR) + "/doorway.yaml").build_scene("hyperelliptic");
  return scene;
}

CertificateResult certify(const PosesRef& poses) {
  const Scene& s = doorway();
  return certify_path(poses, s.object.length, s.object.width, s.true_obstacles());
}

OptimizerResult run(ObstacleModel model, IterationOrder order = IterationOrder::sweep_major) {
  const Scene& s = doorway();
  OptimizerSettings settings = s.optimizer;
  settings.model = model;
  settings.order = order;
  const PreplannedPath pre = s.preplanned_path();
  return SpringPathOptimizer(HyperellipticPotential(s.potential_params()), settings)
      .optimize(pre.P, pre.theta, boundary_points(s.obstacles, s.workspace, 0.02));
}

}  // namespace

TEST(Doorway, PreplannedCollidesMethodClearsBaselineCollides) {
  const CertificateResult before = certify(doorway().preplanned_path().object_poses);
  EXPECT_FALSE(before.collision_free);
  EXPECT_LT(before.min_clearance, 0.0);
  const CertificateResult after = certify(run(ObstacleModel::hyperelliptic).object_poses);
  EXPECT_TRUE(after.collision_free) << after.min_clearance;
  EXPECT_GT(after.clearance_lower_bound, 0.05);
  const CertificateResult base = certify(run(ObstacleModel::compression_spring).object_poses);
  EXPECT_FALSE(base.collision_free) << base.min_clearance;
  const CertificateResult none = certify(run(ObstacleModel::none).object_poses);
  EXPECT_FALSE(none.collision_free) << none.min_clearance;
}

TEST(Doorway, PointMajorOrderDoesNotClearIt) {
  const CertificateResult pm = certify(run(ObstacleModel::hyperelliptic, IterationOrder::point_major).object_poses);
  EXPECT_FALSE(pm.collision_free) << pm.min_clearance;
}
