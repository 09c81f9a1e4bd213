// The offset doorway, certified exactly: the preplanned path collides, the
// paper's method (sweep-major, paper coefficients) clears it, the baseline and
// point-major order do not (outcomes asserted as measured).
#include <gtest/gtest.h>

#include <cmath>

#include "hyperspring/geometry/collision_certificate.hpp"
#include "hyperspring/method/spring_path_optimizer.hpp"

using namespace hyperspring;

namespace {

constexpr double kL = 2.0, kH = 0.5, kC = 1.5, kDoor = 0.9, kX0 = 3.9, kX1 = 4.1;

Obstacles door_boxes(double offset) {
  const double lo = offset - kDoor / 2, hi = offset + kDoor / 2;
  Obstacles o;
  o.polygons.push_back(make_box(Vector2d(4.0, (lo - 3.0) / 2), kX1 - kX0, lo + 3.0));
  o.polygons.push_back(make_box(Vector2d(4.0, (hi + 3.0) / 2), kX1 - kX0, 3.0 - hi));
  return o;
}

RowMatrixX2d door_points(double offset) {
  std::vector<Vector2d> pts;
  const double h = 0.02;
  for (int ix = 0; ix <= 10; ++ix)
    for (int iy = 0; iy <= 300; ++iy) {
      const double x = kX0 + ix * h, y = -3.0 + iy * h;
      if (std::abs(y - offset) <= kDoor / 2) continue;
      const bool face = ix == 0 || ix == 10;
      const bool jamb = std::abs(std::abs(y - offset) - kDoor / 2) < h;
      if (face || jamb) pts.emplace_back(x, y);
    }
  RowMatrixX2d out(pts.size(), 2);
  for (std::size_t i = 0; i < pts.size(); ++i) out.row(i) = pts[i].transpose();
  return out;
}

OptimizerResult run(double offset, ObstacleModel model, IterationOrder order = IterationOrder::sweep_major) {
  RowMatrixX2d P(30, 2);
  for (int i = 0; i < 30; ++i) P.row(i) << 8.0 * i / 29.0, 0.0;
  OptimizerSettings s;  // k = 3, 30 iterations
  s.model = model;
  s.order = order;
  return SpringPathOptimizer(HyperellipticPotential(kL, kH, kC), s).optimize(P, VectorXd::Zero(30), door_points(offset));
}

}  // namespace

class Doorway : public ::testing::TestWithParam<double> {};

TEST_P(Doorway, PreplannedCollidesMethodClearsBaselineCollides) {
  const double offset = GetParam();
  PoseMatrix pre(30, 3);
  for (int i = 0; i < 30; ++i) pre.row(i) << 8.0 * i / 29.0 + kC / 2, 0.0, 0.0;
  const CertificateResult before = certify_path(pre, kL, kH, door_boxes(offset));
  EXPECT_FALSE(before.collision_free);
  EXPECT_LT(before.min_clearance, 0.0);
  const CertificateResult after = certify_path(run(offset, ObstacleModel::hyperelliptic).object_poses, kL, kH, door_boxes(offset));
  EXPECT_TRUE(after.collision_free) << after.min_clearance;
  EXPECT_GT(after.clearance_lower_bound, 0.05);
  const CertificateResult base = certify_path(run(offset, ObstacleModel::compression_spring).object_poses, kL, kH, door_boxes(offset));
  EXPECT_FALSE(base.collision_free) << base.min_clearance;
}

INSTANTIATE_TEST_SUITE_P(Offsets, Doorway, ::testing::Values(0.25, 0.3, 0.4));

TEST(Doorway, PointMajorOrderDoesNotClearAt30cm) {
  const CertificateResult pm =
      certify_path(run(0.3, ObstacleModel::hyperelliptic, IterationOrder::point_major).object_poses, kL, kH, door_boxes(0.3));
  EXPECT_FALSE(pm.collision_free);
}
