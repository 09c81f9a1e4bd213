// The mover tracker (docs/movers.md, "Tracking and prediction") on synthetic scans: ray casts of
// discs and boxes from two sensors with seeded range noise. A disc at constant velocity is
// tracked with a small velocity error, two crossing people keep their ids, a standing unmapped
// pallet is a static track and never a mover, and the prior map's obstacles give no track.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sim/mover_tracker.hpp"

namespace hyperspring::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Disc {
  Vector2d centre;
  double radius;
};
struct Box {
  Vector2d lo, hi;
};

/// First hit of the ray o + r·d (|d| = 1) with a disc or an axis-aligned box; +inf for none.
double cast(const Vector2d& o, const Vector2d& d, const std::vector<Disc>& discs, const std::vector<Box>& boxes) {
  double best = std::numeric_limits<double>::infinity();
  for (const Disc& c : discs) {
    const Vector2d m = o - c.centre;
    const double b = m.dot(d), q = m.squaredNorm() - c.radius * c.radius, disc = b * b - q;
    if (disc < 0.0) continue;
    const double r = -b - std::sqrt(disc);
    if (r > 0.0) best = std::min(best, r);
  }
  for (const Box& bx : boxes) {
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 2; ++k) {
      if (std::abs(d[k]) < 1e-12) {
        if (o[k] < bx.lo[k] || o[k] > bx.hi[k]) t0 = t1 + 1.0;
        continue;
      }
      double a = (bx.lo[k] - o[k]) / d[k], b = (bx.hi[k] - o[k]) / d[k];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    if (t0 <= t1 && t0 > 0.0) best = std::min(best, t0);
  }
  return best;
}

/// A 720-beam scan from `sensor` with 1 cm range noise (returns beyond 15 m dropped).
ScanPoints scan(const Vector2d& sensor, const std::vector<Disc>& discs, const std::vector<Box>& boxes,
                std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Vector2d> pts;
  for (int k = 0; k < 720; ++k) {
    const double a = -kPi + 2.0 * kPi * k / 720.0;
    const Vector2d d(std::cos(a), std::sin(a));
    const double r = cast(sensor, d, discs, boxes);
    if (r < 15.0) pts.push_back(sensor + (r + noise(rng)) * d);
  }
  ScanPoints s;
  s.sensor = sensor;
  s.points.resize(static_cast<Eigen::Index>(pts.size()), 2);
  for (std::size_t i = 0; i < pts.size(); ++i) s.points.row(static_cast<Eigen::Index>(i)) = pts[i].transpose();
  return s;
}

const MoverTrack* find(const MoverTracker& tracker, int id) {
  for (const MoverTrack& t : tracker.tracks())
    if (t.id == id) return &t;
  return nullptr;
}

const Vector2d kLower(-1.0, -6.0), kUpper(12.0, 6.0);
const std::vector<Vector2d> kSensors{Vector2d(0.0, -3.0), Vector2d(9.0, 3.0)};

TEST(MoverTracker, DiscAtConstantVelocityIsTrackedWithSmallVelocityError) {
  MoverTracker tracker(MoverTrackingSettings{}, Obstacles{}, kLower, kUpper);
  std::mt19937_64 rng(7);
  const Vector2d start(2.0, -1.0), v(1.0, 0.4);
  for (int k = 0; k <= 40; ++k) {  // 4 s at 10 Hz
    const double t = 0.1 * k;
    const std::vector<Disc> discs{{start + t * v, 0.25}};
    tracker.update(t, {scan(kSensors[0], discs, {}, rng), scan(kSensors[1], discs, {}, rng)});
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const MoverTrack& tr = tracker.tracks()[0];
  EXPECT_TRUE(tr.moving);
  EXPECT_EQ(tracker.movers_seen(), 1);
  EXPECT_LT((tr.velocity() - v).norm(), 0.1) << tr.velocity().transpose();
  EXPECT_LT((tr.position() - (start + 4.0 * v)).norm(), 0.15) << tr.position().transpose();
  EXPECT_NEAR(tr.radius, 0.25, 0.1);
  // Predicted 1 s ahead: where the disc will be, the uncertainty growing with the horizon.
  EXPECT_LT((tr.predict(1.0) - (start + 5.0 * v)).norm(), 0.25);
  EXPECT_GT(tr.position_std(1.0, 1.5), tr.position_std(0.0, 1.5));
}

TEST(MoverTracker, TwoCrossingPeopleKeepTheirIds) {
  // A filter that allows 1.5 m/s² keeps both ids through the crossing; with the default 1.0 m/s²
  // (chosen for tighter predictions) B's track is dropped there and reborn (docs/movers.md, Known limits).
  MoverTrackingSettings settings;
  settings.acceleration_std = 1.5;
  MoverTracker tracker(settings, Obstacles{}, kLower, kUpper);
  std::mt19937_64 rng(11);
  // A walks up x = 5; B walks right along y = 0 and passes the crossing 0.8 s after A.
  const Vector2d a0(5.0, -2.5), va(0.0, 1.0), b0(1.7, 0.0), vb(1.0, 0.0);
  int id_a = 0, id_b = 0;
  for (int k = 0; k <= 55; ++k) {
    const double t = 0.1 * k;
    const std::vector<Disc> discs{{a0 + t * va, 0.25}, {b0 + t * vb, 0.25}};
    tracker.update(t, {scan(kSensors[0], discs, {}, rng), scan(kSensors[1], discs, {}, rng)});
    if (k == 15) {  // both tracked before the crossing: remember who is who
      for (const MoverTrack& tr : tracker.tracks()) {
        if ((tr.position() - (a0 + t * va)).norm() < 0.3) id_a = tr.id;
        if ((tr.position() - (b0 + t * vb)).norm() < 0.3) id_b = tr.id;
      }
      ASSERT_NE(id_a, 0);
      ASSERT_NE(id_b, 0);
      ASSERT_NE(id_a, id_b);
    }
  }
  const MoverTrack* a = find(tracker, id_a);
  const MoverTrack* b = find(tracker, id_b);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_LT((a->position() - (a0 + 5.5 * va)).norm(), 0.3);
  EXPECT_LT((b->position() - (b0 + 5.5 * vb)).norm(), 0.3);
  EXPECT_LT((a->velocity() - va).norm(), 0.3);
  EXPECT_LT((b->velocity() - vb).norm(), 0.3);
  EXPECT_EQ(tracker.movers_seen(), 2);
}

TEST(MoverTracker, StaticUnmappedPalletIsNotAMoverAndTheMapGivesNoTrack) {
  Obstacles prior;
  prior.polygons.push_back(make_box(Vector2d(7.0, -1.5), 1.0, 1.0));  // mapped: explained
  MoverTracker tracker(MoverTrackingSettings{}, prior, kLower, kUpper);
  std::mt19937_64 rng(3);
  const std::vector<Box> boxes{{Vector2d(3.6, 0.6), Vector2d(4.4, 1.4)}, {Vector2d(6.5, -2.0), Vector2d(7.5, -1.0)}};
  const Vector2d start(1.0, -2.0), v(0.8, 0.0);
  for (int k = 0; k <= 50; ++k) {
    const double t = 0.1 * k;
    const std::vector<Disc> discs{{start + t * v, 0.25}};
    tracker.update(t, {scan(kSensors[0], discs, boxes, rng), scan(kSensors[1], discs, boxes, rng)});
  }
  int movers = 0, statics = 0;
  for (const MoverTrack& tr : tracker.tracks()) {
    EXPECT_GT((tr.position() - Vector2d(7.0, -1.5)).norm(), 1.0) << "a track on the mapped box";
    if (tr.moving) {
      ++movers;
      EXPECT_LT((tr.position() - (start + 5.0 * v)).norm(), 0.3);
    } else if (tr.confirmed) {
      ++statics;
      EXPECT_LT((tr.position() - Vector2d(4.0, 1.0)).norm(), 0.4);
      EXPECT_LT(tr.velocity().norm(), 0.1);
    }
  }
  EXPECT_EQ(movers, 1);
  EXPECT_EQ(statics, 1);
  EXPECT_EQ(tracker.movers_seen(), 1);
  EXPECT_TRUE(tracker.explained(Vector2d(6.45, -1.5)));
  EXPECT_FALSE(tracker.explained(Vector2d(4.0, 0.55)));
}

}  // namespace
}  // namespace hyperspring::detail
