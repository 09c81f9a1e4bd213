// Prints one line per case: a 64-bit FNV-1a hash over the bytes of every output
// of SpringPathOptimizer::optimize (P, Q, θ, poses, repulsion, min_distance and
// the scalar diagnostics), then a hash over all cases. Run it before and after a
// change to the core: equal hashes mean bit-identical results. With a file
// argument it also writes every case's P and θ (%.17g), so that two builds can
// be compared numerically (benchmarks/compare_fingerprints.py).
// Deliberately NOT read from scenarios/doorway.yaml (the one doorway everything else
// uses): bench_scene.hpp, result_fingerprint.cpp and optimize_timer.cpp must compile
// against pre-refactor revisions (no hyperspring::io there) for A/B timing with
// benchmarks/ab_compare.sh, so their scene is spelled out here.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>

#include "bench_scene.hpp"

using namespace hyperspring;

namespace {

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  }
  template <class M>
  void mat(const M& m) {
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      for (Eigen::Index j = 0; j < m.cols(); ++j) {
        const double v = m(i, j);
        bytes(&v, sizeof v);
      }
  }
  void num(double v) { bytes(&v, sizeof v); }
};

std::uint64_t fingerprint(const OptimizerResult& r) {
  Fnv f;
  f.mat(r.P), f.mat(r.Q), f.mat(r.theta), f.mat(r.object_poses), f.mat(r.repulsion), f.mat(r.min_distance);
  f.num(r.updates), f.num(r.sweeps), f.num(r.spring_energy), f.num(r.max_move_last_sweep), f.num(r.converged);
  f.num(r.active_points), f.num(r.smallest_distance);
  return f.h;
}

}  // namespace

int main(int argc, char** argv) {
  std::FILE* dump = argc > 1 ? std::fopen(argv[1], "w") : nullptr;
  Fnv all;
  int cases = 0;
  auto run = [&](const char* name, const HyperellipticPotential& pot, const OptimizerSettings& s, const RowMatrixX2d& P,
                 const VectorXd& th, const RowMatrixX2d& obs) {
    const OptimizerResult r = SpringPathOptimizer(pot, s).optimize(P, th, obs);
    const std::uint64_t h = fingerprint(r);
    all.num(static_cast<double>(h));
    all.bytes(&h, sizeof h);
    ++cases;
    if (dump) {
      std::fprintf(dump, "%s", name);
      for (Eigen::Index i = 0; i < r.P.rows(); ++i) std::fprintf(dump, " %.17g %.17g %.17g", r.P(i, 0), r.P(i, 1), r.theta[i]);
      std::fprintf(dump, "\n");
    }
    std::printf("%-40s %016llx  E=%.17g dmin=%.17g\n", name, static_cast<unsigned long long>(h), r.spring_energy,
                r.smallest_distance);
  };
  const bench::DoorwayProblem d = bench::doorway_problem();
  OptimizerSettings s;
  run("doorway", d.potential, s, d.P, d.theta, d.obstacles);
  OptimizerSettings pm = s;
  pm.order = IterationOrder::point_major;
  run("doorway point_major", d.potential, pm, d.P, d.theta, d.obstacles);
  OptimizerSettings bl = s;
  bl.model = ObstacleModel::compression_spring;
  run("doorway baseline", d.potential, bl, d.P, d.theta, d.obstacles);
  OptimizerSettings none = s;
  none.model = ObstacleModel::none;
  run("doorway none", d.potential, none, d.P, d.theta, d.obstacles);
  for (double n : {1.0, 2.5, 5.0, 10.0, 50.0}) {
    for (Normalization norm : {Normalization::active, Normalization::all_points, Normalization::sum}) {
      PotentialParams p = d.potential.params();
      p.n = n;
      p.normalization = norm;
      char name[64];
      std::snprintf(name, sizeof name, "doorway n=%g norm=%d", n, static_cast<int>(norm));
      run(name, HyperellipticPotential(p), s, d.P, d.theta, d.obstacles);
    }
  }
  // Far points (a warehouse map): the doorway scans plus points ≥ 5 m from the path.
  for (Eigen::Index extra : {1000, 100000}) {
    const RowMatrixX2d far = bench::far_points(extra, 200.0, 5.0, 42);
    RowMatrixX2d all(d.obstacles.rows() + extra, 2);
    all << d.obstacles, far;
    char name[64];
    std::snprintf(name, sizeof name, "doorway + %ld far points", static_cast<long>(extra));
    run(name, d.potential, s, d.P, d.theta, all);
    std::snprintf(name, sizeof name, "doorway + %ld far points, baseline", static_cast<long>(extra));
    run(name, d.potential, bl, d.P, d.theta, all);
  }
  // Random paths and clouds around them (as the property tests draw them).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int c = 0; c < 30; ++c) {
    const int n = 3 + c % 37;
    RowMatrixX2d P(n, 2);
    VectorXd th(n);
    double heading = u(rng) * kPi;
    Vector2d x(u(rng) * 5, u(rng) * 5);
    for (int i = 0; i < n; ++i) {
      P.row(i) = x.transpose();
      th[i] = heading + 0.3 * u(rng);
      heading += 0.4 * u(rng);
      x += (0.1 + 0.4 * std::abs(u(rng))) * Vector2d(std::cos(heading), std::sin(heading));
    }
    const int m = 50 * (c % 7);
    RowMatrixX2d obs(m, 2);
    for (int j = 0; j < m; ++j) obs.row(j) = P.row(j % n) + 1.5 * Eigen::RowVector2d(u(rng), u(rng));
    PotentialParams p;
    p.length = 1.0 + std::abs(u(rng));
    p.width = 0.2 + 0.3 * std::abs(u(rng));
    p.robot_distance = 0.8 * p.length;
    p.n = (c % 4 == 0) ? 3.7 : 10.0;
    OptimizerSettings rs;
    rs.order = c % 2 ? IterationOrder::point_major : IterationOrder::sweep_major;
    rs.model = c % 5 == 0 ? ObstacleModel::compression_spring : ObstacleModel::hyperelliptic;
    char name[64];
    std::snprintf(name, sizeof name, "random %d (N=%d, M=%d)", c, n, m);
    run(name, HyperellipticPotential(p), rs, P, th, obs);
  }
  if (dump) std::fclose(dump);
  std::printf("ALL %d cases %016llx\n", cases, static_cast<unsigned long long>(all.h));
  return 0;
}
