// Benchmarks of one `adaptive` correction at the paper's configuration on the
// doorway problem of bench_scene.hpp (30 pathway points, two 1000-beam scans): the
// whole correction (coefficient rule, attempts, formation self-checks), with the
// attempt that certified and the attempts made as counters; and its parts. On the paper
// scene (paper_scene.hpp): the two timing claims, the correction whose first
// optimiser attempt (the rule's) certifies, and one where nothing can certify, bounded by
// its time budget.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>

#include "bench_scene.hpp"
#include "hyperspring/geometry/formation_certificate.hpp"
#include "hyperspring/sim/simulator.hpp"
#include "paper_scene.hpp"

using namespace hyperspring;

namespace {

const bench::DoorwayProblem& problem() {
  static const bench::DoorwayProblem d = bench::doorway_problem();
  return d;
}

OptimizerSettings adaptive(double budget = 0.05) {
  OptimizerSettings s;
  s.model = ObstacleModel::adaptive;
  s.adaptive.time_budget = budget;
  return s;
}

void correct(benchmark::State& state, const OptimizerSettings& s) {
  const auto& d = problem();
  const SpringPathOptimizer opt(d.potential, s);
  OptimizerResult r;
  for (auto _ : state) {
    r = opt.optimize(d.P, d.theta, d.obstacles);
    benchmark::DoNotOptimize(r.P.data());
  }
  state.counters["attempts"] = static_cast<double>(r.attempts.size());
  state.counters["certified_attempt"] = r.certified_attempt;
  state.counters["obstacles"] = static_cast<double>(d.obstacles.rows());
}

// The whole correction as shipped.
void BM_AdaptiveDoorway(benchmark::State& state) { correct(state, adaptive()); }
BENCHMARK(BM_AdaptiveDoorway)->Unit(benchmark::kMicrosecond);

// Only one attempt allowed: the cost when the first attempt certifies (or is returned).
void BM_AdaptiveDoorwayFirstAttempt(benchmark::State& state) {
  OptimizerSettings s = adaptive();
  s.adaptive.max_attempts = 2;  // "unchanged" check + the rule's attempt
  correct(state, s);
}
BENCHMARK(BM_AdaptiveDoorwayFirstAttempt)->Unit(benchmark::kMicrosecond);

// The formation certificate of the preplanned path against the scan (one self-check).
void BM_FormationCertificateDoorway(benchmark::State& state) {
  const auto& d = problem();
  Obstacles o;
  o.points = d.obstacles;
  CertificateSettings cs;
  cs.corner_tolerance = 0.01;
  PoseMatrix poses(d.P.rows(), 3);
  for (Eigen::Index i = 0; i < d.P.rows(); ++i)
    poses.row(i) << d.P(i, 0) + 0.75 * std::cos(d.theta[i]), d.P(i, 1) + 0.75 * std::sin(d.theta[i]), d.theta[i];
  for (auto _ : state) {
    const FormationCertificateResult r = certify_formation(poses, 2.0, 0.4, -0.75, 0.75, 0.2, o, cs);
    benchmark::DoNotOptimize(r.clearance_lower_bound);
  }
}
BENCHMARK(BM_FormationCertificateDoorway)->Unit(benchmark::kMicrosecond);

/// The paper scene's preplanned path (30 points) and both robots' 1000-beam scans, taken with
/// the robots on that path `steps` control periods after the start (method none: no correction).
struct PaperProblem {
  HyperellipticPotential potential{PotentialParams{}};
  RowMatrixX2d P, obstacles;
  VectorXd theta;
};

PaperProblem paper_problem(int steps) {
  Scene scene = bench::paper_scene();
  scene.optimizer.model = ObstacleModel::none;
  Simulator sim(scene);
  for (int i = 0; i < steps; ++i) sim.step();
  const RowMatrixX2d a = sim.scan(0).points_believed(), b = sim.scan(1).points_believed();
  const PreplannedPath pre = scene.preplanned_path();
  PaperProblem p{HyperellipticPotential(scene.potential_params()), pre.P, RowMatrixX2d(a.rows() + b.rows(), 2),
                 pre.theta};
  p.obstacles << a, b;
  return p;
}

const PaperProblem& paper() {
  static const PaperProblem p = paper_problem(40);  // 2 s: the scans reach the lower-right stack
  return p;
}

void correct_paper(benchmark::State& state, const PaperProblem& p, const OptimizerSettings& s) {
  OptimizerSettings settings = s;
  settings.adaptive.robot_radius = 0.2;
  const SpringPathOptimizer opt(p.potential, settings);
  OptimizerResult r;
  double worst = 0.0;
  for (auto _ : state) {
    r = opt.optimize(p.P, p.theta, p.obstacles);
    benchmark::DoNotOptimize(r.P.data());
    worst = std::max(worst, r.correction_seconds);
  }
  state.counters["attempts"] = static_cast<double>(r.attempts.size());
  state.counters["certified_attempt"] = r.certified_attempt;
  state.counters["obstacles"] = static_cast<double>(p.obstacles.rows());
  state.counters["worst_correction_s"] = worst;
  state.counters["time_budget_s"] = settings.adaptive.time_budget;
  std::string kinds;
  for (const AdaptiveAttempt& a : r.attempts) kinds += (kinds.empty() ? "" : ",") + a.kind;
  if (r.attempts.size() > 1) {  // the first optimiser attempt (the rule's): its budget and its time
    state.counters["rule_iterations"] = r.attempts[1].iterations;
    state.counters["rule_B"] = r.attempts[1].B;
    state.counters["rule_s"] = r.attempts[1].seconds;
  }
  state.counters["sweeps"] = r.sweeps;
  state.SetLabel(kinds.size() > 60 ? kinds.substr(0, 60) + "..." : kinds);
}

// The "≤ 3 ms median when the first attempt certifies": the given path does not
// certify (it cuts into the misplaced stack), the rule's attempt does (certified_attempt 1).
void BM_AdaptivePaperRuleCertifies(benchmark::State& state) {
  const PaperProblem& p = paper();
  correct_paper(state, p, adaptive(2.0));
}
BENCHMARK(BM_AdaptivePaperRuleCertifies)->Unit(benchmark::kMicrosecond);

// The same with end-only self-checks (check_every 0): the rule's attempt runs its whole budget,
// side by side with the default in one run (docs/method.md, "In-attempt self-check").
void BM_AdaptivePaperRuleCertifiesEndOnlyCheck(benchmark::State& state) {
  OptimizerSettings s = adaptive(2.0);
  s.adaptive.check_every = 0;
  correct_paper(state, paper(), s);
}
BENCHMARK(BM_AdaptivePaperRuleCertifiesEndOnlyCheck)->Unit(benchmark::kMicrosecond);

// The worst case: an unmapped wall of sensed points right across the passage and both stacks
// (x + y = 6, ±4.5 m from the diagonal), so nothing can certify; unlimited attempts, a 20 ms time budget
// (checked between attempts): worst_correction_s shows how far one correction overruns it.
void BM_AdaptivePaperNothingCertifies(benchmark::State& state) {
  PaperProblem p = paper();
  const Eigen::Index old = p.obstacles.rows(), k = 451;
  p.obstacles.conservativeResize(old + k, 2);
  for (Eigen::Index i = 0; i < k; ++i) {
    const double u = -4.5 + 9.0 * static_cast<double>(i) / static_cast<double>(k - 1);  // ±4.5 m, 2 cm apart
    p.obstacles.row(old + i) << 3.0 + u / std::sqrt(2.0), 3.0 - u / std::sqrt(2.0);
  }
  OptimizerSettings s = adaptive(0.02);
  s.adaptive.max_attempts = 100000;
  correct_paper(state, p, s);
}
BENCHMARK(BM_AdaptivePaperNothingCertifies)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
