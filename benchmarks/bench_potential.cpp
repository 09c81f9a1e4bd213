// Benchmarks of the hyperelliptic potential's per-point kernel (Eqs. 1–5):
// push_local and net_repulsion over the ≈ 2000 points of two 1000-beam scans of
// the doorway scene, with the object at the pose the scans were taken from.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "bench_scene.hpp"
#include "method/integer_root.hpp"
#include "method/potential_kernel.hpp"

using namespace hyperspring;

namespace {

const bench::DoorwayProblem& problem() {
  static const bench::DoorwayProblem d = bench::doorway_problem();
  return d;
}

/// The obstacle points in the object's local frame at `pose`.
RowMatrixX2d local_points(const Pose2& pose) {
  const auto& d = problem();
  const Matrix2d R = rotation(pose.z());
  RowMatrixX2d out(d.obstacles.rows(), 2);
  for (Eigen::Index i = 0; i < d.obstacles.rows(); ++i)
    out.row(i) = (R.transpose() * (d.obstacles.row(i).transpose() - pose.head<2>())).transpose();
  return out;
}

// The preplanned pose in front of the door (centre (2.5, 2.5), heading π/4): it
// collides with the door's lower post, many points lie within the cut-off.
const Pose2 kAtDoor(2.5, 2.5, kPi / 4);

void BM_PushLocal(benchmark::State& state) {
  const auto& pot = problem().potential;
  const RowMatrixX2d pts = local_points(kAtDoor);
  int near = 0;
  for (Eigen::Index i = 0; i < pts.rows(); ++i) {
    Vector2d f;
    double d;
    near += detail::kernel_of(pot).push_local(pts.row(i).transpose(), &f, &d);
  }
  for (auto _ : state) {
    Vector2d sum = Vector2d::Zero();
    for (Eigen::Index i = 0; i < pts.rows(); ++i) {
      Vector2d f;
      double d;
      if (detail::kernel_of(pot).push_local(pts.row(i).transpose(), &f, &d)) sum += f;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * pts.rows());
  state.counters["points"] = double(pts.rows());
  state.counters["within_bound"] = near;
}
BENCHMARK(BM_PushLocal);

// Only the points that pass the cheap bound: the cost of the full kernel (d, magnitude, unit gradient).
void BM_PushLocalNear(benchmark::State& state) {
  const auto& pot = problem().potential;
  const RowMatrixX2d all = local_points(kAtDoor);
  std::vector<Vector2d> pts;
  for (Eigen::Index i = 0; i < all.rows(); ++i) {
    Vector2d f;
    double d;
    if (detail::kernel_of(pot).push_local(all.row(i).transpose(), &f, &d)) pts.push_back(all.row(i).transpose());
  }
  for (auto _ : state) {
    Vector2d sum = Vector2d::Zero();
    for (const Vector2d& p : pts) {
      // Every point here passes the bound, so push_local writes f; zeroed anyway
      // (GCC cannot see that, and reading an unwritten f would be a real bug).
      Vector2d f = Vector2d::Zero();
      double d;
      detail::kernel_of(pot).push_local(p, &f, &d);
      sum += f;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(pts.size()));
  state.counters["points"] = double(pts.size());
}
BENCHMARK(BM_PushLocalNear);

void BM_NetRepulsion(benchmark::State& state) {
  const auto& d = problem();
  for (auto _ : state) benchmark::DoNotOptimize(d.potential.net_repulsion(d.obstacles, kAtDoor));
  state.SetItemsProcessed(state.iterations() * d.obstacles.rows());
  state.counters["points"] = double(d.obstacles.rows());
  state.counters["active"] = d.potential.net_repulsion(d.obstacles, kAtDoor).active;
}
BENCHMARK(BM_NetRepulsion);

// The band root F^(1/2n), n = 10, over F in the band [2^20, 2.25^20]:
// detail::IntegerRoot against std::pow(F, 1/20), 1024 roots per iteration.
std::vector<double> band_values() {
  std::vector<double> F(1024);
  for (std::size_t i = 0; i < F.size(); ++i) F[i] = std::ldexp(1.0, 20) * (1.0 + 9.0 * double(i) / double(F.size()));
  return F;
}

void BM_BandRootIntegerRoot(benchmark::State& state) {
  const std::vector<double> F = band_values();
  const detail::IntegerRoot root(20);
  for (auto _ : state) {
    double sum = 0.0;
    for (double f : F) sum += root(f);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(F.size()));
}
BENCHMARK(BM_BandRootIntegerRoot);

void BM_BandRootStdPow(benchmark::State& state) {
  const std::vector<double> F = band_values();
  const double inv = 1.0 / 20.0;
  for (auto _ : state) {
    double sum = 0.0;
    for (double f : F) sum += std::pow(f, inv);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(F.size()));
}
BENCHMARK(BM_BandRootStdPow);

}  // namespace

BENCHMARK_MAIN();
