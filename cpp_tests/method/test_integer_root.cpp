// detail::IntegerRoot (the optimiser's replacement for std::pow(F, 1/2n)) against a
// long-double reference, and the potential's two evaluations (direct and scaled)
// against each other and against Eq. 3 taken literally.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "method/integer_root.hpp"
#include "method/potential_kernel.hpp"
#include "hyperspring/method/hyperelliptic_potential.hpp"

using namespace hyperspring;

namespace {

// |y − ref| in units of the double spacing at ref.
double ulps(double y, long double ref) {
  const double r = static_cast<double>(ref);
  const double spacing = std::nextafter(r, INFINITY) - r;
  return static_cast<double>(std::fabs(static_cast<long double>(y) - ref) / spacing);
}

// The benchmark's object (L = 2 m, H = 0.4 m) with shape exponent n.
PotentialParams benchmark_object(double n) {
  PotentialParams p;
  p.length = 2.0;
  p.width = 0.4;
  p.n = n;
  return p;
}

}  // namespace

TEST(IntegerRoot, WithinThreeUlpOfTheLongDoubleRoot) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> log_f(-700.0, 700.0), band(1e6, 1.1e7);
  for (int k : {1, 2, 3, 5, 7, 20, 21, 64, 100, 128}) {
    const detail::IntegerRoot root(k);
    double worst = 0.0;
    for (int i = 0; i < 20000; ++i) {
      const double F = i % 2 ? std::exp(log_f(rng)) : band(rng);  // everywhere, and the n = 10 band
      worst = std::max(worst, ulps(root(F), std::pow(static_cast<long double>(F), 1.0L / k)));
    }
    EXPECT_LE(worst, 3.0) << "k = " << k;
  }
}

TEST(IntegerRoot, ExactPowersAndBinadeEdges) {
  const detail::IntegerRoot root(20);
  EXPECT_EQ(root(1.0), 1.0);
  EXPECT_NEAR(root(std::ldexp(1.0, 20)), 2.0, 4e-16);
  EXPECT_NEAR(root(std::pow(2.25, 20)), 2.25, 1e-15);
  for (double F : {std::nextafter(2.0, 0.0), 2.0, std::nextafter(2.0, 4.0), std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::max()})
    EXPECT_LE(ulps(root(F), std::pow(static_cast<long double>(F), 1.0L / 20)), 3.0) << F;
}

TEST(IntegerRoot, RejectsNonPositiveK) {
  EXPECT_THROW(detail::IntegerRoot(0), std::invalid_argument);
  EXPECT_THROW(detail::IntegerRoot(-3), std::invalid_argument);
}

// push_only_local is push_local without d, and push_only_pair two push_only_local
// calls: the same decisions and the same bits, for integer 2n (the direct form with
// its F shortcuts) and otherwise.
TEST(HyperellipticPotential, PushOnlyLocalIsPushLocalBitForBit) {
  std::mt19937_64 rng(11);
  for (double n : {1.0, 2.5, 10.0, 50.0, 64.0}) {
    const PotentialParams p = benchmark_object(n);
    const HyperellipticPotential pot(p);
    std::uniform_real_distribution<double> ux(-2.5 * pot.a(), 2.5 * pot.a()), uy(-2.5 * pot.b(), 2.5 * pot.b());
    int pushed = 0;
    for (int i = 0; i < 20000; ++i) {
      // Mostly uniform, some right at the d_max and d_min level curves, some near the centre.
      Vector2d q(ux(rng), uy(rng));
      if (i % 4 == 1) q *= (1.0 + p.d_min) / (1.0 + pot.distance_at(q));
      if (i % 4 == 2) q *= (1.0 + p.d_max) / (1.0 + pot.distance_at(q));
      if (i % 4 == 3) q *= 1e-6;
      Vector2d a(7, 7), b(7, 7);
      double d = 0.0;
      const bool in_range = detail::kernel_of(pot).push_local(q, &a, &d) && !(d > p.d_min);
      ASSERT_EQ(detail::kernel_of(pot).push_only_local(q, &b), in_range) << "n = " << n << " q = " << q.transpose();
      if (in_range) {
        ASSERT_EQ(a.x(), b.x()) << "n = " << n;
        ASSERT_EQ(a.y(), b.y()) << "n = " << n;
        ASSERT_EQ(d, pot.distance_at(q)) << "n = " << n;
        ++pushed;
      }
      // Two at a time: the same decisions and bits as one at a time.
      const Vector2d q2(ux(rng), uy(rng));
      Vector2d c(7, 7), e(7, 7), f(7, 7);
      const int mask = detail::kernel_of(pot).push_only_pair(q, q2, &c, &e);
      ASSERT_EQ((mask & 1) != 0, in_range) << "n = " << n;
      ASSERT_EQ((mask & 2) != 0, detail::kernel_of(pot).push_only_local(q2, &f)) << "n = " << n;
      if (mask & 1) {
        ASSERT_EQ(c.x(), a.x());
        ASSERT_EQ(c.y(), a.y());
      }
      if (mask & 2) {
        ASSERT_EQ(e.x(), f.x());
        ASSERT_EQ(e.y(), f.y());
      }
    }
    EXPECT_GT(pushed, 5000) << "n = " << n;
  }
}

// d from the kernel (direct form where it applies) against Eq. 3 in long double.
TEST(HyperellipticPotential, DistanceMatchesEq3InLongDouble) {
  std::mt19937_64 rng(13);
  for (double n : {1.0, 2.5, 10.0, 64.0}) {
    const PotentialParams p = benchmark_object(n);
    const HyperellipticPotential pot(p);
    std::uniform_real_distribution<double> ux(-3 * pot.a(), 3 * pot.a()), uy(-3 * pot.b(), 3 * pot.b());
    for (int i = 0; i < 5000; ++i) {
      Vector2d q(ux(rng), uy(rng));
      if (i % 3 == 0) q *= 1e-3;  // where n = 64 switches between the two forms
      const long double u = std::fabs(static_cast<long double>(q.x()) / pot.a());
      const long double v = std::fabs(static_cast<long double>(q.y()) / pot.b());
      const long double F = std::pow(u, 2.0L * n) + std::pow(v, 2.0L * n);
      const long double ref = std::pow(F, 1.0L / (2.0L * n)) - 1.0L;
      EXPECT_NEAR(pot.distance_at(q), static_cast<double>(ref), 4e-15 * (1.0 + std::fabs(static_cast<double>(ref))))
          << "n = " << n << " q = " << q.transpose();
    }
  }
}

// The direct form's range guards: tiny and huge objects, large n and d_min, points
// from the centre to the cut-off — every push and d finite (it once gave NaN where
// |∇F|² underflowed for n = 50).
TEST(HyperellipticPotential, KernelStaysFiniteForExtremeScales) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), expo(-12.0, 0.0);
  for (double L : {1e-6, 2.0, 1e6})
    for (double n : {1.0, 10.0, 50.0, 64.0})
      for (double d_min : {1.25, 30.0}) {
        PotentialParams p;
        p.length = L;
        p.width = 0.2 * L;
        p.n = n;
        p.d_min = d_min;
        const HyperellipticPotential pot(p);
        for (int i = 0; i < 2000; ++i) {
          const double scale = (1.0 + d_min) * std::pow(10.0, expo(rng));
          const Vector2d q(scale * pot.a() * unit(rng), scale * pot.b() * unit(rng));
          Vector2d push(0, 0);
          double d = 0.0;
          if (detail::kernel_of(pot).push_local(q, &push, &d)) {
            ASSERT_TRUE(std::isfinite(d) && push.allFinite())
                << "L = " << L << " n = " << n << " d_min = " << d_min << " q = " << q.transpose();
          }
          ASSERT_TRUE(std::isfinite(pot.distance_at(q)));
        }
      }
}
