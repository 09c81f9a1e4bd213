// PointGrid: box and rotated-rectangle queries find every point inside (checked
// against brute force on random clouds); a window drops only
// points outside it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "geometry/point_grid.hpp"

using namespace hyperspring;

namespace {

RowMatrixX2d random_cloud(std::mt19937& rng, int m, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  RowMatrixX2d pts(m, 2);
  for (int i = 0; i < m; ++i) pts.row(i) << u(rng), u(rng);
  // a few on lines, like laser returns on walls
  for (int i = 0; i < m / 4; ++i) pts.row(i) << 0.01 * i - spread, 0.3 * spread;
  return pts;
}

}  // namespace

class PointGridQueries : public ::testing::TestWithParam<int> {};

TEST_P(PointGridQueries, RectangleAndBoxFindEveryPointInside) {
  std::mt19937 rng(77 + GetParam());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double spread = 1.0 + 10.0 * std::abs(u(rng));
  const RowMatrixX2d pts = random_cloud(rng, 50 + GetParam() * 37, spread);
  const double cell = 0.02 + std::abs(u(rng));
  const PointGrid grid(pts, cell);
  for (int q = 0; q < 50; ++q) {
    const Vector2d c(u(rng) * spread, u(rng) * spread);
    const double th = u(rng) * kPi;
    const Vector2d e(std::cos(th), std::sin(th));
    const double hx = std::abs(u(rng)) * spread, hy = std::abs(u(rng)) * 0.5 * spread;
    std::set<int> found;
    grid.for_each_in_rectangle(c, e, hx, hy, [&](const Vector2d& p, int i) {
      EXPECT_EQ(p.x(), pts(i, 0));
      found.insert(i);
    });
    for (int i = 0; i < pts.rows(); ++i) {
      const Vector2d rel = pts.row(i).transpose() - c;
      const double lx = e.dot(rel), ly = -e.y() * rel.x() + e.x() * rel.y();
      if (std::abs(lx) <= hx && std::abs(ly) <= hy) {
        EXPECT_TRUE(found.count(i)) << "point " << i << " missed";
      }
    }
    const Vector2d lo = c - Vector2d(hx, hy), hi = c + Vector2d(hx, hy);
    std::set<int> boxed;
    grid.for_each_in_box(lo, hi, [&](const Vector2d&, int i) { boxed.insert(i); });
    for (int i = 0; i < pts.rows(); ++i) {
      const Vector2d p = pts.row(i).transpose();
      if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) {
        EXPECT_TRUE(boxed.count(i));
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Random, PointGridQueries, ::testing::Range(0, 30));

TEST(PointGrid, WindowKeepsExactlyThePointsInside) {
  std::mt19937 rng(5);
  const RowMatrixX2d pts = random_cloud(rng, 2000, 20.0);
  const Vector2d lo(-3.0, -2.0), hi(4.0, 1.5);
  const PointGrid grid(pts, 0.3, lo, hi);
  std::set<int> all;
  grid.for_each_in_box(Vector2d(-100, -100), Vector2d(100, 100), [&](const Vector2d&, int i) { all.insert(i); });
  std::size_t inside = 0;
  for (int i = 0; i < pts.rows(); ++i) {
    const bool in = pts(i, 0) >= lo.x() && pts(i, 0) <= hi.x() && pts(i, 1) >= lo.y() && pts(i, 1) <= hi.y();
    inside += in;
    EXPECT_EQ(all.count(i), in ? 1u : 0u);
  }
  EXPECT_EQ(grid.size(), inside);
  // A window that misses every point leaves an empty grid.
  const PointGrid empty(pts, 0.3, Vector2d(500, 500), Vector2d(600, 600));
  EXPECT_EQ(empty.size(), 0u);
  int visits = 0;
  empty.for_each_in_rectangle(Vector2d(550, 550), Vector2d(1, 0), 100, 100, [&](const Vector2d&, int) { ++visits; });
  EXPECT_EQ(visits, 0);
}

// The collision certificate's query: exactly the points within a radius of a segment.
TEST(PointGrid, NearSegmentFindsExactlyThePointsWithinTheRadius) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const RowMatrixX2d pts = random_cloud(rng, 2000, 3.0);
  const PointGrid grid(pts, 0.4);
  for (int c = 0; c < 50; ++c) {
    const Vector2d a(u(rng), u(rng)), b = c % 5 == 0 ? a : Vector2d(u(rng), u(rng));
    const double radius = c % 7 == 0 ? std::numeric_limits<double>::infinity() : 0.1 + 0.3 * std::abs(u(rng));
    std::set<int> found;
    grid.for_each_near_segment(a, b, radius, [&](const Vector2d& p, int index) {
      EXPECT_EQ(p, Vector2d(pts.row(index).transpose()));
      EXPECT_TRUE(found.insert(index).second) << "visited twice: " << index;
    });
    const Vector2d e = b - a;
    for (int i = 0; i < pts.rows(); ++i) {
      const Vector2d p = pts.row(i).transpose() - a;
      const double t = e.squaredNorm() > 0.0 ? std::clamp(p.dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
      EXPECT_EQ(found.count(i) == 1, (p - t * e).squaredNorm() <= radius * radius) << "case " << c << " point " << i;
    }
  }
}
