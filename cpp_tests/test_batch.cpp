// optimize_batch / run_batch: results bit-identical to the serial calls for any
// thread count, errors name the problem, bad thread counts are rejected.
#include <gtest/gtest.h>

#include <random>

#include "hyperspring/batch.hpp"
#include "test_utils.hpp"

using namespace hyperspring;

namespace {

std::vector<OptimizationProblem> random_problems(int count) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<OptimizationProblem> out;
  for (int c = 0; c < count; ++c) {
    const int n = 5 + c % 20;
    OptimizationProblem p;
    p.P.resize(n, 2);
    p.theta.resize(n);
    double heading = u(rng) * kPi;
    Vector2d x(u(rng) * 5, u(rng) * 5);
    for (int i = 0; i < n; ++i) {
      p.P.row(i) = x.transpose();
      p.theta[i] = heading + 0.3 * u(rng);
      heading += 0.4 * u(rng);
      x += (0.1 + 0.4 * std::abs(u(rng))) * Vector2d(std::cos(heading), std::sin(heading));
    }
    p.obstacles.resize(40 * (c % 5), 2);
    for (Eigen::Index j = 0; j < p.obstacles.rows(); ++j)
      p.obstacles.row(j) = p.P.row(j % n) + 1.5 * Eigen::RowVector2d(u(rng), u(rng));
    out.push_back(std::move(p));
  }
  return out;
}

void expect_bit_equal(const OptimizerResult& a, const OptimizerResult& b) {
  EXPECT_TRUE((a.P.array() == b.P.array()).all());
  EXPECT_TRUE((a.theta.array() == b.theta.array()).all());
  EXPECT_TRUE((a.repulsion.array() == b.repulsion.array()).all());
  EXPECT_TRUE((a.min_distance.array() == b.min_distance.array()).all());
  EXPECT_EQ(a.spring_energy, b.spring_energy);
  EXPECT_EQ(a.updates, b.updates);
}

}  // namespace

TEST(OptimizeBatch, IdenticalToSerialForAnyThreadCount) {
  const SpringPathOptimizer opt(HyperellipticPotential(2.0, 0.4, 1.5));
  const auto problems = random_problems(37);
  std::vector<OptimizerResult> serial;
  for (const auto& p : problems) serial.push_back(opt.optimize(p.P, p.theta, p.obstacles));
  for (int threads : {0, 1, 2, 3, 8, 100}) {
    const auto batch = optimize_batch(opt, problems, threads);
    ASSERT_EQ(batch.size(), problems.size());
    for (std::size_t i = 0; i < problems.size(); ++i) expect_bit_equal(batch[i], serial[i]);
  }
  EXPECT_TRUE(optimize_batch(opt, {}, 2).empty());
}

TEST(OptimizeBatch, ErrorsNameTheProblemAndThreadsAreChecked) {
  const SpringPathOptimizer opt(HyperellipticPotential(2.0, 0.4, 1.5));
  auto problems = random_problems(6);
  problems[4].theta.resize(2);
  problems[2].P(1, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_INVALID(optimize_batch(opt, problems, 3), "problems[2]: P must be finite");
  EXPECT_INVALID(optimize_batch(opt, problems, -1), "threads must be >= 0");
  EXPECT_EQ(batch_threads(0, 1), 1);
  EXPECT_EQ(batch_threads(5, 3), 3);
}
