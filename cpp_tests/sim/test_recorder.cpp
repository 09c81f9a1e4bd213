// The recorder alone: rows, event flags, replan counts and the result hash.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/recorder.hpp"

namespace hs = hyperspring;
namespace hd = hyperspring::detail;

namespace {

hs::SimulationState sample(double t) {
  hs::SimulationState st;
  st.time = t;
  st.object_true = hs::Pose2(t, 2.0 * t, 0.1);
  st.object_believed = st.object_true;
  st.robot1_true = hs::Pose2(t - 0.75, 0.0, 0.0);
  st.clearance = 0.5 - t;
  st.joint_force = 10.0 * t;
  return st;
}

}  // namespace

TEST(Recorder, RowsBecomeTheTimeSeries) {
  hd::Recorder rec(4);
  for (int i = 0; i < 3; ++i) rec.record(sample(0.05 * i));
  const hs::SimulationResult r = rec.result();
  ASSERT_EQ(r.t.size(), 3);
  EXPECT_EQ(rec.rows(), 3u);
  EXPECT_DOUBLE_EQ(r.t[2], 0.1);
  EXPECT_DOUBLE_EQ(r.object_true(2, 1), 0.2);
  EXPECT_DOUBLE_EQ(r.robot1_true(1, 0), 0.05 - 0.75);
  EXPECT_DOUBLE_EQ(r.clearance[1], 0.45);
  EXPECT_DOUBLE_EQ(r.joint_force[2], 1.0);
}

TEST(Recorder, HashChangesWhenOneSampleChanges) {
  hd::Recorder a(3), b(3);
  for (int i = 0; i < 3; ++i) {
    hs::SimulationState s = sample(0.05 * i);
    a.record(s);
    if (i == 1) s.robot2_believed.z() = std::nextafter(0.0, 1.0);  // one bit of one sample
    b.record(s);
  }
  EXPECT_NE(a.result().hash(), b.result().hash());
  hd::Recorder c(3);
  for (int i = 0; i < 3; ++i) c.record(sample(0.05 * i));
  EXPECT_EQ(a.result().hash(), c.result().hash());
}

TEST(Recorder, EventsSetTheirFlagsAndChangeTheHash) {
  hd::Recorder rec(1);
  rec.record(sample(0.0));
  const std::uint64_t before = rec.result().hash();
  rec.add_event(hs::SimulationEvent{0.1, hs::EventKind::robot_collision, hs::Vector2d(1, 2), 1, -0.01});
  hs::SimulationResult r = rec.result();
  EXPECT_TRUE(r.robot_collided);
  EXPECT_TRUE(r.collided);
  EXPECT_FALSE(r.object_collided);
  EXPECT_NE(r.hash(), before);
  rec.add_event(hs::SimulationEvent{0.2, hs::EventKind::dropped, hs::Vector2d::Zero(), -1, 600.0});
  rec.add_event(hs::SimulationEvent{0.3, hs::EventKind::timeout, hs::Vector2d::Zero(), -1, 0.3});
  r = rec.result();
  EXPECT_TRUE(r.dropped);
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.stopped);
  EXPECT_EQ(r.events.size(), 3u);
}

TEST(Recorder, ReplansAreCountedAndWallTimeIsNotHashed) {
  hd::Recorder a(1), b(1);
  hs::ReplanRecord rec;
  rec.time = 1.0;
  rec.P = hs::RowMatrixX2d::Zero(2, 2);
  rec.Q = hs::RowMatrixX2d::Ones(2, 2);
  rec.theta = hs::VectorXd::Zero(2);
  rec.obstacle_points = 10;
  rec.wall_time = 0.003;
  a.add_replan(rec);
  rec.wall_time = 0.5;
  b.add_replan(rec);
  EXPECT_EQ(a.result().replans, 1);
  EXPECT_DOUBLE_EQ(a.result().optimizer_wall_time, 0.003);
  EXPECT_EQ(a.result().hash(), b.result().hash());
  rec.obstacle_points = 11;
  hd::Recorder c(1);
  c.add_replan(rec);
  EXPECT_NE(a.result().hash(), c.result().hash());
}

// memory bound: a run longer than kMaxSeriesRows control steps keeps every
// other row and then every 2nd step, so the series never exceeds the cap (row k is step 2^j·k).
TEST(Recorder, LongRunsAreDecimatedToTheRowCap) {
  const std::size_t cap = 1000;  // the default is kMaxSeriesRows; a small cap keeps the test light
  hd::Recorder rec(100'000'000, cap);  // the 1e8-step limit: reserves only `cap` rows
  const std::size_t steps = 2 * cap + 10;
  for (std::size_t i = 0; i < steps; ++i) rec.record(sample(static_cast<double>(i)));
  EXPECT_LE(rec.rows(), cap);
  EXPECT_GE(rec.rows(), cap / 2);
  const hs::SimulationResult r = rec.result();
  ASSERT_EQ(static_cast<std::size_t>(r.t.size()), rec.rows());
  for (Eigen::Index k = 0; k < r.t.size(); ++k) ASSERT_EQ(r.t[k], 4.0 * static_cast<double>(k));
  EXPECT_EQ(r.object_true(10, 1), 2.0 * 40.0);
}
