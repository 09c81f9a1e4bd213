// Path helpers: arc length, resampling (bit-exact ends, equal spacing, repeated
// vertices), unwrapping, and headings (tangent on lines, circles and a spiral that
// winds several times; start/goal overrides; interpolation), plus bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "hyperspring/geometry/path_utils.hpp"
#include "test_utils.hpp"

using namespace hyperspring;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

RowMatrixX2d polyline(std::initializer_list<std::pair<double, double>> list) {
  RowMatrixX2d m(static_cast<Eigen::Index>(list.size()), 2);
  Eigen::Index i = 0;
  for (const auto& p : list) m.row(i++) << p.first, p.second;
  return m;
}

double max_step(const VectorXd& h) {
  double m = 0.0;
  for (Eigen::Index i = 1; i < h.size(); ++i) m = std::max(m, std::abs(h[i] - h[i - 1]));
  return m;
}

/// Arc-length position of a point known to lie on the polyline (nearest segment).
double position_on(const RowMatrixX2d& line, const Vector2d& p) {
  const VectorXd s = arc_length(line);
  double best = std::numeric_limits<double>::infinity(), at = 0.0;
  for (Eigen::Index i = 0; i + 1 < line.rows(); ++i) {
    const Vector2d a = line.row(i).transpose(), b = line.row(i + 1).transpose();
    const double len = (b - a).norm();
    if (len == 0.0) continue;
    const double t = std::clamp((p - a).dot(b - a) / (len * len), 0.0, 1.0);
    const double d = (a + t * (b - a) - p).norm();
    if (d < best) best = d, at = s[i] + t * len;
  }
  return at;
}

}  // namespace

TEST(ArcLength, CumulativeFromZero) {
  const VectorXd s = arc_length(polyline({{0, 0}, {3, 4}, {3, 4}, {3, 0}}));
  VectorXd expected(4);
  expected << 0, 5, 5, 9;
  EXPECT_EIGEN_NEAR(s, expected, 0.0);
  EXPECT_EIGEN_NEAR(arc_length(polyline({{1, 1}})), VectorXd::Zero(1), 0.0);
  EXPECT_INVALID(arc_length(RowMatrixX2d(0, 2)), "polyline must be N×2 with N ≥ 1, got 0×2");
  EXPECT_INVALID(arc_length(polyline({{0, 0}, {kNaN, 1}})), "polyline must be finite, got (nan, 1) at row 1");
}

TEST(ResamplePolyline, EndpointsBitExactAndSpacingEqualOnAStraightLine) {
  // Uneven vertices and repeated ones on a straight line, with awkward values.
  const double x0 = 0.1, y0 = -0.3, x1 = 7.7, y1 = 2.9;
  RowMatrixX2d line(7, 2);
  const double ts[7] = {0.0, 0.013, 0.013, 0.4, 0.41, 0.41, 1.0};
  for (int i = 0; i < 7; ++i) line.row(i) << x0 + ts[i] * (x1 - x0), y0 + ts[i] * (y1 - y0);
  line.row(6) << x1, y1;
  for (Eigen::Index count : {2, 3, 10, 31, 1000}) {
    const RowMatrixX2d r = resample_polyline(line, count);
    ASSERT_EQ(r.rows(), count);
    EXPECT_EQ(r(0, 0), x0);
    EXPECT_EQ(r(0, 1), y0);
    EXPECT_EQ(r(count - 1, 0), x1);
    EXPECT_EQ(r(count - 1, 1), y1);
    const double spacing = std::hypot(x1 - x0, y1 - y0) / static_cast<double>(count - 1);
    for (Eigen::Index k = 1; k < count; ++k)
      EXPECT_NEAR((r.row(k) - r.row(k - 1)).norm(), spacing, 1e-12 * spacing) << "count " << count << " k " << k;
  }
}

TEST(ResamplePolyline, EqualArcLengthAroundCorners) {
  const RowMatrixX2d line = polyline({{0, 0}, {2, 0}, {2, 0}, {2, 3}, {-1, 3}, {-1, 2.5}});
  const double total = arc_length(line)[line.rows() - 1];
  const Eigen::Index count = 37;
  const RowMatrixX2d r = resample_polyline(line, count);
  EXPECT_EQ(r.row(0), line.row(0));
  EXPECT_EQ(r.row(count - 1), line.row(line.rows() - 1));
  for (Eigen::Index k = 0; k < count; ++k)
    EXPECT_NEAR(position_on(line, r.row(k).transpose()), total * k / (count - 1.0), 1e-12 * total) << "k " << k;
}

TEST(ResamplePolyline, BadInput) {
  EXPECT_INVALID(resample_polyline(polyline({{0, 0}}), 5), "polyline must be N×2 with N ≥ 2, got 1×2");
  EXPECT_INVALID(resample_polyline(polyline({{0, 0}, {1, 0}}), 1), "count must be >= 2, got 1");
  EXPECT_INVALID(resample_polyline(polyline({{0, 0}, {1, 0}}), -3), "count must be >= 2, got -3");
  EXPECT_INVALID(resample_polyline(polyline({{1, 1}, {1, 1}, {1, 1}}), 5),
                 "polyline must have a finite total length > 0, got 0 m");
  EXPECT_INVALID(resample_polyline(polyline({{0, 0}, {0, kNaN}}), 5), "polyline must be finite");
  EXPECT_INVALID(resample_polyline(polyline({{-1e308, 0}, {1e308, 0}}), 5), "finite total length");
}

TEST(UnwrapAngles, RemovesWholeTurnsAndKeepsContinuousEntries) {
  VectorXd a(6);
  a << 3.0, -3.0, 3.1, -3.1, 0.5, 0.6;
  const VectorXd u = unwrap_angles(a);
  VectorXd expected(6);
  expected << 3.0, -3.0 + 2 * kPi, 3.1, -3.1 + 2 * kPi, 0.5, 0.6;  // 0.5 is within π of 3.18
  EXPECT_EIGEN_NEAR(u, expected, 1e-15);
  EXPECT_EQ(u[0], 3.0);
  EXPECT_EQ(u[2], 3.1);  // already continuous: untouched bits
  VectorXd smooth = VectorXd::LinSpaced(50, -10.0, 10.0);
  EXPECT_EQ(unwrap_angles(smooth), smooth);
  EXPECT_EQ(unwrap_angles(VectorXd(0)).size(), 0);
  VectorXd bad(3);
  bad << 0.0, kNaN, 1.0;
  EXPECT_INVALID(unwrap_angles(bad), "angles must be finite, got nan at index 1");
}

TEST(UnwrapAngles, RandomSequencesBecomeContinuousByWholeTurns) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> any(-20.0, 20.0);
  for (int trial = 0; trial < 50; ++trial) {
    VectorXd a(100);
    for (Eigen::Index i = 0; i < a.size(); ++i) a[i] = any(rng);
    const VectorXd u = unwrap_angles(a);
    EXPECT_LE(max_step(u), kPi);
    for (Eigen::Index i = 0; i < a.size(); ++i) {
      const double turns = (u[i] - a[i]) / (2 * kPi);
      EXPECT_NEAR(turns, std::round(turns), 1e-12);
    }
  }
}

TEST(PathHeadings, TangentOfALineAndACircle) {
  const VectorXd line = path_headings(polyline({{0, 0}, {1, 1}, {2, 2}, {3, 3}}));
  EXPECT_EIGEN_NEAR(line, VectorXd::Constant(4, kPi / 4), 1e-15);
  // Circle traversed counter-clockwise: a central difference is a chord parallel to
  // the tangent, so interior headings are the polar angle + π/2 exactly.
  const int n = 73;
  RowMatrixX2d circle(n, 2);
  for (int i = 0; i < n; ++i) circle.row(i) << std::cos(2 * kPi * i / (n - 1)), std::sin(2 * kPi * i / (n - 1));
  const VectorXd h = path_headings(circle);
  for (int i = 1; i + 1 < n; ++i) EXPECT_NEAR(h[i], kPi / 2 + 2 * kPi * i / (n - 1), 1e-12) << i;
  EXPECT_NEAR(h[n - 1] - h[0], 2 * kPi, 2 * kPi / (n - 1));
  EXPECT_LE(max_step(h), kPi);
}

TEST(PathHeadings, SpiralWindingSeveralTimesIsContinuous) {
  const int n = 400;
  const double turns = 4.0;
  RowMatrixX2d spiral(n, 2);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * kPi * turns * i / (n - 1), r = 0.5 + 0.1 * t;
    spiral.row(i) << r * std::cos(t), r * std::sin(t);
  }
  const VectorXd h = path_headings(spiral);
  EXPECT_LE(max_step(h), 0.2);
  EXPECT_NEAR(h[n - 1] - h[0], 2 * kPi * turns, 0.2);
  for (int i = 1; i < n; ++i) EXPECT_GT(h[i], h[i - 1]);  // always turning left
  // Start and goal headings given modulo 2π: the start is kept exactly, the goal
  // shifted by whole turns to continue the winding, the rest unwrapped around them.
  const double start = h[0] + 2 * kPi * 3, goal = std::remainder(h[n - 1], 2 * kPi);
  const VectorXd g = path_headings(spiral, HeadingRule::tangent, start, goal);
  EXPECT_EQ(g[0], start);
  EXPECT_LE(max_step(g), 0.2);
  EXPECT_NEAR(g[n - 1] - g[0], 2 * kPi * turns, 0.2);
  const double wraps = (g[n - 1] - goal) / (2 * kPi);
  EXPECT_NEAR(wraps, std::round(wraps), 1e-12);
}

TEST(PathHeadings, RepeatedVerticesAndDoublingBackHaveNoNaN) {
  const VectorXd h = path_headings(polyline({{0, 0}, {0, 0}, {1, 0}, {1, 0}, {1, 1}, {1, 1}}));
  EXPECT_TRUE(h.allFinite());
  EXPECT_EQ(h[0], 0.0);
  EXPECT_NEAR(h[h.size() - 1], kPi / 2, 1e-15);
  EXPECT_LE(max_step(h), kPi);
  const VectorXd back = path_headings(polyline({{0, 0}, {1, 0}, {0, 0}}));
  EXPECT_TRUE(back.allFinite());
  EXPECT_LE(max_step(back), kPi);
}

TEST(PathHeadings, InterpolateIsLinearInArcLength) {
  const RowMatrixX2d p = polyline({{0, 0}, {1, 0}, {1, 0}, {1, 3}});
  const VectorXd h = path_headings(p, HeadingRule::interpolate, 0.5, 2.5);
  VectorXd expected(4);
  expected << 0.5, 0.5 + 2.0 / 4, 0.5 + 2.0 / 4, 2.5;  // s/S = 0, 1/4, 1/4, 1
  EXPECT_EIGEN_NEAR(h, expected, 1e-15);
  EXPECT_EQ(h[0], 0.5);
  EXPECT_EQ(h[3], 2.5);
  // Literal goal: a 3π/2 turn over many points is allowed...
  const RowMatrixX2d many = RowMatrixX2d::NullaryExpr(20, 2, [](Eigen::Index i, Eigen::Index j) {
    return j == 0 ? static_cast<double>(i) : 0.0;
  });
  const VectorXd turn = path_headings(many, HeadingRule::interpolate, 0.0, 1.5 * kPi);
  EXPECT_EQ(turn[19], 1.5 * kPi);
  // ... but not in one step.
  EXPECT_INVALID(path_headings(polyline({{0, 0}, {1, 0}}), HeadingRule::interpolate, 0.0, 4.0), "more than π");
}

TEST(PathHeadings, BadInput) {
  const RowMatrixX2d p = polyline({{0, 0}, {1, 0}});
  EXPECT_INVALID(path_headings(p, HeadingRule::interpolate), "needs both start_heading and goal_heading");
  EXPECT_INVALID(path_headings(p, HeadingRule::interpolate, 0.0), "got no goal_heading");
  EXPECT_INVALID(path_headings(p, HeadingRule::interpolate, std::nullopt, 0.0), "got no start_heading");
  EXPECT_INVALID(path_headings(polyline({{0, 0}})), "path must be N×2 with N ≥ 2, got 1×2");
  EXPECT_INVALID(path_headings(polyline({{2, 2}, {2, 2}})), "path must have a finite total length > 0, got 0 m");
  EXPECT_INVALID(path_headings(p, HeadingRule::tangent, kNaN), "start_heading must be finite, got nan");
  EXPECT_INVALID(path_headings(p, HeadingRule::tangent, 0.0, INFINITY), "goal_heading must be finite, got inf");
  EXPECT_INVALID(path_headings(polyline({{0, 0}, {kNaN, 0}})), "path must be finite");
}
