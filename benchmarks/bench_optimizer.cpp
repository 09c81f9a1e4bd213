// Benchmarks of one SpringPathOptimizer::optimize in the paper's configuration
// (30 pathway points, 30 sweeps, n = 10, B = 0.020 m, d_max = 1, d_min = 1.25,
// k = 3) on the doorway scene's two 1000-beam scans, and its scaling with the
// number of obstacle points (most far from the path) and of pathway points.
#include <benchmark/benchmark.h>

#include <map>

#include "bench_scene.hpp"
#include "geometry/point_grid.hpp"

using namespace hyperspring;

namespace {

const bench::DoorwayProblem& problem() {
  static const bench::DoorwayProblem d = bench::doorway_problem();
  return d;
}

void report(benchmark::State& state, const OptimizerResult& r, Eigen::Index points) {
  state.counters["obstacles"] = double(points);
  state.counters["sweeps"] = r.sweeps;
  state.counters["updates"] = r.updates;
  state.counters["active"] = r.active_points;
}

// One optimisation of the doorway problem with the given settings.
void optimize_doorway(benchmark::State& state, const OptimizerSettings& settings) {
  const auto& d = problem();
  const SpringPathOptimizer opt(d.potential, settings);
  OptimizerResult r;
  for (auto _ : state) {
    r = opt.optimize(d.P, d.theta, d.obstacles);
    benchmark::DoNotOptimize(r.P.data());
  }
  report(state, r, d.obstacles.rows());
}

void BM_OptimizeDoorway(benchmark::State& state) { optimize_doorway(state, OptimizerSettings()); }
BENCHMARK(BM_OptimizeDoorway)->Unit(benchmark::kMicrosecond);

// The same with the iteration order point-major and with the baseline model.
void BM_OptimizeDoorwayPointMajor(benchmark::State& state) {
  OptimizerSettings s;
  s.order = IterationOrder::point_major;
  optimize_doorway(state, s);
}
BENCHMARK(BM_OptimizeDoorwayPointMajor)->Unit(benchmark::kMicrosecond);

void BM_OptimizeDoorwayBaseline(benchmark::State& state) {
  OptimizerSettings s;
  s.model = ObstacleModel::compression_spring;
  optimize_doorway(state, s);
}
BENCHMARK(BM_OptimizeDoorwayBaseline)->Unit(benchmark::kMicrosecond);

// ---- scaling ------------------------------------------------------------------

/// The doorway scans plus `extra` points in a 200 × 200 m square, ≥ 5 m from the path.
const RowMatrixX2d& with_far_points(Eigen::Index extra) {
  static std::map<Eigen::Index, RowMatrixX2d> cache;
  auto it = cache.find(extra);
  if (it != cache.end()) return it->second;
  const auto& d = problem();
  const RowMatrixX2d far = bench::far_points(extra, 200.0, 5.0, 42);
  RowMatrixX2d all(d.obstacles.rows() + extra, 2);
  all << d.obstacles, far;
  return cache.emplace(extra, std::move(all)).first->second;
}

void BM_ScalingFarPoints(benchmark::State& state) {
  const auto& d = problem();
  const RowMatrixX2d& obs = with_far_points(state.range(0));
  const SpringPathOptimizer opt(d.potential);
  OptimizerResult r;
  for (auto _ : state) benchmark::DoNotOptimize((r = opt.optimize(d.P, d.theta, obs)).P.data());
  report(state, r, obs.rows());
  state.counters["far"] = double(state.range(0));
}
BENCHMARK(BM_ScalingFarPoints)
    ->Arg(0)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)
    ->Unit(benchmark::kMicrosecond);

// Near points: the doorway scanned with more or fewer beams (every point is near the path).
void BM_ScalingNearPoints(benchmark::State& state) {
  const bench::DoorwayProblem d = bench::doorway_problem(30, static_cast<int>(state.range(0)));
  const SpringPathOptimizer opt(d.potential);
  OptimizerResult r;
  for (auto _ : state) benchmark::DoNotOptimize((r = opt.optimize(d.P, d.theta, d.obstacles)).P.data());
  report(state, r, d.obstacles.rows());
}
BENCHMARK(BM_ScalingNearPoints)->Arg(50)->Arg(100)->Arg(300)->Arg(1000)->Arg(3000)->Arg(10000)
    ->Unit(benchmark::kMicrosecond);

void BM_ScalingPathPoints(benchmark::State& state) {
  const int N = static_cast<int>(state.range(0));
  const bench::DoorwayProblem d = bench::doorway_problem(N);
  const SpringPathOptimizer opt(d.potential);
  OptimizerResult r;
  for (auto _ : state) benchmark::DoNotOptimize((r = opt.optimize(d.P, d.theta, d.obstacles)).P.data());
  report(state, r, d.obstacles.rows());
  state.counters["N"] = N;
}
BENCHMARK(BM_ScalingPathPoints)->Arg(10)->Arg(30)->Arg(100)->Arg(300)->Arg(1000)->Unit(benchmark::kMicrosecond);

// The spatial index alone: PointGrid over the doorway scans plus far points.
void BM_PointGridBuild(benchmark::State& state) {
  const RowMatrixX2d& obs = with_far_points(state.range(0));
  const double cell = (1.0 + 1.25) * 0.2 * std::pow(2.0, 1.0 / 20.0);
  for (auto _ : state) {
    PointGrid g(obs, cell);
    benchmark::DoNotOptimize(g.size());
  }
  state.counters["obstacles"] = double(obs.rows());
}
BENCHMARK(BM_PointGridBuild)->Arg(0)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
