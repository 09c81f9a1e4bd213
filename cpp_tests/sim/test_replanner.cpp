// The replanner's parts alone: locating the robot, the remaining path, culling and thinning.
#include <gtest/gtest.h>

#include <limits>

#include "hyperspring/geometry/formation_certificate.hpp"
#include "sim/replanner.hpp"

namespace hs = hyperspring;
namespace hd = hyperspring::detail;

namespace {

hs::Scene straight_scene() {
  hs::Scene s;
  s.workspace.walls = false;
  s.start = hs::Pose2(0.0, 0.0, 0.0);
  s.goal = hs::Pose2(5.8, 0.0, 0.0);
  s.path_points = 30;  // 0.2 m apart
  return s;
}

hd::PathTracker tracker_on(const hs::Scene& s, const hs::PreplannedPath& pre) {
  hd::PathTracker t(s, 0.05);
  hs::VectorXd idx(pre.P.rows());
  for (Eigen::Index i = 0; i < idx.size(); ++i) idx[i] = static_cast<double>(i);
  t.set_path(pre.object_poses, pre.P, pre.Q, idx);
  return t;
}

}  // namespace

TEST(Replanner, PreplannedArcInterpolatesAndClamps) {
  hs::VectorXd arc(3);
  arc << 0.0, 1.0, 3.0;
  EXPECT_EQ(hd::preplanned_arc(arc, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(hd::preplanned_arc(arc, 1.5), 2.0);
  EXPECT_EQ(hd::preplanned_arc(arc, 7.0), 3.0);
}

TEST(Replanner, RemainingPathStartsAtTheBelievedPoseWithPreplannedRestLengths) {
  const hs::Scene s = straight_scene();
  const hs::PreplannedPath pre = s.preplanned_path();
  const hd::Replanner rp(s, pre);
  const hd::PathTracker t = tracker_on(s, pre);
  const hs::Pose2 r1b(-0.75 + 0.1, 0.02, 0.0), r2b(0.75 + 0.1, 0.02, 0.0);
  const double s_robot = hd::Replanner::locate(t, r1b.head<2>());
  EXPECT_NEAR(s_robot, 0.5, 1e-9);  // 0.1 m into the first 0.2 m segment
  const hd::RemainingPath path = rp.remaining_path(t, s_robot, r1b, r2b);
  ASSERT_EQ(path.P.rows(), 1 + (30 - 1));  // the believed pose, then points 1 … 29
  EXPECT_EQ(path.P.row(0), r1b.head<2>().transpose());
  EXPECT_NEAR(path.pre_index[0], 0.5, 1e-9);
  EXPECT_NEAR(path.l0p[0], 0.1, 1e-9);  // half a preplanned segment to point 1
  EXPECT_NEAR(path.l0p.sum(), 5.8 - 0.1, 1e-9);
  EXPECT_NEAR(path.l0q.sum(), 5.8 - 0.1, 1e-9);
}

TEST(Replanner, GatherCullsFarReturnsAndThinsPerCell) {
  hs::Scene s = straight_scene();
  s.controller.point_spacing = 0.1;
  const hs::PreplannedPath pre = s.preplanned_path();
  hd::Replanner rp(s, pre);
  const hd::PathTracker t = tracker_on(s, pre);
  const hd::RemainingPath path = rp.remaining_path(t, 0.0, hs::Pose2(-0.75, 0, 0), hs::Pose2(0.75, 0, 0));
  hs::LaserScan scan;
  scan.angle_min = hs::kPi / 2 - 1e-5;  // beams (almost) straight up from the sensor at the origin
  scan.angle_increment = 1e-6;
  scan.pose_believed = hs::Pose2(0.0, 0.0, 0.0);
  scan.ranges.resize(4);
  const double far = rp.cull_radius() + 1.0;
  const double inf = std::numeric_limits<double>::infinity();
  scan.ranges << 1.05, 1.05 + 1e-4, far, inf;  // two in one cell, one beyond reach, one no return
  rp.gather(scan, path);
  EXPECT_EQ(rp.points(), 1);
}

// docs/method.md, "When nothing certifies": where a path first stops being clear of the scan.
TEST(Replanner, FirstUnclearParameterFindsWhereThePathFirstTouchesTheScan) {
  // Object L = 2, H = 0.4 centred on x = 0 … 5.8 (0.2 m apart), discs r = 0.2 at ±0.75;
  // a line of sensed points across the path at x = 3.5: the front (x + 1) reaches it at x = 2.5.
  const int n = 30;
  hs::PoseMatrix poses(n, 3);
  for (int i = 0; i < n; ++i) poses.row(i) << 0.2 * i, 0.0, 0.0;
  hs::Obstacles wall;
  wall.points.resize(41, 2);
  for (int k = 0; k < 41; ++k) wall.points.row(k) << 3.5, -1.0 + 0.05 * k;
  hs::CertificateSettings cs;
  cs.corner_tolerance = 0.01;
  const double u = hd::first_unclear_parameter(poses, 2.0, 0.4, -0.75, 0.75, 0.2, wall, cs, 0.02);
  EXPECT_GT(u, 12.0);   // x = 2.4: still 0.1 m clear
  EXPECT_LE(u, 12.5);   // x = 2.5: touching
  // Clear up to u (its step's start), not clear over the step after it.
  const hs::PoseMatrix up_to = poses.topRows(12);
  EXPECT_GT(hs::certify_formation(up_to, 2.0, 0.4, -0.75, 0.75, 0.2, wall, cs).clearance_lower_bound, 0.0);
  hs::PoseMatrix past(2, 3);
  past.row(0) << 0.2 * u, 0.0, 0.0;
  past.row(1) << 0.2 * u + 0.02, 0.0, 0.0;
  EXPECT_LE(hs::certify_formation(past, 2.0, 0.4, -0.75, 0.75, 0.2, wall, cs).clearance_lower_bound, 0.0);
  // Nothing in the way: +inf; already touching at the start: 0.
  hs::Obstacles none;
  none.points.resize(0, 2);
  EXPECT_EQ(hd::first_unclear_parameter(poses, 2.0, 0.4, -0.75, 0.75, 0.2, none, cs, 0.02),
            std::numeric_limits<double>::infinity());
  hs::Obstacles at_start;
  at_start.points.resize(1, 2);
  at_start.points << 0.9, 0.0;
  EXPECT_EQ(hd::first_unclear_parameter(poses, 2.0, 0.4, -0.75, 0.75, 0.2, at_start, cs, 0.02), 0.0);
}
