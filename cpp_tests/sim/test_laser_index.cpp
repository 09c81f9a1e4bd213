// The laser's static-obstacle index: its walk names every box a segment crosses, and a cast
// through it equals Box2D's own tree walk bit for bit (random, grazing, corner and inside rays,
// abutting and overlapping obstacles, movers, obstacles added later).
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <random>
#include <set>
#include <vector>

#include "sim/box2d_world.hpp"
#include "sim/laser_index.hpp"
#include "sim/segment_grid.hpp"
#include "sim/sim_test_utils.hpp"

namespace hs = hyperspring;
namespace hd = hyperspring::detail;

namespace {

// Does the segment a→b meet the box (slab test, closed)?
bool segment_meets(const hs::Vector2d& a, const hs::Vector2d& b, const hd::SegmentGrid::Box& box) {
  double s0 = 0.0, s1 = 1.0;
  const hs::Vector2d d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < box.lo[k] || a[k] > box.hi[k]) return false;
      continue;
    }
    double u = (box.lo[k] - a[k]) / d[k], v = (box.hi[k] - a[k]) / d[k];
    if (u > v) std::swap(u, v);
    s0 = std::max(s0, u);
    s1 = std::min(s1, v);
  }
  return s0 <= s1;
}

// A map-like world: a wall of abutting 5 cm cells, boxes overlapping with shared face lines,
// rotated boxes, a 12-gon (split into fan pieces), circles, and a disc and a box mover.
hd::WorldConfig cluttered() {
  hd::WorldConfig cfg;
  auto& polys = cfg.obstacles.polygons;
  for (int i = 0; i < 80; ++i) polys.push_back(hs::testing::axis_box(-3.0 + 0.05 * i, 2.0, -2.95 + 0.05 * i, 2.05));
  polys.push_back(hs::testing::axis_box(1.0, -2.0, 2.0, -1.5));
  polys.push_back(hs::testing::axis_box(1.5, -2.0, 2.5, -1.5));  // same faces at y = -2 and -1.5
  polys.push_back(hs::testing::axis_box(2.5, -2.0, 3.0, -1.0));  // touches the previous at x = 2.5
  polys.push_back(hs::make_box(hs::Vector2d(-2.0, -2.0), 0.8, 0.3, 0.7));
  polys.push_back(hs::make_box(hs::Vector2d(3.0, 2.5), 1.2, 0.4, -0.3));
  hs::ConvexPolygon gon;
  gon.vertices.resize(12, 2);
  for (int k = 0; k < 12; ++k)
    gon.vertices.row(k) << 0.5 * std::cos(hs::kTwoPi * k / 12.0) - 1.0, 0.5 * std::sin(hs::kTwoPi * k / 12.0) + 0.5;
  polys.push_back(gon);
  cfg.obstacles.circles = {hs::Circle{hs::Vector2d(2.0, 0.8), 0.3}, hs::Circle{hs::Vector2d(2.3, 0.8), 0.3}};
  hd::MoverShape person;
  person.pose = hs::Pose2(-1.5, -0.8, 0.0);
  hd::MoverShape cart;
  cart.disc = false;
  cart.pose = hs::Pose2(0.5, 1.2, 0.4);
  cfg.movers = {person, cart};
  cfg.object_pose = hs::Pose2(0.0, -0.2, 0.0);
  return cfg;
}

// Interesting origins and targets: every obstacle vertex, circle tangents and random points.
std::vector<hs::Vector2d> landmarks(const hd::WorldConfig& cfg) {
  std::vector<hs::Vector2d> out;
  for (const hs::ConvexPolygon& p : cfg.obstacles.polygons)
    for (Eigen::Index i = 0; i < p.vertices.rows(); ++i) out.push_back(p.vertices.row(i).transpose());
  for (const hs::Circle& c : cfg.obstacles.circles) {
    out.push_back(c.center + hs::Vector2d(0.0, c.radius));
    out.push_back(c.center - hs::Vector2d(c.radius, 0.0));
  }
  return out;
}

// Casts `n` rays of each kind; every answer must equal the tree walk's exactly.
void expect_same_as_tree(const hd::Box2dWorld& world, const std::vector<hs::Vector2d>& marks, int n,
                         std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-4.0, 4.0), ang(-hs::kPi, hs::kPi);
  std::uniform_int_distribution<std::size_t> pick(0, marks.size() - 1);
  for (int i = 0; i < n; ++i) {
    hs::Vector2d o(pos(rng), pos(rng)), d;
    switch (i % 4) {
      case 0: {  // random
        const double a = ang(rng);
        d = hs::Vector2d(std::cos(a), std::sin(a));
        break;
      }
      case 1: d = (marks[pick(rng)] - o).normalized(); break;                    // at a vertex
      case 2: o = marks[pick(rng)]; d = (marks[pick(rng)] - o).normalized(); break;  // vertex to vertex
      default: d = hs::Vector2d(i % 8 < 4 ? 1.0 : 0.0, i % 8 < 4 ? 0.0 : 1.0);  // axis-aligned: along faces
               o = hs::Vector2d(std::round(pos(rng) * 20.0) / 20.0, std::round(pos(rng) * 20.0) / 20.0);
    }
    if (!d.allFinite()) continue;
    for (const double range : {4.0, 0.3, 12.0}) {
      const double fast = world.ray_cast(o, d, range), tree = world.ray_cast_tree(o, d, range);
      ASSERT_EQ(std::isinf(fast), std::isinf(tree)) << i << " o " << o.transpose() << " d " << d.transpose();
      if (!std::isinf(fast)) {
        ASSERT_EQ(fast, tree) << std::setprecision(17) << fast << " vs " << tree << " range " << range << " case " << i
                              << " o " << o.transpose() << " d " << d.transpose();
      }
    }
  }
}

}  // namespace

TEST(SegmentGrid, WalkNamesEveryCrossedBoxOnceInOrderOfEntry) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> pos(-5.0, 5.0), size(0.01, 1.5);
  std::vector<hd::SegmentGrid::Box> boxes;
  for (int i = 0; i < 300; ++i) {
    hd::SegmentGrid::Box b;
    b.lo = hs::Vector2d(pos(rng), pos(rng));
    b.hi = b.lo + hs::Vector2d(size(rng), size(rng));
    boxes.push_back(b);
  }
  hd::SegmentGrid grid;
  grid.build(boxes, 0.4);
  for (int i = 0; i < 2000; ++i) {
    hs::Vector2d a(pos(rng) * 1.5, pos(rng) * 1.5), b(pos(rng) * 1.5, pos(rng) * 1.5);
    if (i % 5 == 0) b = hs::Vector2d(a.x(), b.y());  // vertical
    if (i % 7 == 0) a = boxes[static_cast<std::size_t>(i) % boxes.size()].lo;  // from a corner
    std::set<std::size_t> named;
    double last = -1.0;
    grid.walk(a, b, [&](double s) { EXPECT_GE(s, last - 1e-12); last = s; return true; },
              [&](std::size_t k) { EXPECT_TRUE(named.insert(k).second) << "box " << k << " named twice"; });
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      // Boxes the segment crosses by more than rounding must be named.
      hd::SegmentGrid::Box shrunk{boxes[k].lo.array() + 1e-9, boxes[k].hi.array() - 1e-9};
      if (segment_meets(a, b, shrunk)) {
        EXPECT_TRUE(named.count(k)) << "segment " << i << " missed box " << k;
      }
    }
  }
  hd::SegmentGrid empty;
  empty.build({}, 1.0);
  int calls = 0;
  empty.walk(hs::Vector2d(0, 0), hs::Vector2d(1, 1), [&](double) { ++calls; return true; }, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(SegmentGrid, CapsTheCellCountWithLargerCells) {
  std::vector<hd::SegmentGrid::Box> boxes{{hs::Vector2d(0, 0), hs::Vector2d(0.1, 0.1)},
                                          {hs::Vector2d(999.0, 999.0), hs::Vector2d(1000.0, 1000.0)}};
  hd::SegmentGrid grid;
  grid.build(boxes, 0.01, 1000);
  EXPECT_GE(grid.cell_size(), 1000.0 / 31.0);
  std::set<std::size_t> named;
  grid.walk(hs::Vector2d(-1, -1), hs::Vector2d(1001, 1001), [](double) { return true; },
            [&](std::size_t k) { named.insert(k); });
  EXPECT_EQ(named, (std::set<std::size_t>{0, 1}));
}

TEST(LaserIndex, CastsEqualBox2dsTreeWalkBitForBit) {
  const hd::WorldConfig cfg = cluttered();
  ASSERT_GE(cfg.obstacles.polygons.size(), hd::LaserIndex::kWorthFrom);  // the index, not the tree alone
  hd::Box2dWorld world(cfg);
  std::vector<hs::Vector2d> marks = landmarks(cfg);
  std::mt19937_64 rng(11);
  expect_same_as_tree(world, marks, 20000, rng);
  const std::array<std::size_t, 2> counts = world.ray_cast_counts();
  // The index answers most casts itself, although half of these beams aim at a vertex on purpose
  // (those the tree settles).
  EXPECT_GT(counts[0], counts[1]) << counts[0] << " answered, " << counts[1] << " deferred";

  // Movers moved, and an obstacle that appears: still the tree's answers.
  for (int k = 0; k < 30; ++k) {
    world.move_mover(0, hs::Pose2(-1.5 + 0.05 * k, -0.8 + 0.02 * k, 0.0), 0.05);
    world.move_mover(1, hs::Pose2(0.5, 1.2 - 0.03 * k, 0.4 + 0.05 * k), 0.05);
    world.step(0.05, 8, 3);
  }
  world.add_circle(hs::Circle{hs::Vector2d(0.0, 3.0), 0.4});
  marks.push_back(hs::Vector2d(0.0, 3.4));
  expect_same_as_tree(world, marks, 8000, rng);
  EXPECT_EQ(world.ray_cast(hs::Vector2d(0.0, 2.3), hs::Vector2d(0.0, 1.0), 4.0),
            world.ray_cast_tree(hs::Vector2d(0.0, 2.3), hs::Vector2d(0.0, 1.0), 4.0));
  EXPECT_NEAR(world.ray_cast(hs::Vector2d(0.0, 2.3), hs::Vector2d(0.0, 1.0), 4.0), 0.3, 1e-9);  // the new circle
}

TEST(LaserIndex, FarFromTheOriginAndWithoutObstacles) {
  hd::WorldConfig cfg = cluttered();
  const hs::Vector2d shift(5.0e5, -2.0e5);  // re-centred world (float32 around the start)
  for (hs::ConvexPolygon& p : cfg.obstacles.polygons) p.vertices.rowwise() += shift.transpose();
  for (hs::Circle& c : cfg.obstacles.circles) c.center += shift;
  for (hd::MoverShape& m : cfg.movers) m.pose.head<2>() += shift;
  cfg.object_pose.head<2>() += shift;
  const hd::Box2dWorld world(cfg);
  std::vector<hs::Vector2d> marks = landmarks(cfg);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ang(-hs::kPi, hs::kPi);
  for (int i = 0; i < 4000; ++i) {
    const hs::Vector2d o = marks[static_cast<std::size_t>(i) % marks.size()] + hs::Vector2d(0.3, -0.2);
    const double a = ang(rng);
    const hs::Vector2d d(std::cos(a), std::sin(a));
    ASSERT_EQ(world.ray_cast(o, d, 4.0), world.ray_cast_tree(o, d, 4.0)) << i;
  }
  hd::WorldConfig bare;
  const hd::Box2dWorld none(bare);
  EXPECT_EQ(none.ray_cast(hs::Vector2d(1.0, 1.0), hs::Vector2d(1.0, 0.0), 4.0), std::numeric_limits<double>::infinity());
}
