// OccupancyGrid: validation, cell arithmetic, exact box merging (random grids and the real
// depot map), boundary points, disc inflation against brute force, supercover segments.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include "hyperspring/planning/occupancy_grid.hpp"
#include "test_utils.hpp"

using namespace hyperspring;

namespace {

// Minimal binary-PGM (P5, maxval 255) reader for the trinary real maps: p = (255 − v)/255,
// occupied ≥ occupied_thresh, free ≤ free_thresh, rows flipped so row 0 is the lowest y.
// (The full loader is python/hyperspring/maps.py; this keeps the C++ suite self-contained.)
OccupancyGrid read_trinary_pgm(const std::string& path, double resolution, const Vector2d& origin, double occ,
                               double fre) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  auto token = [&] {
    std::string t;
    while (in >> t) {
      if (t[0] == '#') {
        std::string rest;
        std::getline(in, rest);
        continue;
      }
      return t;
    }
    throw std::runtime_error("truncated header in " + path);
  };
  if (token() != "P5") throw std::runtime_error("not P5: " + path);
  const int w = std::stoi(token()), h = std::stoi(token()), maxval = std::stoi(token());
  if (maxval != 255) throw std::runtime_error("maxval != 255");
  in.get();  // the single whitespace after maxval
  std::vector<unsigned char> px(std::size_t(w) * h);
  in.read(reinterpret_cast<char*>(px.data()), std::streamsize(px.size()));
  OccupancyGrid g = OccupancyGrid::filled(h, w, resolution, origin);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const double p = (255.0 - px[std::size_t(h - 1 - r) * w + c]) / 255.0;
      g.set(r, c, p >= occ ? OccupancyGrid::kOccupied : p <= fre ? OccupancyGrid::kFree : OccupancyGrid::kUnknown);
    }
  return g;
}

OccupancyGrid random_grid(unsigned seed, int rows, int cols, double p_occ, double p_unknown = 0.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  OccupancyGrid g = OccupancyGrid::filled(rows, cols, 0.1, Vector2d(-1.0, 2.0));
  for (auto& v : g.cells) {
    const double x = u(rng);
    v = x < p_occ ? OccupancyGrid::kOccupied : x < p_occ + p_unknown ? OccupancyGrid::kUnknown : OccupancyGrid::kFree;
  }
  return g;
}

// Cells covered by each box, counting overlaps.
std::vector<int> coverage(const OccupancyGrid& g, const BoxMatrix& boxes) {
  std::vector<int> cover(g.cells.size(), 0);
  for (Eigen::Index i = 0; i < boxes.rows(); ++i) {
    const int c0 = int(std::lround((boxes(i, 0) - g.origin.x()) / g.resolution));
    const int r0 = int(std::lround((boxes(i, 1) - g.origin.y()) / g.resolution));
    const int c1 = int(std::lround((boxes(i, 2) - g.origin.x()) / g.resolution));
    const int r1 = int(std::lround((boxes(i, 3) - g.origin.y()) / g.resolution));
    EXPECT_LT(c0, c1);
    EXPECT_LT(r0, r1);
    for (int r = r0; r < r1; ++r)
      for (int c = c0; c < c1; ++c)
        if (g.in_bounds(r, c)) ++cover[std::size_t(r) * g.cols + c];
  }
  return cover;
}

}  // namespace

TEST(OccupancyGrid, ValidateNamesTheField) {
  OccupancyGrid g = OccupancyGrid::filled(2, 3, 0.05, Vector2d::Zero());
  g.resolution = 0.0;
  EXPECT_INVALID(g.validate(), "resolution");
  g.resolution = std::nan("");
  EXPECT_INVALID(g.validate(), "resolution");
  g.resolution = 0.05;
  g.cells.pop_back();
  EXPECT_INVALID(g.validate(), "cells must hold rows*cols = 2*3 = 6 values, got 5");
  g.cells.push_back(42);
  EXPECT_INVALID(g.validate(), "got 42 at (row, col) = (1, 2)");
  g.cells.back() = 0;
  g.origin.x() = INFINITY;
  EXPECT_INVALID(g.validate(), "origin");
  EXPECT_INVALID(OccupancyGrid::filled(-1, 3, 0.05, Vector2d::Zero()), "rows");
  EXPECT_INVALID(OccupancyGrid::filled(1, 3, -0.05, Vector2d::Zero()), "resolution");
}

TEST(OccupancyGrid, CellArithmetic) {
  const OccupancyGrid g = OccupancyGrid::filled(4, 5, 0.5, Vector2d(-1.0, 2.0));
  EXPECT_EQ(g.cell_of(Vector2d(-1.0, 2.0)), Eigen::Vector2i(0, 0));
  EXPECT_EQ(g.cell_of(Vector2d(-0.01, 2.99)), Eigen::Vector2i(1, 1));
  EXPECT_EQ(g.cell_of(Vector2d(-1.01, 1.99)), Eigen::Vector2i(-1, -1));
  EXPECT_EQ(g.cell_of(Vector2d(1e300, -1e300)), Eigen::Vector2i(-(1 << 30), 1 << 30));
  EXPECT_INVALID(g.cell_of(Vector2d(NAN, 0.0)), "point must be finite");
  EXPECT_EIGEN_NEAR(g.cell_center(1, 2), Vector2d(0.25, 2.75), 1e-15);
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) EXPECT_EQ(g.cell_of(g.cell_center(r, c)), Eigen::Vector2i(r, c));
  OccupancyGrid u = g;
  u.set(1, 1, OccupancyGrid::kUnknown);
  u.set(2, 2, OccupancyGrid::kOccupied);
  EXPECT_TRUE(u.blocked(1, 1, true));
  EXPECT_FALSE(u.blocked(1, 1, false));
  EXPECT_TRUE(u.blocked(2, 2, false));
  EXPECT_FALSE(u.blocked(0, 0, true));
  EXPECT_TRUE(u.blocked(-1, 0, false));  // outside counts as blocked
  EXPECT_TRUE(u.blocked(0, 5, false));
}

class MergeRandom : public ::testing::TestWithParam<unsigned> {};

TEST_P(MergeRandom, BoxesAreDisjointAndCoverExactlyTheBlockedCells) {
  const OccupancyGrid g = random_grid(GetParam(), 23, 31, 0.35, 0.1);
  for (bool unk : {false, true}) {
    const BoxMatrix boxes = merge_occupied_boxes(g, unk);
    const std::vector<int> cover = coverage(g, boxes);
    for (int r = 0; r < g.rows; ++r)
      for (int c = 0; c < g.cols; ++c)
        ASSERT_EQ(cover[std::size_t(r) * g.cols + c], g.blocked(r, c, unk) ? 1 : 0) << "cell " << r << "," << c;
    const auto polys = merge_occupied_cells(g, unk);
    ASSERT_EQ(polys.size(), std::size_t(boxes.rows()));
    for (const auto& p : polys) {  // counter-clockwise: positive shoelace area
      double area = 0.0;
      for (int k = 0; k < 4; ++k)
        area += p.vertices(k, 0) * p.vertices((k + 1) % 4, 1) - p.vertices((k + 1) % 4, 0) * p.vertices(k, 1);
      EXPECT_GT(area, 0.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, MergeRandom, ::testing::Range(1u, 9u));

TEST(OccupancyGrid, MergeOnTheDepotMapIsExactAndCompact) {
  const OccupancyGrid g = read_trinary_pgm(HYPERSPRING_SCENARIO_DIR "/maps/depot/map.pgm", 0.05, Vector2d::Zero(),
                                           0.65, 0.25);
  ASSERT_EQ(g.rows, 307);
  ASSERT_EQ(g.cols, 604);
  const BoxMatrix boxes = merge_occupied_boxes(g);
  const std::vector<int> cover = coverage(g, boxes);
  int occupied = 0;
  for (std::size_t i = 0; i < g.cells.size(); ++i) {
    ASSERT_EQ(cover[i], g.cells[i] == OccupancyGrid::kOccupied ? 1 : 0);
    occupied += g.cells[i] == OccupancyGrid::kOccupied;
  }
  EXPECT_GT(occupied, 1000);
  EXPECT_LT(boxes.rows(), occupied / 3);
}

TEST(OccupancyGrid, BoundaryPointsOfABlock) {
  OccupancyGrid g = OccupancyGrid::filled(5, 5, 1.0, Vector2d::Zero());
  for (int r = 1; r <= 3; ++r)
    for (int c = 1; c <= 3; ++c) g.set(r, c, OccupancyGrid::kOccupied);
  const RowMatrixX2d pts = occupied_boundary_points(g);
  ASSERT_EQ(pts.rows(), 8);  // the ring; the centre (2.5, 2.5) sees no free cell
  for (Eigen::Index i = 0; i < pts.rows(); ++i) EXPECT_FALSE(pts(i, 0) == 2.5 && pts(i, 1) == 2.5);
  EXPECT_EIGEN_NEAR(pts.row(0), Eigen::RowVector2d(1.5, 1.5), 0.0);
  // A fully occupied grid has no boundary (nothing free to see it from).
  EXPECT_EQ(occupied_boundary_points(OccupancyGrid::filled(3, 3, 1.0, Vector2d::Zero(), 100)).rows(), 0);
}

TEST(OccupancyGrid, InflateSingleCellByKnownRadii) {
  OccupancyGrid g = OccupancyGrid::filled(9, 9, 0.05, Vector2d::Zero());
  g.set(4, 4, OccupancyGrid::kOccupied);
  auto count = [](const OccupancyGrid& x) {
    return std::count(x.cells.begin(), x.cells.end(), OccupancyGrid::kOccupied);
  };
  EXPECT_EQ(count(inflate(g, 0.0)), 1);
  EXPECT_EQ(count(inflate(g, 0.01)), 9);  // the 8 touching neighbours are at distance 0
  EXPECT_EQ(count(inflate(g, 0.05)), 9);  // next ring is exactly 0.05 away: not strictly closer
  const OccupancyGrid g6 = inflate(g, 0.06);
  EXPECT_EQ(count(g6), 21);  // 5×5 minus its 4 corners (gap √2·0.05 ≈ 0.0707)
  EXPECT_EQ(g6.at(4, 6), OccupancyGrid::kOccupied);
  EXPECT_EQ(g6.at(6, 5), OccupancyGrid::kOccupied);
  EXPECT_EQ(g6.at(6, 6), OccupancyGrid::kFree);
  EXPECT_INVALID(inflate(g, -0.1), "radius");
  EXPECT_INVALID(inflate(g, NAN), "radius");
}

TEST(OccupancyGrid, InflateMatchesBruteForce) {
  const OccupancyGrid g = random_grid(7, 30, 40, 0.03, 0.02);
  for (double radius : {0.0, 0.07, 0.15, 0.33}) {
    for (bool unk : {false, true}) {
      const OccupancyGrid fast = inflate(g, radius, unk);
      for (int r = 0; r < g.rows; ++r)
        for (int c = 0; c < g.cols; ++c) {
          bool near = g.blocked(r, c, unk);
          for (int sr = 0; sr < g.rows && !near; ++sr)
            for (int sc = 0; sc < g.cols && !near; ++sc) {
              if (!g.blocked(sr, sc, unk)) continue;
              const double gx = std::max(std::abs(sc - c) - 1, 0) * g.resolution;
              const double gy = std::max(std::abs(sr - r) - 1, 0) * g.resolution;
              near = std::hypot(gx, gy) < radius;
            }
          const std::int8_t expect = near ? OccupancyGrid::kOccupied : g.at(r, c);
          ASSERT_EQ(fast.at(r, c), expect) << "radius " << radius << " cell " << r << "," << c;
        }
    }
  }
}

TEST(OccupancyGrid, InflateOnTheDepotMapKeepsTheRadius) {
  const OccupancyGrid g = read_trinary_pgm(HYPERSPRING_SCENARIO_DIR "/maps/depot/map.pgm", 0.05, Vector2d::Zero(),
                                           0.65, 0.25);
  const OccupancyGrid big = inflate(g, 0.5);
  // Every free cell left is at least 0.5 m (as squares) from every occupied boundary cell.
  const RowMatrixX2d occ = occupied_boundary_points(g, true);
  int checked = 0;
  for (int r = 0; r < big.rows; r += 7)
    for (int c = 0; c < big.cols; c += 7) {
      if (big.blocked(r, c, true)) continue;
      const Vector2d p = big.cell_center(r, c);
      for (Eigen::Index i = 0; i < occ.rows(); ++i) {
        const double gx = std::max(std::abs(occ(i, 0) - p.x()) - g.resolution, 0.0);
        const double gy = std::max(std::abs(occ(i, 1) - p.y()) - g.resolution, 0.0);
        ASSERT_GE(std::hypot(gx, gy), 0.5 - 1e-12);
      }
      ++checked;
    }
  EXPECT_GT(checked, 100);
}

TEST(OccupancyGrid, SegmentFreeUsesTheSupercover) {
  OccupancyGrid g = OccupancyGrid::filled(10, 10, 1.0, Vector2d::Zero());
  g.set(5, 5, OccupancyGrid::kOccupied);
  EXPECT_TRUE(segment_free(g, Vector2d(0.5, 0.5), Vector2d(9.5, 0.5), false));
  EXPECT_FALSE(segment_free(g, Vector2d(0.5, 5.5), Vector2d(9.5, 5.5), false));
  // A diagonal that clips the blocked cell's corner: samples one cell apart along it,
  // (5.61, 6.29) and (6.31, 5.59), both miss the cell; the column walk does not.
  EXPECT_FALSE(segment_free(g, Vector2d(4.9, 7.0), Vector2d(7.0, 4.9), false));
  EXPECT_TRUE(segment_free(g, Vector2d(5.05, 7.0), Vector2d(7.0, 5.05), false));  // passes just outside
  EXPECT_FALSE(segment_free(g, Vector2d(4.99, 4.0), Vector2d(6.0, 5.01), false));
  EXPECT_TRUE(segment_free(g, Vector2d(4.5, 4.5), Vector2d(4.5, 0.5), false));
  // Steep and vertical segments.
  EXPECT_FALSE(segment_free(g, Vector2d(5.5, 0.5), Vector2d(5.5, 9.5), false));
  EXPECT_FALSE(segment_free(g, Vector2d(5.2, 0.5), Vector2d(5.7, 9.5), false));
  // Leaving the grid is not free.
  EXPECT_FALSE(segment_free(g, Vector2d(0.5, 0.5), Vector2d(-0.5, 0.5), false));
  EXPECT_INVALID(segment_free(g, Vector2d(NAN, 0.5), Vector2d(0.5, 0.5), false), "a must be finite");
}
