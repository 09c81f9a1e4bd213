// The odometry part alone: the two robots' drift streams and their statistics.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/odometry.hpp"
#include "sim/random_streams.hpp"

namespace hs = hyperspring;
namespace hd = hyperspring::detail;

TEST(RandomStreams, StreamsAreDistinctAndUniformsInRange) {
  EXPECT_NE(hd::stream_seed(0, hd::Stream::laser_robot1), hd::stream_seed(0, hd::Stream::laser_robot2));
  EXPECT_NE(hd::stream_seed(0, hd::Stream::drift_robot1), hd::stream_seed(1, hd::Stream::drift_robot1));
  std::mt19937_64 rng(hd::stream_seed(7, hd::Stream::external_scan));
  double sum = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double u = hd::uniform01(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const double z = hd::standard_normal(rng);
    sum += z;
    sum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);       // 4 standard errors
  EXPECT_NEAR(sum2 / n, 1.0, 0.04);
}

TEST(Odometry, EachRobotHasItsOwnStreamFromTheSeed) {
  hs::LocalizationSettings loc;
  loc.drift_xy = 0.05;
  loc.drift_theta = 0.02;
  hd::Odometry odo(loc, 42);
  hs::OdometryDrift d1(loc, hd::stream_seed(42, hd::Stream::drift_robot1));
  hs::OdometryDrift d2(loc, hd::stream_seed(42, hd::Stream::drift_robot2));
  for (int k = 0; k < 5; ++k) {
    odo.advance({{0.1, 0.2}});
    d1.advance(0.1);
    d2.advance(0.2);
  }
  EXPECT_EQ(odo.error(0), d1.error());  // bit for bit
  EXPECT_EQ(odo.error(1), d2.error());
  EXPECT_NE(odo.error(0), odo.error(1));
  const hs::Pose2 truth(1.0, 2.0, 0.5);
  EXPECT_EQ(odo.believed(1, truth), truth + d2.error());
}

TEST(Odometry, AStandingRobotDrawsNothing) {
  hs::LocalizationSettings loc;
  loc.drift_xy = 0.05;
  hd::Odometry a(loc, 3), b(loc, 3);
  a.advance({{0.0, 0.3}});  // robot 1 stands: its stream must not move
  a.advance({{0.3, 0.0}});
  b.advance({{0.3, 0.0}});
  EXPECT_EQ(a.error(0), b.error(0));
  EXPECT_GT(a.error(1).norm(), 0.0);
  EXPECT_EQ(b.error(1), hs::Pose2::Zero());
}

TEST(Odometry, IncrementStatisticsMatchSigmaSqrtDistance) {
  hs::LocalizationSettings loc;
  loc.drift_xy = 0.03;
  loc.drift_theta = 0.015;
  hs::OdometryDrift d(loc, 11);
  const double delta = 0.04;  // one control period at 0.8 m/s
  const int n = 20000;
  hs::Pose2 prev = hs::Pose2::Zero(), sum2 = hs::Pose2::Zero();
  for (int i = 0; i < n; ++i) {
    const hs::Pose2 e = d.advance(delta);
    sum2 += (e - prev).cwiseAbs2();
    prev = e;
  }
  const hs::Pose2 sigma = (sum2 / (n * delta)).cwiseSqrt();
  // Relative standard error of a standard deviation from n samples: 1/sqrt(2n) = 0.5 %.
  EXPECT_NEAR(sigma.x(), loc.drift_xy, 0.03 * loc.drift_xy);
  EXPECT_NEAR(sigma.y(), loc.drift_xy, 0.03 * loc.drift_xy);
  EXPECT_NEAR(sigma.z(), loc.drift_theta, 0.03 * loc.drift_theta);
}
