// Collision certificate: clearances by hand (touching is exactly 0, inside is
// −depth), polygons against dense boundary points, circles, motions that sweep
// through thin obstacles, the tolerance guarantee, agreement with brute force on
// random scenes (seeded), and every kind of bad input.
#include <gtest/gtest.h>

#include <iostream>
#include <cmath>
#include <limits>
#include <random>

#include "hyperspring/geometry/collision_certificate.hpp"
#include "test_utils.hpp"

using namespace hyperspring;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

PoseMatrix poses_of(std::initializer_list<Pose2> list) {
  PoseMatrix m(static_cast<Eigen::Index>(list.size()), 3);
  Eigen::Index i = 0;
  for (const Pose2& p : list) m.row(i++) = p.transpose();
  return m;
}

Obstacles points_only(std::initializer_list<Vector2d> list) {
  Obstacles o;
  o.points.resize(static_cast<Eigen::Index>(list.size()), 2);
  Eigen::Index i = 0;
  for (const Vector2d& p : list) o.points.row(i++) = p.transpose();
  return o;
}

CertificateSettings tolerance(double t) {
  CertificateSettings s;
  s.corner_tolerance = t;
  return s;
}

/// Points every `spacing` (or closer) along a polygon's boundary, vertices included.
RowMatrixX2d boundary_points(const ConvexPolygon& poly, double spacing) {
  std::vector<Vector2d> pts;
  const Eigen::Index K = poly.vertices.rows();
  for (Eigen::Index k = 0; k < K; ++k) {
    const Vector2d a = poly.vertices.row(k).transpose(), b = poly.vertices.row((k + 1) % K).transpose();
    const int m = static_cast<int>(std::ceil((b - a).norm() / spacing));
    for (int i = 0; i < m; ++i) pts.push_back(a + (b - a) * (static_cast<double>(i) / m));
  }
  RowMatrixX2d out(static_cast<Eigen::Index>(pts.size()), 2);
  for (std::size_t i = 0; i < pts.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = pts[i].transpose();
  return out;
}

/// Smallest clearance over every obstacle at one pose, by the public per-obstacle functions.
double brute_force(const Pose2& pose, double L, double H, const Obstacles& o) {
  double best = kInf;
  for (Eigen::Index i = 0; i < o.points.rows(); ++i)
    best = std::min(best, rectangle_point_clearance(pose, L, H, o.points.row(i).transpose()));
  for (const auto& p : o.polygons) best = std::min(best, rectangle_polygon_clearance(pose, L, H, p));
  for (const auto& c : o.circles) best = std::min(best, rectangle_circle_clearance(pose, L, H, c));
  return best;
}

/// A random convex polygon: a rotated box or a regular polygon with 3–8 sides.
ConvexPolygon random_polygon(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-3.0, 3.0), size(0.05, 0.8), ang(-kPi, kPi);
  std::uniform_int_distribution<int> sides(3, 8);
  const Vector2d c(pos(rng), pos(rng));
  if (rng() % 2) return make_box(c, size(rng), size(rng), ang(rng));
  const int k = sides(rng);
  const double r = size(rng), phase = ang(rng);
  ConvexPolygon p;
  p.vertices.resize(k, 2);
  for (int i = 0; i < k; ++i) {
    const double t = phase + 2.0 * kPi * i / k;
    p.vertices.row(i) << c.x() + r * std::cos(t), c.y() + r * std::sin(t);
  }
  return p;
}

}  // namespace

// ---- make_box ------------------------------------------------------------------

TEST(MakeBox, AxisAlignedVerticesAreExactAndCounterClockwise) {
  const ConvexPolygon b = make_box(Vector2d(1.0, -2.0), 2.0, 0.5);
  RowMatrixX2d expected(4, 2);
  expected << 0.0, -2.25, 2.0, -2.25, 2.0, -1.75, 0.0, -1.75;
  EXPECT_EQ(b.vertices, expected);
  EXPECT_NO_THROW(validate_polygon(b));
  const ConvexPolygon r = make_box(Vector2d(0, 0), 2.0, 1.0, kPi / 2);
  EXPECT_NEAR(r.vertices(0, 0), 0.5, 1e-15);
  EXPECT_NEAR(r.vertices(0, 1), -1.0, 1e-15);
  EXPECT_NO_THROW(validate_polygon(r));
  EXPECT_INVALID(make_box(Vector2d(0, 0), 0.0, 1.0), "size_x must be finite and > 0, got 0");
  EXPECT_INVALID(make_box(Vector2d(0, 0), 1.0, -1.0), "size_y");
  EXPECT_INVALID(make_box(Vector2d(kNaN, 0), 1.0, 1.0), "center must be finite");
  EXPECT_INVALID(make_box(Vector2d(0, 0), 1.0, 1.0, kInf), "theta must be finite");
}

// ---- single clearances ---------------------------------------------------------

TEST(Clearance, PointTouchingAnEdgeOrCornerIsExactlyZero) {
  const Pose2 pose(0, 0, 0);
  EXPECT_EQ(rectangle_point_clearance(pose, 2.0, 1.0, Vector2d(1.0, 0.3)), 0.0);
  EXPECT_EQ(rectangle_point_clearance(pose, 2.0, 1.0, Vector2d(-0.25, -0.5)), 0.0);
  EXPECT_EQ(rectangle_point_clearance(pose, 2.0, 1.0, Vector2d(1.0, 0.5)), 0.0);  // corner
  EXPECT_EQ(rectangle_point_clearance(Pose2(3.0, -2.0, 0.0), 2.0, 1.0, Vector2d(4.0, -2.25)), 0.0);
}

TEST(Clearance, PointOutsideIsDistanceInsideIsMinusDepth) {
  const Pose2 pose(0, 0, 0);
  EXPECT_EQ(rectangle_point_clearance(pose, 2.0, 1.0, Vector2d(1.5, 0.0)), 0.5);
  EXPECT_DOUBLE_EQ(rectangle_point_clearance(pose, 2.0, 1.0, Vector2d(2.0, 1.5)), std::sqrt(2.0));
  EXPECT_EQ(rectangle_point_clearance(pose, 2.0, 1.0, Vector2d(0.0, 0.0)), -0.5);  // nearest edge: the long one
  EXPECT_EQ(rectangle_point_clearance(pose, 2.0, 1.0, Vector2d(0.75, 0.0)), -0.25);
  EXPECT_EQ(rectangle_point_clearance(pose, 2.0, 1.0, Vector2d(0.5, 0.25)), -0.25);
  // Rotated by 90°: the long axis is world y.
  EXPECT_NEAR(rectangle_point_clearance(Pose2(1, 1, kPi / 2), 2.0, 1.0, Vector2d(1.0, 2.5)), 0.5, 1e-15);
  EXPECT_NEAR(rectangle_point_clearance(Pose2(1, 1, kPi / 2), 2.0, 1.0, Vector2d(1.2, 1.0)), -0.3, 1e-15);
}

TEST(Clearance, PolygonTouchingApartOverlappingAndContaining) {
  const Pose2 pose(0, 0, 0);
  EXPECT_EQ(rectangle_polygon_clearance(pose, 2.0, 1.0, make_box(Vector2d(1.5, 0.0), 1.0, 2.0)), 0.0);
  EXPECT_EQ(rectangle_polygon_clearance(pose, 2.0, 1.0, make_box(Vector2d(1.5, 1.0), 1.0, 1.0)), 0.0);  // corner
  EXPECT_EQ(rectangle_polygon_clearance(pose, 2.0, 1.0, make_box(Vector2d(2.0, 0.0), 1.0, 2.0)), 0.5);
  EXPECT_DOUBLE_EQ(rectangle_polygon_clearance(pose, 2.0, 1.0, make_box(Vector2d(2.5, 2.0), 1.0, 1.0)),
                   std::sqrt(2.0));
  EXPECT_NEAR(rectangle_polygon_clearance(pose, 2.0, 1.0, make_box(Vector2d(1.4, 0.0), 1.0, 2.0)), -0.1, 1e-15);
  // The rectangle inside a big box: it escapes quickest across its short side (0.5 + 5).
  EXPECT_EQ(rectangle_polygon_clearance(pose, 2.0, 1.0, make_box(Vector2d(0.0, 0.0), 10.0, 10.0)), -5.5);
  // A diamond whose tip points at the long edge from 0.2 above it.
  ConvexPolygon diamond;
  diamond.vertices.resize(4, 2);
  diamond.vertices << 0.0, 0.7, 0.5, 1.2, 0.0, 1.7, -0.5, 1.2;
  EXPECT_NEAR(rectangle_polygon_clearance(pose, 2.0, 1.0, diamond), 0.2, 1e-15);
  // Shifted left, the rectangle's corner (−0.5, 0.5) faces the diamond's edge on x + y = 0.7.
  EXPECT_NEAR(rectangle_polygon_clearance(Pose2(-1.5, 0.0, 0.0), 2.0, 1.0, diamond), 0.7 / std::sqrt(2.0), 1e-15);
}

TEST(Clearance, CircleIsCentreClearanceMinusRadius) {
  const Pose2 pose(0, 0, 0);
  EXPECT_EQ(rectangle_circle_clearance(pose, 2.0, 1.0, Circle{Vector2d(2.0, 0.0), 0.5}), 0.5);
  EXPECT_EQ(rectangle_circle_clearance(pose, 2.0, 1.0, Circle{Vector2d(1.5, 0.0), 0.5}), 0.0);
  EXPECT_EQ(rectangle_circle_clearance(pose, 2.0, 1.0, Circle{Vector2d(0.75, 0.0), 0.25}), -0.5);
  EXPECT_NEAR(rectangle_circle_clearance(pose, 2.0, 1.0, Circle{Vector2d(2.0, 1.5), 0.5}), std::sqrt(2.0) - 0.5,
              1e-15);
  // Touching at a corner, diagonally.
  EXPECT_NEAR(rectangle_circle_clearance(pose, 2.0, 1.0, Circle{Vector2d(1.3, 0.9), 0.5}), 0.0, 1e-15);
}

TEST(Clearance, PolygonAgreesWithDenseBoundaryPointsWhenApart) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), ang(-kPi, kPi);
  const double spacing = 0.01;
  int apart = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const ConvexPolygon poly = random_polygon(rng);
    const Pose2 pose(pos(rng), pos(rng), ang(rng));
    const double exact = rectangle_polygon_clearance(pose, 1.5, 0.4, poly);
    if (exact <= 0.0) continue;
    ++apart;
    const RowMatrixX2d pts = boundary_points(poly, spacing);
    double sampled = kInf;
    for (Eigen::Index i = 0; i < pts.rows(); ++i)
      sampled = std::min(sampled, rectangle_point_clearance(pose, 1.5, 0.4, pts.row(i).transpose()));
    EXPECT_GE(sampled, exact - 1e-12) << "trial " << trial;
    EXPECT_LE(sampled, exact + 0.5 * spacing + 1e-12) << "trial " << trial;
  }
  EXPECT_GT(apart, 50);
}

TEST(Clearance, OverlapDepthIsTheSmallestSeparatingTranslation) {
  // Shifting the polygon by its depth along the reported witness direction is not
  // needed: check instead that moving the rectangle by depth + ε along the best
  // axis separates it, and by depth − ε does not, for axis-aligned overlaps.
  const ConvexPolygon box = make_box(Vector2d(0.9, 0.2), 0.6, 0.6);  // overlaps x by 0.4, y by 0.6
  const double c = rectangle_polygon_clearance(Pose2(0, 0, 0), 2.0, 1.0, box);
  EXPECT_NEAR(c, -0.4, 1e-15);
  EXPECT_GT(rectangle_polygon_clearance(Pose2(-0.4 - 1e-9, 0, 0), 2.0, 1.0, box), 0.0);
  EXPECT_LT(rectangle_polygon_clearance(Pose2(-0.4 + 1e-9, 0, 0), 2.0, 1.0, box), 0.0);
}

// ---- certify_path --------------------------------------------------------------

TEST(CertifyPath, SinglePoseTouchingPointIsZeroAndNotCollisionFree) {
  const CertificateResult r = certify_path(poses_of({Pose2(0, 0, 0)}), 2.0, 1.0, points_only({{3, 3}, {1.0, 0.2}}));
  EXPECT_EQ(r.min_clearance, 0.0);
  EXPECT_FALSE(r.collision_free);
  EXPECT_EQ(r.clearance_lower_bound, 0.0);
  EXPECT_EQ(r.segment, 0);
  EXPECT_EQ(r.fraction, 0.0);
  EXPECT_EQ(r.checks, 1);
  EXPECT_EIGEN_NEAR(r.witness_point, Vector2d(1.0, 0.2), 0.0);
}

TEST(CertifyPath, NoObstaclesIsInfinitelyClear) {
  const CertificateResult r = certify_path(poses_of({Pose2(0, 0, 0), Pose2(1, 0, 0)}), 2.0, 1.0, Obstacles{});
  EXPECT_EQ(r.min_clearance, kInf);
  EXPECT_EQ(r.clearance_lower_bound, kInf);
  EXPECT_TRUE(r.collision_free);
  EXPECT_EQ(r.checks, 0);
  EXPECT_TRUE(std::isnan(r.witness_point.x()));
}

TEST(CertifyPath, ThinPointPassedBetweenTwoPosesIsCaught) {
  const PoseMatrix poses = poses_of({Pose2(-3, 0, 0), Pose2(3, 0, 0)});
  const Obstacles o = points_only({{0.0, 0.05}});
  EXPECT_GT(rectangle_point_clearance(poses.row(0).transpose(), 2.0, 0.4, o.points.row(0).transpose()), 1.9);
  EXPECT_GT(rectangle_point_clearance(poses.row(1).transpose(), 2.0, 0.4, o.points.row(0).transpose()), 1.9);
  const CertificateResult r = certify_path(poses, 2.0, 0.4, o);
  EXPECT_LE(r.min_clearance, 0.0);
  EXPECT_NEAR(r.min_clearance, -0.15, 1e-12);  // nearest edge 0.2 − 0.05 away, once |x| ≤ 0.85
  EXPECT_FALSE(r.collision_free);
  EXPECT_EQ(r.segment, 0);
  EXPECT_GT(r.fraction, 0.3);
  EXPECT_LT(r.fraction, 0.7);
  EXPECT_EQ(r.checks, 2 + 3000 - 1);  // 6 m at 2 mm per check
}

TEST(CertifyPath, ThinBoxPassedBetweenTwoPosesIsCaught) {
  Obstacles o;
  o.polygons.push_back(make_box(Vector2d(0.0, 0.0), 0.005, 1.0));  // a 5 mm wall
  const PoseMatrix poses = poses_of({Pose2(-2, 0, 0), Pose2(2, 0, 0)});
  const CertificateResult r = certify_path(poses, 2.0, 0.4, o);
  EXPECT_LE(r.min_clearance, 0.0);
  EXPECT_FALSE(r.collision_free);
  // Without sub-sampling (one huge step) only the clear end poses are sampled; the bound
  // proves nothing, so the proof pass bisects the motion and finds the wall.
  const CertificateResult coarse = certify_path(poses, 2.0, 0.4, o, tolerance(100.0));
  EXPECT_TRUE(coarse.sampled_collision_free);
  EXPECT_FALSE(coarse.collision_free);
  EXPECT_LE(coarse.min_clearance, 0.0);
  EXPECT_GT(coarse.checks, 2);
  // With no check budget beyond the sampling, nothing is proven and only the ends are checked.
  CertificateSettings budget = tolerance(100.0);
  budget.max_checks = 2;
  const CertificateResult ends = certify_path(poses, 2.0, 0.4, o, budget);
  EXPECT_GT(ends.min_clearance, 0.9);
  EXPECT_LT(ends.clearance_lower_bound, 0.0);
  EXPECT_FALSE(ends.collision_free);
  EXPECT_EQ(ends.checks, 2);
}

TEST(CertifyPath, RotationOnlySweepsACornerThroughAPoint) {
  // L = 2, H = 0.2 turning 0 → 90° about its centre; a point at radius 0.7 on the
  // 45° diagonal is clear at both ends and on the long axis half-way.
  const Vector2d point(0.7 * std::cos(kPi / 4), 0.7 * std::sin(kPi / 4));
  const PoseMatrix poses = poses_of({Pose2(0, 0, 0), Pose2(0, 0, kPi / 2)});
  const Obstacles o = points_only({point});
  EXPECT_GT(rectangle_point_clearance(poses.row(0).transpose(), 2.0, 0.2, point), 0.3);
  EXPECT_GT(rectangle_point_clearance(poses.row(1).transpose(), 2.0, 0.2, point), 0.3);
  const double tol = 1e-3;
  const CertificateResult r = certify_path(poses, 2.0, 0.2, o, tolerance(tol));
  EXPECT_NEAR(r.min_clearance, -0.1, tol);
  EXPECT_NEAR(r.fraction, 0.5, 0.01);
  EXPECT_NEAR(r.worst_pose.z(), kPi / 4, 0.02);
  EXPECT_EIGEN_NEAR(r.witness_point, point, 0.0);
  // R|Δθ| = hypot(1, 0.1)·π/2 per tol.
  EXPECT_EQ(r.checks, 2 + static_cast<Eigen::Index>(std::ceil(std::hypot(1.0, 0.1) * kPi / 2 / tol)) - 1);
}

TEST(CertifyPath, CircleSweptAcross) {
  Obstacles o;
  o.circles.push_back(Circle{Vector2d(0.0, 0.6), 0.1});
  const PoseMatrix poses = poses_of({Pose2(-3, 0, 0), Pose2(3, 0, 0)});
  const CertificateResult clear = certify_path(poses, 2.0, 0.4, o);  // passes 0.6 − 0.1 − 0.2 = 0.3 below
  EXPECT_NEAR(clear.min_clearance, 0.3, 1e-12);
  EXPECT_TRUE(clear.collision_free);
  EXPECT_NEAR(clear.witness_point.y(), 0.5, 1e-12);
  o.circles[0].center.y() = 0.25;
  const CertificateResult hit = certify_path(poses, 2.0, 0.4, o);
  EXPECT_NEAR(hit.min_clearance, -0.05, 1e-12);
  EXPECT_FALSE(hit.collision_free);
}

TEST(CertifyPath, TheLowerBoundHoldsAgainstAMuchFinerCheck) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-2.0, 2.0), ang(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Obstacles o;
    o.points.resize(40, 2);
    for (Eigen::Index i = 0; i < 40; ++i) o.points.row(i) << pos(rng), pos(rng);
    o.polygons.push_back(random_polygon(rng));
    PoseMatrix poses(4, 3);
    for (Eigen::Index i = 0; i < 4; ++i) poses.row(i) << pos(rng), pos(rng), ang(rng);
    const CertificateResult coarse = certify_path(poses, 1.0, 0.3, o, tolerance(0.05));
    const CertificateResult fine = certify_path(poses, 1.0, 0.3, o, tolerance(2e-4));
    EXPECT_GE(fine.min_clearance, coarse.clearance_lower_bound - 1e-12) << "trial " << trial;
    EXPECT_GE(coarse.clearance_lower_bound, coarse.min_clearance - 0.025 - 1e-15);
    EXPECT_LE(fine.min_clearance, coarse.min_clearance + 1e-4 + 1e-12);
  }
}

// Every checked pose, with and without culling, equals brute force over all obstacles.
class CertifyBruteForce : public ::testing::TestWithParam<int> {};

TEST_P(CertifyBruteForce, MatchesBruteForceAtEveryCheckedPose) {
  std::mt19937 rng(static_cast<unsigned>(GetParam()));
  std::uniform_real_distribution<double> pos(-3.0, 3.0), step(-0.4, 0.4), ang(-kPi, kPi), size(0.2, 2.0);
  const double L = size(rng), H = 0.5 * size(rng);
  Obstacles o;
  const Eigen::Index m = 1 + rng() % 300;
  o.points.resize(m, 2);
  for (Eigen::Index i = 0; i < m; ++i) o.points.row(i) << pos(rng), pos(rng);
  for (int k = 0, np = static_cast<int>(rng() % 4); k < np; ++k) o.polygons.push_back(random_polygon(rng));
  for (int k = 0, nc = static_cast<int>(rng() % 4); k < nc; ++k)
    o.circles.push_back(Circle{Vector2d(pos(rng), pos(rng)), 0.05 + 0.3 * std::abs(step(rng))});
  const Eigen::Index n = 1 + rng() % 8;
  PoseMatrix poses(n, 3);
  poses.row(0) << pos(rng), pos(rng), ang(rng);
  for (Eigen::Index i = 1; i < n; ++i) poses.row(i) = poses.row(i - 1) + Eigen::RowVector3d(step(rng), step(rng), step(rng));

  // Poses only (a tolerance so large nothing is sub-sampled).
  double at_poses = kInf;
  for (Eigen::Index i = 0; i < n; ++i) at_poses = std::min(at_poses, brute_force(poses.row(i).transpose(), L, H, o));
  CertificateSettings only_poses = tolerance(1e6);
  only_poses.max_checks = n;  // no budget for the proof pass: exactly the given poses
  const CertificateResult r_poses = certify_path(poses, L, H, o, only_poses);
  EXPECT_EQ(r_poses.min_clearance, at_poses);
  EXPECT_EQ(r_poses.checks, n);
  EXPECT_EQ(brute_force(r_poses.worst_pose, L, H, o), r_poses.min_clearance);

  // Sub-sampled: the same samples as the certificate takes.
  const double tol = 0.05, R = std::hypot(L / 2, H / 2);
  double sampled = at_poses;
  Eigen::Index checks = n;
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    const Pose2 a = poses.row(i).transpose(), b = poses.row(i + 1).transpose();
    const double motion = (b.head<2>() - a.head<2>()).norm() + R * std::abs(b.z() - a.z());
    const auto steps = static_cast<Eigen::Index>(std::max(1.0, std::ceil(motion / tol)));
    for (Eigen::Index k = 1; k < steps; ++k)
      sampled = std::min(sampled, brute_force(a + (static_cast<double>(k) / steps) * (b - a), L, H, o));
    checks += steps - 1;
  }
  CertificateSettings sampling = tolerance(tol);
  sampling.max_checks = checks;  // the regular sampling only (no proof pass)
  const CertificateResult r = certify_path(poses, L, H, o, sampling);
  EXPECT_EQ(r.min_clearance, sampled);
  EXPECT_EQ(r.checks, checks);
  EXPECT_EQ(r.sampled_collision_free, sampled > 0.0);
  EXPECT_EQ(r.collision_free, r.clearance_lower_bound > 0.0);
  EXPECT_EQ(brute_force(r.worst_pose, L, H, o), r.min_clearance);
  EXPECT_GE(r.fraction, 0.0);
  EXPECT_LE(r.fraction, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Seeds, CertifyBruteForce, ::testing::Range(1, 41));

TEST(CertifyPath, ThousandsOfPointsAndHundredsOfPosesCullNothing) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-4.5, 4.5);
  Obstacles o;
  o.points.resize(5000, 2);
  for (Eigen::Index i = 0; i < 5000; ++i) o.points.row(i) << pos(rng), pos(rng);
  PoseMatrix poses(300, 3);
  for (Eigen::Index i = 0; i < 300; ++i) poses.row(i) << -4.0 + 8.0 * i / 299.0, 0.5 * std::sin(i * 0.05), 0.01 * i;
  // Speed is measured by benchmarks, never asserted here; this checks that the culling drops nothing.
  const CertificateResult r = certify_path(poses, 1.0, 0.3, o);
  EXPECT_GT(r.checks, 4000);
  double at_poses = kInf;
  for (Eigen::Index i = 0; i < 300; ++i) at_poses = std::min(at_poses, brute_force(poses.row(i).transpose(), 1.0, 0.3, o));
  EXPECT_LE(r.min_clearance, at_poses);
}

TEST(CertifyPath, TiesGoToTheEarliestPlaceOnThePath) {
  // Two points touched equally, one at each end pose: the first pose is reported.
  const PoseMatrix poses = poses_of({Pose2(0, 0, 0), Pose2(10, 0, 0)});
  const CertificateResult r = certify_path(poses, 2.0, 1.0, points_only({{11.0, 0.0}, {-1.0, 0.0}}), tolerance(1.0));
  EXPECT_EQ(r.min_clearance, 0.0);
  EXPECT_EQ(r.segment, 0);
  EXPECT_EQ(r.fraction, 0.0);
  EXPECT_EIGEN_NEAR(r.witness_point, Vector2d(-1.0, 0.0), 0.0);
}

TEST(CertifyPath, BadInputThrowsNamingTheArgument) {
  const PoseMatrix ok = poses_of({Pose2(0, 0, 0), Pose2(1, 0, 0)});
  const Obstacles none;
  EXPECT_INVALID(certify_path(PoseMatrix(0, 3), 1.0, 1.0, none), "poses must be N×3 with N ≥ 1, got 0×3");
  PoseMatrix nan = ok;
  nan(1, 2) = kNaN;
  EXPECT_INVALID(certify_path(nan, 1.0, 1.0, none), "at row 1");
  EXPECT_INVALID(certify_path(ok, 0.0, 1.0, none), "length must be finite and > 0, got 0");
  EXPECT_INVALID(certify_path(ok, 1.0, kNaN, none), "width must be finite and > 0, got nan");
  EXPECT_INVALID(certify_path(ok, 1.0, 1.0, none, tolerance(0.0)), "settings.corner_tolerance");
  CertificateSettings few;
  few.max_checks = 10;
  EXPECT_INVALID(certify_path(ok, 1.0, 1.0, none, few), "more than settings.max_checks = 10");
  few.max_checks = 0;
  EXPECT_INVALID(certify_path(ok, 1.0, 1.0, none, few), "settings.max_checks must be >= 1, got 0");

  Obstacles bad_points = points_only({{0, 0}, {kInf, 1}});
  EXPECT_INVALID(certify_path(ok, 1.0, 1.0, bad_points), "obstacles.points must be finite, got (inf, 1) at row 1");

  Obstacles polys;
  polys.polygons.push_back(make_box(Vector2d(5, 5), 1, 1));
  ConvexPolygon two;
  two.vertices.resize(2, 2);
  two.vertices << 0, 0, 1, 0;
  polys.polygons.push_back(two);
  EXPECT_INVALID(certify_path(ok, 1.0, 1.0, polys), "obstacles.polygons[1] must have at least 3 vertices");
  ConvexPolygon cw = make_box(Vector2d(0, 0), 1, 1);
  cw.vertices = cw.vertices.colwise().reverse().eval();
  polys.polygons[1] = cw;
  EXPECT_INVALID(certify_path(ok, 1.0, 1.0, polys), "obstacles.polygons[1] must be convex and counter-clockwise");
  ConvexPolygon dart;
  dart.vertices.resize(4, 2);
  dart.vertices << 0, 0, 2, 1, 0, 2, 0.5, 1;  // non-convex at (0.5, 1)
  polys.polygons[1] = dart;
  EXPECT_INVALID(certify_path(ok, 1.0, 1.0, polys), "turns clockwise at vertex 3");
  ConvexPolygon twice;  // a pentagram-like double loop: left turns only, winding 2
  twice.vertices.resize(5, 2);
  for (int i = 0; i < 5; ++i) twice.vertices.row(i) << std::cos(4 * kPi * i / 5), std::sin(4 * kPi * i / 5);
  polys.polygons[1] = twice;
  EXPECT_INVALID(certify_path(ok, 1.0, 1.0, polys), "must wind once");
  ConvexPolygon repeated = make_box(Vector2d(0, 0), 1, 1);
  repeated.vertices.row(1) = repeated.vertices.row(0);
  polys.polygons[1] = repeated;
  EXPECT_INVALID(certify_path(ok, 1.0, 1.0, polys), "zero-length edge");
  ConvexPolygon nan_poly = make_box(Vector2d(0, 0), 1, 1);
  nan_poly.vertices(2, 0) = kNaN;
  polys.polygons[1] = nan_poly;
  EXPECT_INVALID(certify_path(ok, 1.0, 1.0, polys), "obstacles.polygons[1] vertices must be finite");

  Obstacles circles;
  circles.circles.push_back(Circle{Vector2d(0, 0), 0.0});
  EXPECT_INVALID(certify_path(ok, 1.0, 1.0, circles), "obstacles.circles[0].radius must be finite and > 0, got 0");
  circles.circles[0] = Circle{Vector2d(kNaN, 0), 1.0};
  EXPECT_INVALID(certify_path(ok, 1.0, 1.0, circles), "obstacles.circles[0].center must be finite");

  EXPECT_INVALID(rectangle_point_clearance(Pose2(0, 0, kNaN), 1.0, 1.0, Vector2d(0, 0)), "pose must be finite");
  EXPECT_INVALID(rectangle_point_clearance(Pose2(0, 0, 0), 1.0, 1.0, Vector2d(kNaN, 0)), "point must be finite");
  EXPECT_INVALID(rectangle_polygon_clearance(Pose2(0, 0, 0), 1.0, 1.0, two), "polygon must have at least 3");
  EXPECT_INVALID(rectangle_circle_clearance(Pose2(0, 0, 0), 1.0, -1.0, Circle{Vector2d(0, 0), 1.0}), "width");
  EXPECT_INVALID(rectangle_circle_clearance(Pose2(0, 0, 0), 1.0, 1.0, Circle{Vector2d(0, 0), -1.0}),
                 "circle.radius must be finite and > 0, got -1");
}

TEST(CertifyPath, HugeButFiniteCoordinatesStayFinite) {
  Obstacles o = points_only({{1e300, -1e300}, {0.0, 3.0}});
  const CertificateResult r = certify_path(poses_of({Pose2(0, 0, 0)}), 2.0, 1.0, o);
  EXPECT_EQ(r.min_clearance, 2.5);
  EXPECT_TRUE(std::isfinite(rectangle_point_clearance(Pose2(0, 0, 0), 2.0, 1.0, Vector2d(1e300, 1e300))));
}
