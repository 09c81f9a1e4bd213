// adaptive's time_budget inside an attempt: the certificate checks and the lattice search
// stop when it is spent (they poll the correction's cancellation scope), the result says
// budget_exhausted, and a caller's own cancellation still ends the call with Cancelled.
// Timing is asserted generously (a shared, loaded machine): the call returns within 10× the
// budget plus 1 s; the overrun itself is measured in benchmarks/adaptive_budget_overrun.py.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "hyperspring/cancellation.hpp"
#include "hyperspring/geometry/formation_certificate.hpp"
#include "hyperspring/method/spring_path_optimizer.hpp"
#include "method/lattice_candidate.hpp"

using namespace hyperspring;

namespace {

const HyperellipticPotential kObject(2.0, 0.4, 1.5);  // L = 2, H = 0.4, C = 1.5

// A long straight path (n poses of robot 1's point along y = 0) and points inside the
// object's band all along it (every 1 cm at y = 0.1): nothing certifies early, and each
// certificate, sweep and the lattice search are large.
struct Large {
  RowMatrixX2d P;
  VectorXd theta;
  RowMatrixX2d points;
};
Large large(Eigen::Index n, double length) {
  Large c{RowMatrixX2d(n, 2), VectorXd::Zero(n), RowMatrixX2d(static_cast<Eigen::Index>(length / 0.01), 2)};
  for (Eigen::Index i = 0; i < n; ++i) c.P.row(i) << length * static_cast<double>(i) / static_cast<double>(n - 1), 0.0;
  for (Eigen::Index k = 0; k < c.points.rows(); ++k) c.points.row(k) << 0.01 * static_cast<double>(k), 0.1;
  return c;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST(AdaptiveBudget, ATinyBudgetOnALargeCaseReturnsSoonAndSaysSo) {
  const Large c = large(20000, 200.0);
  OptimizerSettings s;
  s.model = ObstacleModel::adaptive;
  s.iterations = 20000;
  s.tolerance = 0.0;
  s.adaptive.time_budget = 0.05;
  s.adaptive.max_attempts = 50;
  const auto t0 = std::chrono::steady_clock::now();
  const OptimizerResult r = SpringPathOptimizer(kObject, s).optimize(c.P, c.theta, c.points);
  const double took = seconds_since(t0);
  EXPECT_LT(took, 10.0 * s.adaptive.time_budget + 1.0);
  EXPECT_TRUE(r.budget_exhausted);
  EXPECT_EQ(r.certified_attempt, -1);
  ASSERT_FALSE(r.attempts.empty());
  EXPECT_EQ(r.attempts[0].kind, "unchanged");
  EXPECT_EQ(r.object_poses.rows(), c.P.rows());  // a whole path is returned (the best attempt, unproven)
  EXPECT_TRUE(r.object_poses.allFinite());
}

TEST(AdaptiveBudget, ABudgetThatDoesNotBindChangesNothing) {
  const Large c = large(40, 8.0);
  OptimizerSettings s;
  s.model = ObstacleModel::adaptive;
  s.adaptive.max_attempts = 3;
  s.adaptive.time_budget = 100.0;
  const OptimizerResult a = SpringPathOptimizer(kObject, s).optimize(c.P, c.theta, c.points);
  s.adaptive.time_budget = 1000.0;
  const OptimizerResult b = SpringPathOptimizer(kObject, s).optimize(c.P, c.theta, c.points);
  EXPECT_FALSE(a.budget_exhausted);
  EXPECT_EQ(a.attempts.size(), 3u);  // max_attempts ended it, not the clock
  EXPECT_EQ(a.object_poses, b.object_poses);
}

TEST(AdaptiveBudget, TheCallersCancellationIsNotTakenForTheBudget) {
  const Large c = large(20000, 200.0);
  OptimizerSettings s;
  s.model = ObstacleModel::adaptive;
  s.iterations = 20000;
  s.tolerance = 0.0;
  s.adaptive.time_budget = 100.0;
  const auto t0 = std::chrono::steady_clock::now();
  const CancellationScope scope([&] { return seconds_since(t0) > 0.05; });
  EXPECT_THROW(SpringPathOptimizer(kObject, s).optimize(c.P, c.theta, c.points), Cancelled);
  EXPECT_LT(seconds_since(t0), 10.0);
}

TEST(AdaptiveBudget, TheLatticeSearchAndTheCertificatePollTheCancellationCheck) {
  const Large c = large(4000, 40.0);
  PoseMatrix poses(c.P.rows(), 3);
  poses << c.P.col(0).array() + 0.75, c.P.col(1), c.theta;
  Obstacles o;
  o.points = c.points;
  const CancellationScope scope([] { return true; });
  AdaptiveSettings a;
  EXPECT_THROW(detail::lattice_candidate(poses, c.points, {2.0, 0.4, -0.75, 0.75, 0.2, 0.02}, a), Cancelled);
  EXPECT_THROW(certify_formation(poses, 2.0, 0.4, -0.75, 0.75, 0.2, o), Cancelled);
}
