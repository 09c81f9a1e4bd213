// The mover tracker's cost per step (docs/movers.md, "Tracking and prediction"): 10 people
// walking at constant velocity in a 20 m × 12 m hall with a mapped box, both robots' scans
// (720 beams each, 1 cm noise) cast beforehand; each step times MoverTracker::update on them and
// the prediction of the tracks at 20 poses ahead. Prints the median and the 99th percentile (wall
// clock and, for the update, this thread's CPU time, which a shared machine's preemption leaves out).
//
//     build/cpp/benchmarks/bench_mover_tracker [steps=600] [people=10]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <vector>

#include "sim/mover_tracker.hpp"

using hyperspring::Obstacles;
using hyperspring::Vector2d;
using namespace hyperspring::detail;

namespace {

constexpr double kPi = 3.14159265358979323846;

double cast(const Vector2d& o, const Vector2d& d, const std::vector<Vector2d>& people, double r) {
  double best = 15.0;
  for (const Vector2d& c : people) {
    const Vector2d m = o - c;
    const double b = m.dot(d), disc = b * b - (m.squaredNorm() - r * r);
    if (disc >= 0.0 && -b - std::sqrt(disc) > 0.0) best = std::min(best, -b - std::sqrt(disc));
  }
  // The hall's walls at x = 0, 20 and y = 0, 12.
  for (int k = 0; k < 2; ++k)
    if (std::abs(d[k]) > 1e-12) {
      const double wall = d[k] > 0.0 ? (k == 0 ? 20.0 : 12.0) : 0.0;
      best = std::min(best, (wall - o[k]) / d[k]);
    }
  return best;
}

ScanPoints scan(const Vector2d& sensor, const std::vector<Vector2d>& people, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, 0.01);
  ScanPoints s;
  s.sensor = sensor;
  s.points.resize(720, 2);
  for (int k = 0; k < 720; ++k) {
    const double a = -kPi + 2.0 * kPi * k / 720.0;
    const Vector2d d(std::cos(a), std::sin(a));
    s.points.row(k) = (sensor + (cast(sensor, d, people, 0.25) + noise(rng)) * d).transpose();
  }
  return s;
}

/// This thread's CPU time [s]: on a shared machine the wall clock also counts time spent preempted.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size()))));
  return v[i];
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 600;
  const int count = argc > 2 ? std::atoi(argv[2]) : 10;
  if (steps < 1 || count < 0) {
    std::fprintf(stderr, "usage: bench_mover_tracker [steps >= 1] [people >= 0]\n");
    return 2;
  }
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vector2d> start, velocity;
  for (int i = 0; i < count; ++i) {
    start.emplace_back(2.0 + 16.0 * u(rng), 2.0 + 8.0 * u(rng));
    const double a = 2.0 * kPi * u(rng);
    velocity.emplace_back(std::cos(a), std::sin(a));
  }
  Obstacles walls;
  walls.polygons.push_back(hyperspring::make_box(Vector2d(10.0, -0.05), 20.2, 0.1));
  walls.polygons.push_back(hyperspring::make_box(Vector2d(10.0, 12.05), 20.2, 0.1));
  walls.polygons.push_back(hyperspring::make_box(Vector2d(-0.05, 6.0), 0.1, 12.2));
  walls.polygons.push_back(hyperspring::make_box(Vector2d(20.05, 6.0), 0.1, 12.2));
  MoverTracker tracker(hyperspring::MoverTrackingSettings{}, walls, Vector2d(-1.0, -1.0), Vector2d(21.0, 13.0));
  std::vector<double> update_s, update_cpu, predict_s;
  double sink = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double t = 0.1 * k;
    std::vector<Vector2d> people;
    for (int i = 0; i < count; ++i) {  // bouncing off the hall's walls (1 m inside)
      Vector2d p = start[static_cast<std::size_t>(i)] + t * velocity[static_cast<std::size_t>(i)];
      for (int d = 0; d < 2; ++d) {
        const double span = d == 0 ? 18.0 : 10.0, x = std::fmod(std::abs(p[d] - 1.0), 2.0 * span);
        p[d] = 1.0 + (x < span ? x : 2.0 * span - x);
      }
      people.push_back(p);
    }
    const std::vector<ScanPoints> scans{scan(Vector2d(6.0, 6.0), people, rng), scan(Vector2d(8.0, 6.0), people, rng)};
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    tracker.update(t, scans);
    const auto t1 = std::chrono::steady_clock::now();
    update_cpu.push_back(cpu_seconds() - c0);
    for (const MoverTrack& tr : tracker.tracks())
      for (int i = 0; i < 20 && tr.moving; ++i) sink += tr.predict(0.2 * i).x() + tr.position_std(0.2 * i, 1.5);
    const auto t2 = std::chrono::steady_clock::now();
    update_s.push_back(std::chrono::duration<double>(t1 - t0).count());
    predict_s.push_back(std::chrono::duration<double>(t2 - t1).count());
  }
  int moving = 0;
  for (const MoverTrack& tr : tracker.tracks()) moving += tr.moving;
  std::printf("people %d, steps %d, 2 x 720 beams per step; tracks alive %zu (moving %d), movers seen %d\n", count,
              steps, tracker.tracks().size(), moving, tracker.movers_seen());
  std::printf("update  median %.1f us  p99 %.1f us  (wall)\n", 1e6 * percentile(update_s, 0.5),
              1e6 * percentile(update_s, 0.99));
  std::printf("update  median %.1f us  p99 %.1f us  (thread CPU time)\n", 1e6 * percentile(update_cpu, 0.5),
              1e6 * percentile(update_cpu, 0.99));
  std::printf("predict median %.1f us  p99 %.1f us  (20 poses per moving track)\n", 1e6 * percentile(predict_s, 0.5),
              1e6 * percentile(predict_s, 0.99));
  return sink == 12345.678 ? 1 : 0;
}
