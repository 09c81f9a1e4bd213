// The `adaptive` correction: the formation certificate, the self-check and
// report, and each option's mechanism on a scene built to show it.
#include <gtest/gtest.h>

#include <cmath>

#include "hyperspring/geometry/formation_certificate.hpp"
#include "hyperspring/method/spring_path_optimizer.hpp"
#include "method/models/adaptive.hpp"
#include "test_utils.hpp"

using namespace hyperspring;

namespace {
// L = 2, H = 0.4, C = 1.5 (s1 = −0.75, s2 = 0.75), robots r = 0.2.
const HyperellipticPotential kObject(2.0, 0.4, 1.5);

struct Straight {
  RowMatrixX2d P;
  VectorXd theta;
};
// Robot 1's points of the object moving along y = y0 from x = 0 to x = 8, N poses.
Straight straight(Eigen::Index n = 30, double y0 = 0.0) {
  Straight s{RowMatrixX2d(n, 2), VectorXd::Zero(n)};
  for (Eigen::Index i = 0; i < n; ++i) s.P.row(i) << -0.75 + 8.0 * static_cast<double>(i) / (n - 1), y0;
  return s;
}
// A box's boundary sampled every 2 cm.
RowMatrixX2d box_points(double x0, double y0, double x1, double y1) {
  std::vector<Vector2d> pts;
  for (double x = x0; x <= x1 + 1e-9; x += 0.02) {
    pts.emplace_back(x, y0);
    pts.emplace_back(x, y1);
  }
  for (double y = y0; y <= y1 + 1e-9; y += 0.02) {
    pts.emplace_back(x0, y);
    pts.emplace_back(x1, y);
  }
  RowMatrixX2d out(static_cast<Eigen::Index>(pts.size()), 2);
  for (std::size_t k = 0; k < pts.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = pts[k].transpose();
  return out;
}
RowMatrixX2d stack(const RowMatrixX2d& a, const RowMatrixX2d& b) {
  RowMatrixX2d out(a.rows() + b.rows(), 2);
  out << a, b;
  return out;
}
// Aisle walls at y = ±1.6 m from x = −1.5 m, sampled every 2.5 cm (k_max + 1 points each).
RowMatrixX2d aisle_walls(int k_max) {
  RowMatrixX2d walls(2 * (k_max + 1), 2);
  for (int k = 0; k <= k_max; ++k) {
    walls.row(2 * k) << -1.5 + 0.025 * k, 1.6;
    walls.row(2 * k + 1) << -1.5 + 0.025 * k, -1.6;
  }
  return walls;
}
OptimizerSettings adaptive_settings() {
  OptimizerSettings s;
  s.model = ObstacleModel::adaptive;
  s.adaptive.time_budget = 10.0;  // deterministic: attempts, not the clock, bound the tests
  return s;
}
bool certified_on(const OptimizerResult& r, const RowMatrixX2d& pts) {
  Obstacles o;
  o.points = pts;
  return certify_formation(r.object_poses, 2.0, 0.4, -0.75, 0.75, 0.2, o).collision_free;
}
}  // namespace

TEST(FormationCertificate, ARobotDiscHittingIsACollisionEvenWhenTheObjectClears) {
  // A 2 m × 0.3 m object: the 0.2 m discs at x = ±0.75 stick out 0.05 m on either side.
  PoseMatrix poses(2, 3);
  poses << 0.0, 0.0, 0.0, 1.0, 0.0, 0.0;
  Obstacles o;
  o.points.resize(1, 2);
  o.points << 1.75, 0.18;  // 0.03 m beside the object, 0.02 m inside robot 2's disc at (1.75, 0)
  const FormationCertificateResult r = certify_formation(poses, 2.0, 0.3, -0.75, 0.75, 0.2, o);
  EXPECT_TRUE(r.object.collision_free);
  EXPECT_FALSE(r.collision_free);
  EXPECT_NEAR(r.robot_clearance, 0.18 - 0.2, 1e-12);
  EXPECT_EQ(r.robot, 2);
  EXPECT_LE(r.clearance_lower_bound, r.robot_clearance);
  o.points << 3.0, 1.0;
  EXPECT_TRUE(certify_formation(poses, 2.0, 0.3, -0.75, 0.75, 0.2, o).collision_free);
  EXPECT_INVALID(certify_formation(poses, 2.0, 0.3, -0.75, 0.75, -0.1, o), "robot_radius");
}

TEST(AdaptiveCorrection, ReturnsAPathItCanProveClearUnchanged) {
  const Straight s = straight();
  const RowMatrixX2d pts = box_points(3.0, 1.0, 4.0, 2.0);  // 0.8 m beside the object
  const OptimizerResult r = SpringPathOptimizer(kObject, adaptive_settings()).optimize(s.P, s.theta, pts);
  ASSERT_EQ(r.attempts.size(), 1u);
  EXPECT_EQ(r.attempts[0].kind, "unchanged");
  EXPECT_EQ(r.certified_attempt, 0);
  EXPECT_EQ(r.P, s.P);
  EXPECT_EQ(r.theta, s.theta);
}

TEST(AdaptiveCorrection, CertifiesAPathThroughAnIntrudingBoxAndReportsTheAttempts) {
  const Straight s = straight();
  const RowMatrixX2d pts = box_points(3.5, 0.1, 4.3, 0.9);  // 0.1 m into the object's band
  OptimizerSettings paper;
  const OptimizerResult h = SpringPathOptimizer(kObject, paper).optimize(s.P, s.theta, pts);
  const OptimizerResult r = SpringPathOptimizer(kObject, adaptive_settings()).optimize(s.P, s.theta, pts);
  ASSERT_GE(r.attempts.size(), 2u);
  EXPECT_FALSE(r.attempts[0].certified);
  ASSERT_GE(r.certified_attempt, 1);
  EXPECT_EQ(r.certified_attempt, r.returned_attempt);
  EXPECT_TRUE(r.attempts[static_cast<std::size_t>(r.certified_attempt)].certified);
  EXPECT_TRUE(certified_on(r, pts));
  EXPECT_GT(r.correction_seconds, 0.0);
  (void)h;
}

TEST(AdaptiveCorrection, AnAttemptEndsAtItsFirstCertifiedCheckpoint) {
  const Straight s = straight();
  const RowMatrixX2d pts = box_points(3.5, 0.1, 4.3, 0.9);
  OptimizerSettings every = adaptive_settings(), end_only = adaptive_settings();
  every.adaptive.check_every = 10;
  end_only.adaptive.check_every = 0;
  const OptimizerResult a = SpringPathOptimizer(kObject, every).optimize(s.P, s.theta, pts);
  const OptimizerResult b = SpringPathOptimizer(kObject, end_only).optimize(s.P, s.theta, pts);
  ASSERT_GE(a.certified_attempt, 1);
  ASSERT_EQ(a.certified_attempt, b.certified_attempt);  // nothing before it changed: the same attempt certifies
  const AdaptiveAttempt& ra = a.attempts[static_cast<std::size_t>(a.certified_attempt)];
  const AdaptiveAttempt& rb = b.attempts[static_cast<std::size_t>(b.certified_attempt)];
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_EQ(rb.sweeps, rb.iterations);  // end only: the whole budget
  EXPECT_LT(ra.sweeps, ra.iterations);  // a checkpoint certified first
  EXPECT_EQ(ra.sweeps % 10, 0);
  EXPECT_EQ(a.sweeps, ra.sweeps);
  EXPECT_TRUE(certified_on(a, pts));
  EXPECT_GT(ra.clearance, every.adaptive.clearance_margin);
  // Stopping earlier leaves the path nearer the given one.
  EXPECT_LT((a.P - s.P).norm(), (b.P - s.P).norm());
  every.adaptive.check_every = -1;
  EXPECT_INVALID(SpringPathOptimizer(kObject, every), "adaptive.check_every must be >= 0");
}

TEST(AdaptiveCorrection, TriesATunedProfilesCoefficientsAfterTheLattice) {
  const Straight s = straight();
  const RowMatrixX2d pts = box_points(3.5, 0.1, 4.3, 0.9);
  PotentialParams weak = kObject.params();
  weak.B = 0.001;  // the given coefficients (kept by the rule) barely push
  const HyperellipticPotential pot(weak);
  OptimizerSettings set = adaptive_settings();
  set.adaptive.adapt_coefficients = false;
  set.adaptive.B_min = set.adaptive.B_max = 0.001;  // "escalated" as weak as the rule
  set.adaptive.lattice = false;
  AdaptiveCandidate strong;
  strong.name = "strong";
  strong.B = 0.08;
  strong.iterations = 120;
  set.adaptive.candidates = {strong};
  const OptimizerResult r = SpringPathOptimizer(pot, set).optimize(s.P, s.theta, pts);
  ASSERT_GE(r.attempts.size(), 4u);
  EXPECT_EQ(r.attempts[1].kind, "rule");
  EXPECT_EQ(r.attempts[2].kind, "escalated");
  EXPECT_FALSE(r.attempts[1].certified || r.attempts[2].certified);
  EXPECT_EQ(r.attempts[3].kind, "profile");
  EXPECT_EQ(r.attempts[3].profile, "strong");
  EXPECT_DOUBLE_EQ(r.attempts[3].B, 0.08);
  EXPECT_EQ(r.attempts[3].iterations, 120);
  EXPECT_EQ(r.certified_attempt, 3);
  EXPECT_TRUE(certified_on(r, pts));
  set.adaptive.candidates[0].d_min = 0.5;
  EXPECT_INVALID(SpringPathOptimizer(pot, set), "adaptive.candidates[0] (strong).d_min must be finite and >= d_max, got 0.5");
}

TEST(AdaptiveCorrection, WhenNothingCertifiesReturnsTheBestAttemptFlagged) {
  const Straight s = straight();
  // A wall across the whole aisle: nothing can pass.
  RowMatrixX2d wall(81, 2);
  for (int k = 0; k <= 80; ++k) wall.row(k) << 4.0, -4.0 + 0.1 * k;
  OptimizerSettings set = adaptive_settings();
  set.adaptive.max_attempts = 5;
  const OptimizerResult r = SpringPathOptimizer(kObject, set).optimize(s.P, s.theta, wall);
  EXPECT_EQ(r.attempts.size(), 5u);
  EXPECT_EQ(r.certified_attempt, -1);
  ASSERT_GE(r.returned_attempt, 0);
  double best = -1e9;
  for (const AdaptiveAttempt& a : r.attempts) best = std::max(best, a.clearance);
  EXPECT_EQ(r.attempts[static_cast<std::size_t>(r.returned_attempt)].clearance, best);
}

TEST(AdaptiveCorrection, ProximityWeightingLetsACloseObstacleOutvoteAFarWall) {
  // One point 0.02 m above the object's top edge at its centre (d ≈ 0.06); a wall of 20
  // points 0.2 m below it (d ≈ 0.93, inside the saturated band like the close point).
  RowMatrixX2d pts(21, 2);
  pts.row(0) << 0.0, 0.22;
  for (int k = 0; k < 20; ++k) pts.row(k + 1) << -0.4 + 0.04 * k, -0.40;
  const Vector2d P(-0.75, 0.0), e(1.0, 0.0);
  RowMatrixX2d path(2, 2);
  path << -0.75, 0.0, 5.0, 0.0;
  auto lateral_push = [&](bool proximity) {
    OptimizerSettings s = adaptive_settings();
    s.adaptive.proximity_weighting = proximity;
    const detail::ModelInputs in{kObject, s, pts, path};
    detail::AdaptiveModel m(in);
    const detail::PushShares f = m.push(0, P, e);
    return (f.robot1 + f.robot2).y();
  };
  EXPECT_GT(lateral_push(false), 0.0);  // count average: the wall's 60 points push it up, into the close point
  EXPECT_LT(lateral_push(true), 0.0);   // proximity weights: the close point pushes it down, away
}

TEST(AdaptiveCorrection, BendingSpringsStraightenAZigZagAtRestLength) {
  // A zig-zag with every segment at its rest length: the length-only springs leave it standing.
  const Eigen::Index n = 21;
  RowMatrixX2d P(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) P.row(i) << 0.3 * static_cast<double>(i), (i % 2 == 0 || i == n - 1) ? 0.0 : 0.1;
  const VectorXd theta = VectorXd::Zero(n);
  const RowMatrixX2d none(0, 2);
  auto deviation = [&](bool bending) {
    OptimizerSettings s = adaptive_settings();
    s.adaptive.bending = bending;
    s.adaptive.bending_k = 2.0;
    const detail::OptimizeCall c{kObject, s, P, theta, none, std::nullopt, std::nullopt};
    const OptimizerResult r = detail::run_adaptive_attempt(c);
    return r.P.col(1).cwiseAbs().maxCoeff();
  };
  const double off = deviation(false), on = deviation(true);
  EXPECT_GT(off, 0.09);      // the length-only springs leave the 0.1 m zig-zag standing
  EXPECT_LT(on, 0.8 * off);  // bending springs: no longer an equilibrium (0.100 → 0.073 m in 30 sweeps; the
                             // length springs, 5 % longer than the straight chord, resist the rest)
}

TEST(AdaptiveCorrection, HeadingExplorationReachesTheSlalomWeave) {
  // Three 0.8 m pallets alternating sides, each 0.1 m into the straight path's band, in a 3.2 m aisle.
  const Straight s = straight(30);
  RowMatrixX2d pts = stack(stack(box_points(2.1, 0.1, 2.9, 0.9), box_points(4.1, -0.9, 4.9, -0.1)),
                           box_points(6.1, 0.1, 6.9, 0.9));
  pts = stack(pts, aisle_walls(480));
  OptimizerSettings on = adaptive_settings(), off = adaptive_settings();
  on.adaptive.max_attempts = off.adaptive.max_attempts = 40;
  off.adaptive.heading_exploration = false;
  on.adaptive.lattice = off.adaptive.lattice = false;  // the shifted / repaired candidates alone
  // 40 attempts take longer than the default test budget under the sanitizers, and the budget is
  // checked inside attempts: the attempt bound, not the clock, is what this test is about.
  on.adaptive.time_budget = off.adaptive.time_budget = 300.0;
  const OptimizerResult r_off = SpringPathOptimizer(kObject, off).optimize(s.P, s.theta, pts);
  const OptimizerResult r_on = SpringPathOptimizer(kObject, on).optimize(s.P, s.theta, pts);
  EXPECT_EQ(r_off.certified_attempt, -1);
  EXPECT_GE(r_on.certified_attempt, 0);
  EXPECT_TRUE(certified_on(r_on, pts));
}

namespace {
// Four 0.8 m pallets alternating sides 2 m apart, each 0.12 m into the straight path's band, aisle walls at ±1.6 m.
RowMatrixX2d tight_slalom() {
  RowMatrixX2d pts = stack(stack(box_points(1.6, -0.92, 2.4, -0.12), box_points(3.6, 0.12, 4.4, 0.92)),
                           stack(box_points(5.6, -0.92, 6.4, -0.12), box_points(7.6, 0.12, 8.4, 0.92)));
  return stack(pts, aisle_walls(520));
}
}  // namespace

TEST(AdaptiveCorrection, TheLatticeCandidateWeavesThroughATightSlalom) {
  Straight s{RowMatrixX2d(40, 2), VectorXd::Zero(40)};
  for (Eigen::Index i = 0; i < 40; ++i) s.P.row(i) << -0.75 + 10.0 * static_cast<double>(i) / 39, 0.0;
  const RowMatrixX2d pts = tight_slalom();
  OptimizerSettings on = adaptive_settings(), off = adaptive_settings();
  on.adaptive.heading_exploration = off.adaptive.heading_exploration = false;  // the lattice's own effect
  off.adaptive.lattice = false;
  const OptimizerResult r_off = SpringPathOptimizer(kObject, off).optimize(s.P, s.theta, pts);
  const OptimizerResult r_on = SpringPathOptimizer(kObject, on).optimize(s.P, s.theta, pts);
  EXPECT_EQ(r_off.certified_attempt, -1);  // the springs alone, at any strength, do not weave
  ASSERT_GE(r_on.certified_attempt, 0);
  EXPECT_EQ(r_on.attempts[static_cast<std::size_t>(r_on.certified_attempt)].kind.rfind("lattice", 0), 0u);
  EXPECT_TRUE(certified_on(r_on, pts));
  // The ends stay where they were; the weave turns the object (headings beyond ±0.2 rad).
  EXPECT_LT((r_on.P.row(0) - s.P.row(0)).norm(), 1e-12);
  EXPECT_LT((r_on.P.row(39) - s.P.row(39)).norm(), 1e-12);
  EXPECT_GT(r_on.theta.cwiseAbs().maxCoeff(), 0.2);
  // Deterministic: the same input gives the same path, bit for bit.
  const OptimizerResult again = SpringPathOptimizer(kObject, on).optimize(s.P, s.theta, pts);
  EXPECT_EQ(again.P, r_on.P);
  EXPECT_EQ(again.theta, r_on.theta);
}

TEST(AdaptiveCorrection, ValidatesTheLatticeSettingsByName) {
  OptimizerSettings s = adaptive_settings();
  s.adaptive.lattice_step = 0.0;
  EXPECT_INVALID(validate(s), "adaptive.lattice_step");
  s = adaptive_settings();
  s.adaptive.lattice_turn = 2.0;
  EXPECT_INVALID(validate(s), "adaptive.lattice_turn");
  s = adaptive_settings();
  s.adaptive.lattice_offset = 6.0;  // 241 offsets: 201 at most
  EXPECT_INVALID(validate(s), "offsets");
  s = adaptive_settings();
  s.adaptive.lattice_offset = 2.0;  // 81 offsets × 61 headings > 4000 states
  s.adaptive.lattice_turn_step = 0.02;
  EXPECT_INVALID(validate(s), "states");
}

TEST(AdaptiveCorrection, ValidatesItsSettingsByName) {
  OptimizerSettings s = adaptive_settings();
  s.adaptive.proximity_power = 9.0;
  EXPECT_INVALID(validate(s), "adaptive.proximity_power");
  s = adaptive_settings();
  s.adaptive.B_max = 0.01;
  EXPECT_INVALID(validate(s), "adaptive.B_max");
  s = adaptive_settings();
  s.adaptive.max_attempts = 0;
  EXPECT_INVALID(SpringPathOptimizer(kObject, s), "adaptive.max_attempts");
}
