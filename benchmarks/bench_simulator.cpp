// Benchmarks of the simulator on the paper scene (scenarios/paper.yaml, rebuilt
// here in C++): one 1000-beam laser scan, one Box2D physics step, one control
// period with and without replanning, and the whole closed-loop run, reported
// with its real-time factor (simulated time / wall time).
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

#include "sim/box2d_world.hpp"  // private adapter: a physics step without the controller
#include "hyperspring/sim/simulator.hpp"
#include "paper_scene.hpp"

using namespace hyperspring;

namespace {

using bench::paper_scene;

void BM_LaserScan(benchmark::State& state) {
  const Scene scene = paper_scene();
  Simulator sim(scene);
  for (int i = 0; i < 40; ++i) sim.step();  // into the passage: many short returns
  LaserScan scan;
  for (auto _ : state) {
    scan = sim.scan(0);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
  state.counters["beams"] = double(scan.ranges.size());
  state.counters["returns"] = double(scan.valid_returns());
}
BENCHMARK(BM_LaserScan)->Unit(benchmark::kMicrosecond);

void BM_PhysicsStep(benchmark::State& state) {
  const Scene scene = paper_scene();
  detail::WorldConfig cfg;
  cfg.obstacles = scene.true_obstacles();
  cfg.object_pose = scene.start;
  detail::Box2dWorld world(cfg);
  const double dt = 1.0 / scene.simulation.physics_rate;
  for (auto _ : state) {
    world.set_robot_velocity(0, Vector2d(0.1, 0.1));
    world.set_robot_velocity(1, Vector2d(0.1, 0.1));
    world.step(dt, scene.simulation.velocity_iterations, scene.simulation.position_iterations);
  }
}
BENCHMARK(BM_PhysicsStep)->Unit(benchmark::kMicrosecond);

// One control period (1/20 s: 6 physics steps, clearances, controller) without scans.
void BM_ControlStepNoReplan(benchmark::State& state) {
  Scene scene = paper_scene();
  scene.optimizer.model = ObstacleModel::none;
  scene.simulation.timeout = 1e6;
  auto sim = std::make_unique<Simulator>(scene);
  for (auto _ : state) {
    if (!sim->step()) {  // goal reached: start over (not timed)
      state.PauseTiming();
      sim = std::make_unique<Simulator>(scene);
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_ControlStepNoReplan)->Unit(benchmark::kMicrosecond);

// Runs `scene` once per benchmark iteration; returns the last result and the summed wall time [s].
SimulationResult timed_runs(benchmark::State& state, const Scene& scene, double* wall) {
  SimulationResult r;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    r = simulate(scene);
    *wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return r;
}

// The whole closed loop with the paper's method; counters: simulated time, real-time factor.
void BM_ClosedLoopPaper(benchmark::State& state) {
  const Scene scene = paper_scene();
  double wall = 0.0;
  const SimulationResult r = timed_runs(state, scene, &wall);
  state.counters["sim_time_s"] = r.time;
  state.counters["replans"] = r.replans;
  state.counters["reached_goal"] = r.reached_goal;
  state.counters["collided"] = r.collided;
  state.counters["real_time_factor"] = r.time * double(state.iterations()) / wall;
  state.counters["optimizer_share"] = r.optimizer_wall_time / r.wall_time;
}
BENCHMARK(BM_ClosedLoopPaper)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The same closed loop under drift 0.03 m/√m, 0.015 rad/√m and 2 cm laser noise,
// with map correction (the default: 5 Hz per robot, every 4th beam) and relative formation;
// range(0) = 0 runs open-loop drift with independent formation for comparison.
void BM_ClosedLoopPaperDrift(benchmark::State& state) {
  Scene scene = paper_scene();
  scene.localization.drift_xy = 0.03;
  scene.localization.drift_theta = 0.015;
  scene.laser.noise_std = 0.02;
  if (state.range(0) == 0) {
    scene.localization.model = "open_loop_drift";
    scene.controller.formation = FormationControl::independent;
  }
  double wall = 0.0;
  const SimulationResult r = timed_runs(state, scene, &wall);
  state.counters["sim_time_s"] = r.time;
  state.counters["reached_goal"] = r.reached_goal;
  state.counters["dropped"] = r.dropped;
  state.counters["registrations"] = double(r.localization_corrections);
  state.counters["real_time_factor"] = r.time * double(state.iterations()) / wall;
}
BENCHMARK(BM_ClosedLoopPaperDrift)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
