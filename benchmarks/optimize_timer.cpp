// Prints the median thread-CPU time [µs] of `reps` optimisations of the benchmark
// problem (bench_scene.hpp, the paper's configuration). Used by ab_compare.sh,
// which compiles it against two revisions of the sources and alternates them.
// Usage: optimize_timer [reps]
// Deliberately NOT read from scenarios/doorway.yaml (the one doorway everything else
// uses): bench_scene.hpp, result_fingerprint.cpp and optimize_timer.cpp must compile
// against pre-refactor revisions (no hyperspring::io there) for A/B timing with
// benchmarks/ab_compare.sh, so their scene is spelled out here.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_scene.hpp"

namespace {
double thread_cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace hyperspring;
  const int reps = argc > 1 ? std::atoi(argv[1]) : 100;
  if (reps < 1) {
    std::fprintf(stderr, "optimize_timer: reps must be >= 1, got %s\n", argv[1]);
    return 2;
  }
  const bench::DoorwayProblem d = bench::doorway_problem();
  const SpringPathOptimizer opt(d.potential);
  for (int k = 0; k < 10; ++k) opt.optimize(d.P, d.theta, d.obstacles);  // warm up
  std::vector<double> t;
  for (int k = 0; k < reps; ++k) {
    const double t0 = thread_cpu_seconds();
    const OptimizerResult r = opt.optimize(d.P, d.theta, d.obstacles);
    t.push_back(thread_cpu_seconds() - t0);
    if (r.updates == 0) return 1;  // keeps the call observable
  }
  std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
  std::printf("%.1f\n", 1e6 * t[t.size() / 2]);
  return 0;
}
