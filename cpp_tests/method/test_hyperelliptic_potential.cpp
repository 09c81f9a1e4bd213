// HyperellipticPotential (Eqs. 1–5): values by hand, Eq. 4's branches, gradients
// against finite differences, equivariance, the lever rule, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "hyperspring/method/hyperelliptic_potential.hpp"
#include "test_utils.hpp"

using namespace hyperspring;

namespace {

PotentialParams paper(double L = 2.0, double H = 0.5, double C = 1.5) {
  PotentialParams p;
  p.length = L;
  p.width = H;
  p.robot_distance = C;
  return p;
}

}  // namespace

TEST(HyperellipticPotential, SemiAxesFollowEq2) {
  HyperellipticPotential pot(paper());
  EXPECT_DOUBLE_EQ(pot.a(), 1.0 * std::pow(2.0, 1.0 / 20.0));
  EXPECT_DOUBLE_EQ(pot.b(), 0.25 * std::pow(2.0, 1.0 / 20.0));
  EXPECT_DOUBLE_EQ(pot.s1(), -0.75);
  EXPECT_DOUBLE_EQ(pot.s2(), 0.75);
  EXPECT_DOUBLE_EQ(pot.robot_distance(), 1.5);
}

TEST(HyperellipticPotential, KnownValues) {
  HyperellipticPotential pot(paper());
  EXPECT_DOUBLE_EQ(pot.distance_at(Vector2d(0, 0)), -1.0);
  // Corners of the rectangle lie on the curve (Eq. 2's purpose).
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) EXPECT_NEAR(pot.distance_at(Vector2d(sx * 1.0, sy * 0.25)), 0.0, 1e-14);
  // Axis points: d = |x|/a − 1 exactly.
  EXPECT_NEAR(pot.distance_at(Vector2d(pot.a(), 0)), 0.0, 1e-15);
  EXPECT_NEAR(pot.distance_at(Vector2d(0, -pot.b())), 0.0, 1e-15);
  EXPECT_NEAR(pot.distance_at(Vector2d(3 * pot.a(), 0)), 2.0, 1e-14);
  // Points on the curve, parametrised by angle.
  for (int k = 0; k < 64; ++k) {
    const double t = 2 * kPi * k / 64.0;
    const double c = std::cos(t), s = std::sin(t);
    const Vector2d p(pot.a() * std::copysign(std::pow(std::abs(c), 0.1), c),
                     pot.b() * std::copysign(std::pow(std::abs(s), 0.1), s));
    EXPECT_NEAR(pot.distance_at(p), 0.0, 1e-12) << "t = " << t;
  }
}

TEST(HyperellipticPotential, NEqualsOneIsAnEllipse) {
  PotentialParams p = paper(2.0, 1.0, 1.0);
  p.n = 1.0;
  HyperellipticPotential pot(p);
  EXPECT_DOUBLE_EQ(pot.a(), std::sqrt(2.0));
  const Vector2d q(0.3, -0.9);
  const double ell = std::sqrt(std::pow(q.x() / pot.a(), 2) + std::pow(q.y() / pot.b(), 2)) - 1.0;
  EXPECT_NEAR(pot.distance_at(q), ell, 1e-15);
  EXPECT_NEAR(pot.distance_at(Vector2d(1.0, 0.5)), 0.0, 1e-15);  // the corner
}

TEST(HyperellipticPotential, MagnitudeBranchesAndBoundaries) {
  HyperellipticPotential pot(paper());
  const double B = 0.020;
  EXPECT_DOUBLE_EQ(pot.magnitude(-1.0), B);                 // saturated inside (d_max = 1)
  EXPECT_DOUBLE_EQ(pot.magnitude(0.5), B);                  // d < d_max
  EXPECT_DOUBLE_EQ(pot.magnitude(1.0), B);                  // d = d_max: both branches agree
  EXPECT_DOUBLE_EQ(pot.magnitude(1.1), B / (1.1 * 1.1 * 1.1));
  EXPECT_DOUBLE_EQ(pot.magnitude(1.25), B / (1.25 * 1.25 * 1.25));  // d = d_min included
  EXPECT_EQ(pot.magnitude(std::nextafter(1.25, 2.0)), 0.0);
  EXPECT_EQ(pot.magnitude(1e300), 0.0);
  EXPECT_INVALID(pot.magnitude(std::numeric_limits<double>::quiet_NaN()), "d must not be NaN");
}

TEST(HyperellipticPotential, GradientMatchesFiniteDifferences) {
  HyperellipticPotential pot(paper());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-1.6, 1.6), uy(-0.5, 0.5);
  for (int k = 0; k < 200; ++k) {
    const Vector2d p(ux(rng), uy(rng));
    const double h = 1e-6;
    const Vector2d fd((pot.value(p + Vector2d(h, 0)) - pot.value(p - Vector2d(h, 0))) / (2 * h),
                      (pot.value(p + Vector2d(0, h)) - pot.value(p - Vector2d(0, h))) / (2 * h));
    const Vector2d g = pot.gradient(p);
    EXPECT_LE((g - fd).norm(), 1e-5 * std::max(1.0, g.norm())) << p.transpose();
    if (g.norm() > 1e-12) { EXPECT_EIGEN_NEAR(pot.unit_gradient_at(p), g / g.norm(), 1e-12); }
  }
}

TEST(HyperellipticPotential, UnitGradientIsTheCurvesOutwardNormal) {
  HyperellipticPotential pot(paper());
  // Tangent of the curve by finite differences of its parametrisation; the
  // unit gradient must be orthogonal to it and point away from the centre.
  auto curve = [&](double t) {
    const double c = std::cos(t), s = std::sin(t);
    return Vector2d(pot.a() * std::copysign(std::pow(std::abs(c), 0.1), c),
                    pot.b() * std::copysign(std::pow(std::abs(s), 0.1), s));
  };
  for (double t : {0.0, 0.3, 0.7, 1.2, kPi / 2, 2.0, 3.0, 4.0, 5.5}) {
    const Vector2d p = curve(t);
    const Vector2d tangent = (curve(t + 1e-7) - curve(t - 1e-7)).normalized();
    const Vector2d nrm = pot.unit_gradient_at(p);
    EXPECT_NEAR(nrm.norm(), 1.0, 1e-14);
    EXPECT_NEAR(nrm.dot(tangent), 0.0, 1e-5) << "t = " << t;
    EXPECT_GT(nrm.dot(p), 0.0);
  }
  EXPECT_EIGEN_NEAR(pot.unit_gradient_at(Vector2d(0, 0)), Vector2d(0, 1), 0.0);  // documented convention
}

TEST(HyperellipticPotential, RepulsionIsRotationAndTranslationEquivariant) {
  HyperellipticPotential pot(paper());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2.5, 2.5), ang(-kPi, kPi);
  RowMatrixX2d pts(50, 2);
  for (int i = 0; i < 50; ++i) pts.row(i) << u(rng), 0.4 * u(rng);
  const RowMatrixX2d base = pot.repulsion(pts, Pose2(0, 0, 0));
  EXPECT_GT(base.rowwise().norm().maxCoeff(), 0.0);
  for (int k = 0; k < 10; ++k) {
    const Pose2 pose(u(rng) * 10, u(rng) * 10, ang(rng));
    const Matrix2d R = rotation(pose.z());
    const RowMatrixX2d moved = (pts * R.transpose()).rowwise() + pose.head<2>().transpose();
    EXPECT_EIGEN_NEAR(pot.repulsion(moved, pose), base * R.transpose(), 1e-12);
  }
}

TEST(HyperellipticPotential, PushPointsFromObstacleTowardObject) {
  HyperellipticPotential pot(paper());
  RowMatrixX2d pts(1, 2);
  pts << 0.0, 0.5;  // above the object: the push moves the object down (−y)
  const RowMatrixX2d f = pot.repulsion(pts, Pose2(0, 0, 0));
  EXPECT_NEAR(f(0, 0), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(f(0, 1), -0.020);  // d = 0.5/b − 1 < d_max: saturated
}

TEST(HyperellipticPotential, LeverRuleSumsAndKeepsTorque) {
  HyperellipticPotential pot(paper(2.0, 0.5, 1.5));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  RowMatrixX2d pts(40, 2);
  for (int i = 0; i < 40; ++i) pts.row(i) << 1.3 * u(rng), 0.35 * u(rng);
  for (double th : {0.0, 0.7, -2.1}) {
    const Pose2 pose(0.4, -1.0, th);
    const NetRepulsion r = pot.net_repulsion(pts, pose);
    ASSERT_GT(r.active, 0);
    EXPECT_EIGEN_NEAR(Vector2d(r.support_forces.row(0) + r.support_forces.row(1)), r.force, 1e-15);
    // Normal (local-y) component torque about the centre of the two shares at s1, s2.
    const Matrix2d R = rotation(th);
    const double f1y = (R.transpose() * r.support_forces.row(0).transpose()).y();
    const double f2y = (R.transpose() * r.support_forces.row(1).transpose()).y();
    EXPECT_NEAR(pot.s1() * f1y + pot.s2() * f2y, r.torque, 1e-15);
  }
  // A point beyond robot 2's support turns the object: robot 1's share is opposite.
  EXPECT_GT(pot.lever_share_robot2(1.0), 1.0);
  EXPECT_DOUBLE_EQ(pot.lever_share_robot2(0.0), 0.5);
  EXPECT_DOUBLE_EQ(pot.lever_share_robot2(5.0), pot.lever_share_robot2(1.0));  // clamped at L/2
}

TEST(HyperellipticPotential, NormalisationModes) {
  RowMatrixX2d pts(4, 2);
  pts << 0.0, 0.5, 0.0, 0.45, 50.0, 50.0, -60.0, 0.0;  // two active, two far away
  PotentialParams p = paper();
  const NetRepulsion act = HyperellipticPotential(p).net_repulsion(pts, Pose2::Zero());
  p.normalization = Normalization::all_points;
  const NetRepulsion all = HyperellipticPotential(p).net_repulsion(pts, Pose2::Zero());
  p.normalization = Normalization::sum;
  const NetRepulsion sum = HyperellipticPotential(p).net_repulsion(pts, Pose2::Zero());
  EXPECT_EQ(act.active, 2);
  EXPECT_EIGEN_NEAR(act.force * 2.0, sum.force, 1e-15);
  EXPECT_EIGEN_NEAR(all.force * 4.0, sum.force, 1e-15);
  EXPECT_DOUBLE_EQ(act.force.y(), -0.020);  // both saturated
  EXPECT_NEAR(act.min_distance, 0.45 / HyperellipticPotential(p).b() - 1.0, 1e-15);
  const NetRepulsion none = HyperellipticPotential(p).net_repulsion(RowMatrixX2d(0, 2), Pose2::Zero());
  EXPECT_EQ(none.active, 0);
  EXPECT_TRUE(none.force.isZero());
  EXPECT_TRUE(std::isinf(none.min_distance));
}

TEST(HyperellipticPotential, HugeCoordinatesAndLargeNStayFinite) {
  PotentialParams p = paper();
  p.n = 50.0;
  HyperellipticPotential pot(p);
  for (const Vector2d& q : {Vector2d(1e12, 1e12), Vector2d(-1e12, 3.0), Vector2d(1e-300, 0), Vector2d(0.99, 0.24)}) {
    EXPECT_TRUE(std::isfinite(pot.distance_at(q))) << q.transpose();
    EXPECT_TRUE(pot.unit_gradient_at(q).allFinite()) << q.transpose();
    EXPECT_NEAR(pot.unit_gradient_at(q).norm(), 1.0, 1e-14);
  }
  EXPECT_NEAR(pot.distance_at(Vector2d(1e12, 0)), 1e12 / pot.a() - 1.0, 1e-3);
  RowMatrixX2d far(2, 2);
  far << 1e12, 1e12, -1e12, 5.0;
  const NetRepulsion r = pot.net_repulsion(far, Pose2(1e12, 1e12, 1.0));
  EXPECT_TRUE(r.force.allFinite());
  EXPECT_TRUE(std::isfinite(r.min_distance));
}

TEST(HyperellipticPotential, BadParametersNameTheParameter) {
  auto with = [](auto edit) {
    PotentialParams p = paper();
    edit(p);
    return p;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_INVALID(HyperellipticPotential(with([](auto& p) { p.length = 0; })), "length");
  EXPECT_INVALID(HyperellipticPotential(with([](auto& p) { p.length = -1; })), "got -1");
  EXPECT_INVALID(HyperellipticPotential(with([&](auto& p) { p.width = nan; })), "width");
  EXPECT_INVALID(HyperellipticPotential(with([](auto& p) { p.n = 0.5; })), "n must be finite and >= 1, got 0.5");
  EXPECT_INVALID(HyperellipticPotential(with([&](auto& p) { p.n = inf; })), "n must");
  EXPECT_INVALID(HyperellipticPotential(with([](auto& p) { p.B = -0.1; })), "B must");
  EXPECT_INVALID(HyperellipticPotential(with([](auto& p) { p.d_max = 0; })), "d_max");
  EXPECT_INVALID(HyperellipticPotential(with([](auto& p) { p.d_max = 2.0; })), "d_max must be <= d_min");
  EXPECT_INVALID(HyperellipticPotential(with([](auto& p) {
                   p.s1 = 0.5;
                   p.s2 = 0.5;
                 })),
                 "s1 must be < s2");
  EXPECT_INVALID(HyperellipticPotential(with([](auto& p) { p.robot_distance = -1.0; })), "robot_distance");
  EXPECT_INVALID(HyperellipticPotential(with([](auto& p) { p.robot_distance = 3.0; })), "supports must lie");
  HyperellipticPotential pot(paper());
  RowMatrixX2d bad(2, 2);
  bad << 0, 0, nan, 1;
  EXPECT_INVALID(pot.distance(bad), "points_local must be finite");
  EXPECT_INVALID(pot.repulsion(bad, Pose2::Zero()), "at row 1");
  EXPECT_INVALID(pot.net_repulsion(RowMatrixX2d::Zero(1, 2), Pose2(0, inf, 0)), "pose must be finite");
}
