// extreme, careless and concurrent inputs end in a clear exception or a
// correct result, never a crash, a hang, a NaN reported as a result or a false
// "collision-free". One table of bad inputs (each must throw the named exception with
// the named text), then the cases that need more than one call. Twin of
// tests/test_bad_input.py.
#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>

#include "hyperspring/batch.hpp"
#include "hyperspring/cancellation.hpp"
#include "hyperspring/geometry/collision_certificate.hpp"
#include "hyperspring/geometry/path_utils.hpp"
#include "sim/sim_test_scenes.hpp"

using namespace hyperspring;

namespace {

struct BadInput {
  const char* name;
  std::function<void()> call;
  const char* message;  ///< a substring of what()
};

SpringPathOptimizer optimizer_with(OptimizerSettings s, double L = 2.0) {
  return SpringPathOptimizer(HyperellipticPotential(L, 0.4, 0.75 * L), s);
}

/// A straight 30-point path along x past a row of obstacle points.
struct StraightPath {
  RowMatrixX2d P = RowMatrixX2d(30, 2);
  VectorXd theta = VectorXd::Zero(30);
  RowMatrixX2d obstacles = RowMatrixX2d(20, 2);
  explicit StraightPath(double scale = 1.0) {
    for (int i = 0; i < 30; ++i) P.row(i) << scale * 0.1 * i, 0.0;
    for (int j = 0; j < 20; ++j) obstacles.row(j) << scale * (0.5 + 0.1 * j), scale * 0.5;
  }
};

Scene scene_with(const std::function<void(Scene&)>& edit) {
  Scene s = hyperspring::testing::open_scene();
  edit(s);
  return s;
}

const std::vector<BadInput>& bad_inputs() {
  static const std::vector<BadInput> table = {
      {"object mass 1e39 (Box2D float overflow)", [] { scene_with([](Scene& s) { s.object.mass = 1e39; }).validate(); },
       "object.mass must be in [1e-6, 1e12] kg"},
      {"robot mass 1e-40", [] { scene_with([](Scene& s) { s.robot.mass = 1e-40; }).validate(); },
       "robots.mass must be in [1e-6, 1e12] kg"},
      {"velocity_iterations 2^31-1", [] { scene_with([](Scene& s) { s.simulation.velocity_iterations = 2147483647; }).validate(); },
       "velocity_iterations must be in [1, 1000]"},
      {"position_iterations 5000", [] { scene_with([](Scene& s) { s.simulation.position_iterations = 5000; }).validate(); },
       "position_iterations must be in [1, 1000]"},
      {"optimizer iterations 2^31-1", [] { OptimizerSettings s; s.iterations = 2147483647; validate(s); },
       "iterations must be in [1, 100000]"},
      {"batch threads above the cap",
       [] { optimize_batch(optimizer_with({}), std::vector<OptimizationProblem>(2), kMaxBatchThreads + 1); },
       "threads must be <= 256"},
      {"L = 1e-320 (denormal: NaN distances)", [] { HyperellipticPotential(1e-320, 0.4, 1e-321); },
       "length must be in [1e-100, 1e100] m"},
      {"s1, s2 and a conflicting robot_distance",
       [] {
         PotentialParams p;
         p.s1 = -0.5;
         p.s2 = 0.5;
         p.robot_distance = 1.5;
         HyperellipticPotential{p};
       },
       "robot_distance = 1.5 conflicts with s2 - s1 = 1"},
      {"k = 1e-200: NaN result never reported",
       [] {
         OptimizerSettings s;
         s.k = 1e-200;
         const StraightPath p;
         optimizer_with(s).optimize(p.P, p.theta, p.obstacles);
       },
       "optimize: the result is not finite"},
      {"a path 1e160 m long", [] {
         const StraightPath p(1e160);
         optimizer_with({}).optimize(p.P, p.theta, p.obstacles);
       },
       "optimize: the result is not finite"},
  };
  return table;
}

}  // namespace

TEST(BadInput, EachThrowsInvalidArgumentNamingTheProblem) {
  for (const BadInput& b : bad_inputs()) {
    SCOPED_TRACE(b.name);
    try {
      b.call();
      ADD_FAILURE() << b.name << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos) << e.what();
    }
  }
}

// ---- item 1: Box2D never sees values it asserts on; the world is re-centred --------------

TEST(BadInput, TinyLaserRangeRunsWithoutBox2dAssertion) {
  Scene s = hyperspring::testing::open_scene();
  s.laser.range_min = 0.0;
  s.laser.range_max = 1e-10;
  Simulator sim(s);
  for (int i = 0; i < 5; ++i) sim.step();
  EXPECT_EQ(sim.state().time > 0.0, true);
}

TEST(BadInput, HugeStartHeadingIsNormalisedForThePhysics) {
  Scene s = hyperspring::testing::open_scene();
  s.start.z() = 1e39;
  s.goal.z() = 1e39;
  s.simulation.timeout = 0.5;
  Simulator sim(s);
  const SimulationResult r = sim.run();
  EXPECT_TRUE(std::isfinite(r.object_true.row(r.object_true.rows() - 1).x()));
}

TEST(BadInput, UtmSizedCoordinatesRunLikeTheOriginalScene) {
  const SimulationResult base = simulate(hyperspring::testing::open_scene());
  ASSERT_TRUE(base.reached_goal);
  for (double shift : {1e5, 5e6}) {
    SCOPED_TRACE(shift);
    Scene s = hyperspring::testing::open_scene();
    s.workspace.lower += Vector2d(shift, shift);
    s.workspace.upper += Vector2d(shift, shift);
    s.start.head<2>() += Vector2d(shift, shift);
    s.goal.head<2>() += Vector2d(shift, shift);
    const SimulationResult r = simulate(s);
    EXPECT_TRUE(r.reached_goal);
    EXPECT_FALSE(r.timed_out);
    EXPECT_NEAR(r.time, base.time, 0.2 * base.time);
  }
}

TEST(BadInput, ObstacleFarFromTheStartIsAClearError) {
  Scene s = hyperspring::testing::open_scene();
  s.workspace.upper = Vector2d(3e4, 3.0);
  s.obstacles.boxes.push_back({Vector2d(2.5e4, 0.0), 1.0, 1.0, 0.0});
  try {
    Simulator sim(s);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("outside the physics world"), std::string::npos) << e.what();
  }
}

// ---- item 3: one Simulator from two threads -------------------------------------------------

TEST(BadInput, SimulatorUsedFromASecondThreadThrows) {
  Simulator sim(hyperspring::testing::open_scene());
  std::atomic<int> refused{0};
  bool tried = false;
  sim.run([&](const SimulationState&) {
    if (tried) return;
    tried = true;
    std::thread other([&] {
      try {
        sim.step();
      } catch (const std::runtime_error& e) {
        if (std::string(e.what()).find("in use by another thread") != std::string::npos) ++refused;
      }
    });
    other.join();
  });
  EXPECT_EQ(refused.load(), 1);
  EXPECT_TRUE(sim.finished());
}

// ---- item 4: cancellation ---------------------------------------------------------------------

TEST(BadInput, LongCallsStopWhenTheCancellationCheckSaysSo) {
  // A check that asks to stop at once: every long call must consult it and end with
  // Cancelled (a fresh scope runs the check at the first poll; then at most every 20 ms).
  std::atomic<int> calls{0};  // the batches call the check from every worker
  const auto expect_cancelled = [&](const char* what, const std::function<void()>& call) {
    calls = 0;
    const CancellationScope scope([&] { return ++calls >= 1; });
    EXPECT_THROW(call(), Cancelled) << what;
    EXPECT_GE(calls.load(), 1) << what;
  };
  OptimizerSettings s;
  s.iterations = kMaxOptimizerIterations;
  s.tolerance = 0.0;
  const StraightPath p;
  const SpringPathOptimizer opt = optimizer_with(s);
  expect_cancelled("optimize", [&] { opt.optimize(p.P, p.theta, p.obstacles); });
  const std::vector<OptimizationProblem> problems(6, OptimizationProblem{p.P, p.theta, p.obstacles, {}, {}});
  expect_cancelled("optimize_batch", [&] { optimize_batch(opt, problems, 3); });
  expect_cancelled("simulate", [] { simulate(hyperspring::testing::open_scene()); });
  const std::vector<Scene> scenes(3, hyperspring::testing::open_scene());
  expect_cancelled("run_batch", [&] { run_batch(scenes, 2); });
  PoseMatrix poses(2, 3);
  poses << 0.0, 0.0, 0.0, 1e4, 0.0, 0.0;  // 5e6 checks
  Obstacles obstacles;
  obstacles.points = RowMatrixX2d(1, 2);
  obstacles.points << 0.0, 5.0;
  expect_cancelled("certify_path", [&] { certify_path(poses, 2.0, 0.4, obstacles); });
}

TEST(BadInput, WithoutACancellationScopeNothingIsChecked) {
  const StraightPath p;
  const OptimizerResult a = optimizer_with({}).optimize(p.P, p.theta, p.obstacles);
  OptimizerResult b;
  {
    const CancellationScope scope([] { return false; });
    b = optimizer_with({}).optimize(p.P, p.theta, p.obstacles);
  }
  EXPECT_TRUE((a.P.array() == b.P.array()).all());
  EXPECT_TRUE((a.theta.array() == b.theta.array()).all());
}

// ---- item 6: the certificate's collision_free is a proof -------------------------------------

TEST(BadInput, CertificateCatchesAPenetrationBetweenCheckedPoses) {
  // An in-place rotation of 0.1 rad: the corner (1, 0.2) sweeps past a point just inside
  // its arc, exactly between two checked poses (51 checks at the default 2 mm).
  const double L = 2.0, H = 0.4, R = std::hypot(1.0, 0.2), phi0 = std::atan2(0.2, 1.0);
  const double theta_mid = 0.1 * 25.5 / 51.0, r = R - 1e-4;
  Obstacles obstacles;
  obstacles.points = RowMatrixX2d(1, 2);
  obstacles.points << r * std::cos(phi0 + theta_mid), r * std::sin(phi0 + theta_mid);
  PoseMatrix poses(2, 3);
  poses << 0.0, 0.0, 0.0, 0.0, 0.0, 0.1;
  const CertificateResult c = certify_path(poses, L, H, obstacles);
  EXPECT_FALSE(c.collision_free);
  EXPECT_LE(c.min_clearance, 0.0);  // the proof pass found the real penetration
  EXPECT_TRUE(c.sampled_collision_free);  // the old verdict: every regularly sampled pose is apart
  EXPECT_NEAR(c.worst_pose.z(), theta_mid, 1e-3);
}

TEST(BadInput, CertificateProvesAMotionCloserThanTheSamplingBound) {
  // A straight translation 0.5 mm below a point: every sample is 0.5 mm clear, but the
  // sampling bound (0.5 − 1 mm) is negative; bisection proves it.
  Obstacles obstacles;
  obstacles.points = RowMatrixX2d(1, 2);
  obstacles.points << 0.5, 0.2005;
  PoseMatrix poses(2, 3);
  poses << 0.0, 0.0, 0.0, 1.0, 0.0, 0.0;
  const CertificateResult c = certify_path(poses, 2.0, 0.4, obstacles);
  EXPECT_TRUE(c.sampled_collision_free);
  EXPECT_TRUE(c.collision_free);
  EXPECT_GT(c.clearance_lower_bound, 0.0);
  EXPECT_LE(c.clearance_lower_bound, c.min_clearance);
  EXPECT_NEAR(c.min_clearance, 0.0005, 1e-9);
}

TEST(BadInput, CertificateWithoutEnoughChecksIsNotAProof) {
  Obstacles obstacles;
  obstacles.points = RowMatrixX2d(1, 2);
  obstacles.points << 0.5, 0.2005;
  PoseMatrix poses(2, 3);
  poses << 0.0, 0.0, 0.0, 1.0, 0.0, 0.0;
  CertificateSettings s;
  s.max_checks = 502;  // the first pass needs 501; one more is not enough to prove
  const CertificateResult c = certify_path(poses, 2.0, 0.4, obstacles, s);
  EXPECT_TRUE(c.sampled_collision_free);
  EXPECT_FALSE(c.collision_free);
}

// ---- item 9: memory bounds ---------------------------------------------------------------------

TEST(BadInput, FineObstacleGridBeyondTheRectangleCapIsAClearError) {
  Scene s = hyperspring::testing::open_scene();
  OccupancyGrid g;
  g.resolution = 0.003;
  g.origin = Vector2d(4.0, 1.0);
  g.rows = 300;
  g.cols = 300;
  g.cells.assign(300 * 300, OccupancyGrid::kFree);
  for (int r = 0; r < 300; ++r)
    for (int c = 0; c < 300; ++c)
      if ((r + c) % 2 == 0) g.set(r, c, OccupancyGrid::kOccupied);  // a checkerboard: nothing merges
  s.obstacles.grids.push_back(g);
  try {
    s.validate();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("more than 20000 rectangles"), std::string::npos) << e.what();
  }
}

// ---- item 7: continuous headings on output -----------------------------------------------------

TEST(BadInput, OptimiserOutputHeadingsAreContinuousAndAcceptedAsInput) {
  // tests/test_bad_input.py's random problem, seed 315 (L = 2.5710 m, C = 0.3346 m, 50 iterations).
  const double L = 2.570975222922214, H = 0.7103136263932789, C = 0.3345541524885674;
  const std::vector<double> p = {0.8326610397640191, -1.656715273933051, 0.7274137248590478,
      -1.6416368579897112, 0.4667384815114139, -1.6646775516060328, 0.24140326375527854, -1.7841414599281724,
      0.1546599500728092, -1.868381169747532, 0.033331335695066536, -2.1412452975546374, -0.06344632229352204,
      -2.3887749047355893, -0.0899610090274871, -2.675633219932667, -0.10836812057190928, -2.778392839978228,
      -0.12374558316201578, -3.056487567048205, -0.10246858653427217, -3.119689524354162,
      -0.10918804262434145, -3.3868313642896433, -0.058657051323183516, -3.649127884070607,
      -0.06707217687546903, -3.7517881961599753, -0.13121513803533413, -3.955519663733431,
      -0.1344657133794843, -4.24159689648884, -0.0788247405973134, -4.388375358611728, -0.04087528321860611,
      -4.437531972978463, 0.08761783636183437, -4.640244578158414, 0.09989220252503786, -4.696250635188238,
      0.2206152307933184, -4.892602706087663, 0.2660204220017956, -4.958884029659867, 0.3070971286897898,
      -5.011536487608399, 0.4940957030716867, -5.1694374840399};
  const std::vector<double> th = {3.2348768975934017, 2.833670194227115, 3.075648513490839,
      3.8283406988043276, 4.063632951970559, 4.492660351485864, 4.410428717227264, 4.875911384574783,
      4.314576537617126, 4.9284328696118855, 5.33256138010131, 4.924870156794243, 4.961435687826224,
      4.66992692968259, 4.1845332241523145, 4.984149630246634, 5.091820874487654, 5.340112884593132,
      5.254626310160026, 4.9686199124194825, 5.500200814233392, 5.562045485746589, 5.194553796572939,
      5.763033428888649};
  const std::vector<double> ob = {-0.9331029404476007, -5.1951424643748245, -0.671981020040968,
      -3.203509203368851, -0.4227105461729589, -3.48476933389629, 0.3969526928343678, -3.8093207666570112,
      0.3492031577173501, -2.288585088273414, 0.7219029690720593, -2.0963492294536534, 0.6740593403339279,
      -1.7294212751775464, -0.7512563727959212, -1.664161675765392, 1.1517638593829955, -2.330505082373067,
      -0.3001578679228636, -4.583376864972867, -0.01166663159033593, -1.711136514414435, -0.4700934019743918,
      -4.135686266652409, -1.102863055987471, -1.7664028460293437, 0.3226823181711593, -4.872889589196246,
      0.15935161215209936, -1.5342274145580994, 0.8524372221414799, -2.082246117361826, -0.8065531094188811,
      -1.7956496974726093, 1.08306412798812, -6.317616344457222, -0.5322383600030738, -1.6512412045938503};
  const Eigen::Index n = static_cast<Eigen::Index>(th.size());
  const RowMatrixX2d P = Eigen::Map<const RowMatrixX2d>(p.data(), n, 2);
  const VectorXd theta = Eigen::Map<const VectorXd>(th.data(), n);
  const RowMatrixX2d obstacles = Eigen::Map<const RowMatrixX2d>(ob.data(), static_cast<Eigen::Index>(ob.size() / 2), 2);
  OptimizerSettings s;
  s.iterations = 50;
  const SpringPathOptimizer opt(HyperellipticPotential(L, H, C), s);
  const OptimizerResult r = opt.optimize(P, theta, obstacles);
  double largest = 0.0;
  for (Eigen::Index i = 0; i + 1 < n; ++i) largest = std::max(largest, std::abs(r.theta[i + 1] - r.theta[i]));
  EXPECT_LE(largest, kPi);  // was a jump of -3.30 rad at index 17
  EXPECT_EQ(r.theta[0], theta[0]);
  EXPECT_NEAR(std::remainder(r.theta[n - 1] - theta[n - 1], kTwoPi), 0.0, 1e-12);  // the goal pose, up to whole turns
  for (Eigen::Index i = 0; i < n; ++i)  // Q and the object poses agree with the unwrapped headings
    EXPECT_NEAR((r.Q.row(i) - r.P.row(i) - C * Eigen::RowVector2d(std::cos(r.theta[i]), std::sin(r.theta[i]))).norm(), 0.0, 1e-9);
  EXPECT_NO_THROW(opt.optimize(r.P, r.theta, obstacles));  // the optimiser accepts its own output
}
