// The mover tracker in the closed loop (mover_tracking.hpp, docs/movers.md).
#include "sim/mover_tracking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hyperspring/formation.hpp"

namespace hyperspring::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

ScanPoints scan_points(const LaserScan& scan) {
  ScanPoints s;
  s.points = scan.points_world(scan.pose_believed);
  s.sensor = scan.pose_believed.head<2>();
  return s;
}

}  // namespace

MoverTracking::MoverTracking(const Scene& scene)
    : tracker_(scene.mover_tracking, scene.prior_obstacles(), scene.workspace.lower, scene.workspace.upper),
      s1_(scene.object.s1),
      cruise_speed_(scene.controller.cruise_speed) {}

void MoverTracking::update(double time, const std::array<Pose2, 2>& pose_believed,
                           const std::array<LaserScan, 2>& scans) {
  const Vector2d p1 = pose_believed[0].head<2>(), p2 = pose_believed[1].head<2>();
  const Vector2d centre = centre_from_support(p1, heading_vector(formation_heading(p1, p2)), s1_);
  if (centre_time_ >= 0.0 && time > centre_time_) velocity_ = (centre - centre_) / (time - centre_time_);
  centre_ = centre;
  centre_time_ = time;
  if (!tracker_.update(time, {scan_points(scans[0]), scan_points(scans[1])}).empty()) pending_ = true;
  for (const MoverTrack& t : tracker_.tracks()) {
    if (!t.moving) continue;
    const bool now = approaching(t);
    if (now && approaching_.insert(t.id).second) pending_ = true;
    if (!now) approaching_.erase(t.id);
  }
}

// Time to closest approach of the track to the object's centre, both at constant velocity.
bool MoverTracking::approaching(const MoverTrack& t) const {
  const MoverTrackingSettings& s = tracker_.settings();
  const Vector2d r = t.position() - centre_, w = t.velocity() - velocity_;
  const double w2 = w.squaredNorm();
  const double tca = w2 > 1e-9 ? std::max(0.0, -r.dot(w) / w2) : 0.0;
  return tca < s.approach_time && (r + tca * w).norm() < s.approach_distance + t.radius;
}

bool MoverTracking::step(double time, const std::array<Pose2, 2>& pose_true, const std::array<Pose2, 2>& pose_believed,
                         const Box2dWorld& world, LaserSensor& laser) {
  const MoverTrackingSettings& s = tracker_.settings();
  if (time - tracker_.last_time() >= 1.0 / s.rate - 1e-9) {
    const std::array<LaserScan, 2> scans{{laser.scan(world, 0, time, pose_true[0], pose_believed[0]),
                                          laser.scan(world, 1, time, pose_true[1], pose_believed[1])}};
    update(time, pose_believed, scans);
  }
  if (!pending_ || time - last_replan_ < s.retrigger_interval - 1e-9) return false;
  ++triggered_;
  return true;
}

void MoverTracking::filter(double time, const std::array<Pose2, 2>& pose_believed, std::array<LaserScan, 2>* scans,
                           Recorder& recorder) {
  if (time > tracker_.last_time()) update(time, pose_believed, *scans);
  last_replan_ = time;
  pending_ = false;
  const double margin = tracker_.settings().cluster_distance;
  for (LaserScan& scan : *scans) {
    const Pose2& pose = scan.pose_believed;
    for (Eigen::Index k = 0; k < scan.ranges.size(); ++k) {
      const double range = scan.ranges[k];
      if (!std::isfinite(range)) continue;
      const double a = pose.z() + scan.angle_min + static_cast<double>(k) * scan.angle_increment;
      const Vector2d q(pose.x() + range * std::cos(a), pose.y() + range * std::sin(a));
      if (tracker_.explained(q)) continue;
      for (const MoverTrack& t : tracker_.tracks())
        if (t.moving && (q - t.position()).norm() <= t.radius + margin) {
          scan.ranges[k] = std::numeric_limits<double>::quiet_NaN();
          break;
        }
    }
  }
  SimulationResult& res = recorder.summary();
  res.mover_tracks = tracker_.movers_seen();
  res.tracker_replans = triggered_;
}

Eigen::Index MoverTracking::predict(const RowMatrixX2d& P, const VectorXd& theta, double reach, RowMatrixX2d* points,
                                    Eigen::Index count) const {
  const MoverTrackingSettings& s = tracker_.settings();
  const Eigen::Index n = P.rows();
  std::vector<Vector2d> centres(static_cast<std::size_t>(n));
  std::vector<double> times(static_cast<std::size_t>(n), 0.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    centres[static_cast<std::size_t>(i)] = centre_from_support(P.row(i).transpose(), heading_vector(theta[i]), s1_);
    if (i > 0)
      times[static_cast<std::size_t>(i)] =
          times[static_cast<std::size_t>(i - 1)] + (P.row(i) - P.row(i - 1)).norm() / cruise_speed_;
  }
  for (const MoverTrack& t : tracker_.tracks()) {
    if (!t.moving) continue;
    Vector2d last(std::numeric_limits<double>::infinity(), 0.0);
    for (Eigen::Index i = 0; i < n && times[static_cast<std::size_t>(i)] <= s.horizon; ++i) {
      const double dt = tracker_.last_time() - t.time + times[static_cast<std::size_t>(i)];
      const Vector2d c = t.predict(dt);
      const double grow = std::min(s.max_inflation, s.inflation_sigmas * t.position_std(dt, s.acceleration_std));
      const double radius = t.radius + grow;
      if ((c - centres[static_cast<std::size_t>(i)]).norm() > reach + radius) continue;
      if ((c - last).norm() < 0.5 * t.radius) continue;  // nearly the disc added for the pose before
      last = c;
      const int k = std::clamp(static_cast<int>(std::ceil(2.0 * kPi * radius / 0.1)), 8, 32);
      if (points->rows() < count + k) points->conservativeResize(count + k + 64, 2);
      for (int j = 0; j < k; ++j) {
        const double a = 2.0 * kPi * j / k;
        points->row(count++) << c.x() + radius * std::cos(a), c.y() + radius * std::sin(a);
      }
    }
  }
  return count;
}

}  // namespace hyperspring::detail
