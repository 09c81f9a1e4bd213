// No heap allocation in the optimiser's update loop: global operator new/delete
// are replaced in this test binary to count calls, and optimize() on the same
// input must allocate equally often with 10 and with 1000 iterations (all its
// allocations happen before and after the loop). The counter only counts while
// a test arms it, so gtest's own allocations do not interfere.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "hyperspring/method/spring_path_optimizer.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, std::align_val_t align) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t align) { return operator new(size, align); }
// This file replaces every global operator new/delete with malloc/aligned_alloc and free,
// consistently; GCC (sanitizer build) still flags free() reached from the replaced
// delete as -Wmismatched-new-delete once it inlines both into a test: a false positive.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace hyperspring;

namespace {

struct Counted {
  long allocations;
  OptimizerResult result;
};

/// A doorway-like problem: a straight 30-point path through a gap in a wall of points.
Counted run(int iterations, ObstacleModel model, IterationOrder order) {
  const int N = 30;
  RowMatrixX2d P(N, 2);
  for (int i = 0; i < N; ++i) P.row(i) << 6.0 * i / (N - 1), 0.05 * std::sin(0.7 * i);
  const VectorXd th = VectorXd::Constant(N, 0.1);
  RowMatrixX2d obs(400, 2);
  for (int j = 0; j < 200; ++j) {
    obs.row(j) << 3.0, 0.45 + 0.01 * j;        // the wall above the gap
    obs.row(200 + j) << 3.0, -0.45 - 0.01 * j; // and below it
  }
  OptimizerSettings s;
  s.iterations = iterations;
  s.tolerance = 0.0;  // never stop early: every iteration runs
  s.model = model;
  s.order = order;
  const SpringPathOptimizer opt(HyperellipticPotential(2.0, 0.4, 1.5), s);
  g_allocations = 0;
  g_counting = true;
  OptimizerResult r = opt.optimize(P, th, obs);
  g_counting = false;
  return {g_allocations.load(), std::move(r)};
}

}  // namespace

TEST(Allocation, CountingAllocatorCounts) {
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<double>(100);
  g_counting = false;
  delete v;
  EXPECT_EQ(g_allocations.load(), 2);  // the vector object and its buffer
}

TEST(Allocation, SweepMajorRunsEveryIteration) {
  EXPECT_EQ(run(1000, ObstacleModel::hyperelliptic, IterationOrder::sweep_major).result.updates, 1000 * 28);
}

TEST(Allocation, UpdateLoopAllocatesNothing) {
  for (ObstacleModel model : {ObstacleModel::hyperelliptic, ObstacleModel::compression_spring, ObstacleModel::none}) {
    for (IterationOrder order : {IterationOrder::sweep_major, IterationOrder::point_major}) {
      const Counted few = run(10, model, order);
      const Counted many = run(1000, model, order);
      EXPECT_GT(few.allocations, 0);
      EXPECT_EQ(few.allocations, many.allocations)
          << "model " << static_cast<int>(model) << ", order " << static_cast<int>(order);
      EXPECT_GE(many.result.updates, few.result.updates);
      if (model != ObstacleModel::none) {
        EXPECT_GT(few.result.active_points, 0);
      }
    }
  }
}
