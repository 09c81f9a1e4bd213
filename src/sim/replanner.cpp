// The replanner: remaining path, scan points, optimiser call, splice.
#include "sim/replanner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "hyperspring/formation.hpp"
#include "hyperspring/geometry/formation_certificate.hpp"
#include "geometry/geometry_kernel.hpp"
#include "hyperspring/planning/se2_planner.hpp"
#include "hyperspring/sim/feasibility.hpp"
#include "planning/se2_clearance.hpp"

namespace hyperspring::detail {

namespace {

/// Distance [m] from p to the segment a→b (len2 = |b − a|²); *f gets the nearest point's fraction in [0, 1].
double segment_distance(const Vector2d& a, const Vector2d& b, double len2, const Vector2d& p, double* f) {
  *f = len2 > 0.0 ? std::clamp((p - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
  return (a + *f * (b - a) - p).norm();
}

}  // namespace

double preplanned_arc(const VectorXd& arc, double x) {
  const Eigen::Index n = arc.size();
  if (x <= 0.0) return 0.0;
  if (x >= static_cast<double>(n - 1)) return arc[n - 1];
  const Eigen::Index j = static_cast<Eigen::Index>(std::floor(x));
  return arc[j] + (x - static_cast<double>(j)) * (arc[j + 1] - arc[j]);
}

double first_unclear_parameter(const PoseMatrix& poses, double L, double H, double s1, double s2, double robot_radius,
                               const Obstacles& sensed, const CertificateSettings& cs, double step) {
  auto clear = [&](const PoseMatrix& two) {
    return certify_formation(two, L, H, s1, s2, robot_radius, sensed, cs).clearance_lower_bound > 0.0;
  };
  const Eigen::Index n = poses.rows();
  if (n == 0) return std::numeric_limits<double>::infinity();
  if (!clear(poses.topRows(1))) return 0.0;
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    if (clear(poses.middleRows(i, 2))) continue;
    // The largest motion of the object's far points over the segment bounds the steps.
    const Pose2 a = poses.row(i).transpose(), b = poses.row(i + 1).transpose();
    const double motion = (b.head<2>() - a.head<2>()).norm() + 0.5 * std::hypot(L, H) * std::abs(b.z() - a.z());
    const int k = std::max(1, static_cast<int>(std::ceil(motion / step)));
    PoseMatrix two(2, 3);
    for (int q = 0; q < k; ++q) {
      two.row(0) = (a + (b - a) * (static_cast<double>(q) / k)).transpose();
      two.row(1) = (a + (b - a) * (static_cast<double>(q + 1) / k)).transpose();
      if (!clear(two)) return static_cast<double>(i) + static_cast<double>(q) / k;
    }
    // Every step clears: only the whole segment's looser bound was ≤ 0; go on.
  }
  return std::numeric_limits<double>::infinity();
}

Replanner::Replanner(const Scene& scene, const PreplannedPath& preplanned)
    : scene_(&scene),
      every_replan_(scene.replanning.every_replan),
      s1_(scene.object.s1),
      s2_(scene.object.s2),
      L_(scene.object.length),
      H_(scene.object.width),
      adaptive_(scene.optimizer.adaptive),
      controller_(scene.controller),
      pre_(preplanned) {
  const HyperellipticPotential potential(scene.potential_params());
  OptimizerSettings settings = scene.optimizer;
  settings.adaptive.robot_radius = scene.robot.radius;  // the adaptive self-check's discs (read by it only)
  adaptive_.robot_radius = scene.robot.radius;
  if (scene.optimizer.model != ObstacleModel::none) optimizer_.emplace(potential, settings);
  const double reach_h = (1.0 + potential.d_min()) * std::hypot(potential.a(), potential.b());
  const double reach_b = scene.optimizer.baseline_radius + std::max(std::abs(scene.object.s1), std::abs(scene.object.s2));
  cull_radius_ = (scene.optimizer.model == ObstacleModel::compression_spring ? reach_b : reach_h) + controller_.cull_margin;
  scan_points_.resize(2 * scene.laser.beams, 2);
  if (every_replan_ || (scene.replanning.enabled && scene.optimizer.model == ObstacleModel::adaptive))
    sensed_.emplace(scene);
  guarded_ = every_replan_ || scene.optimizer.model == ObstacleModel::adaptive;
  if (!scene.movers.empty() && scene.mover_tracking.enabled && optimizer_) movers_.emplace(scene);
  rebase(preplanned);
}

void Replanner::rebase(const PreplannedPath& path) {
  pre_ = path;
  const Eigen::Index n = pre_.P.rows();
  arc_P_ = VectorXd::Zero(n);
  arc_Q_ = VectorXd::Zero(n);
  for (Eigen::Index i = 1; i < n; ++i) {
    arc_P_[i] = arc_P_[i - 1] + (pre_.P.row(i) - pre_.P.row(i - 1)).norm();
    arc_Q_[i] = arc_Q_[i - 1] + (pre_.Q.row(i) - pre_.Q.row(i - 1)).norm();
  }
}

double Replanner::locate(const PathTracker& tracker, const Vector2d& p) {
  const RowMatrixX2d& path_P = tracker.P();
  const Eigen::Index m = path_P.rows();
  // Project onto the segments around the carrot.
  const Eigen::Index j_hi = std::min<Eigen::Index>(m - 2, static_cast<Eigen::Index>(std::floor(tracker.sigma())));
  const Eigen::Index j_lo = std::max<Eigen::Index>(0, j_hi - 2);
  double best = std::numeric_limits<double>::infinity(), s_robot = 0.0;
  for (Eigen::Index j = j_lo; j <= j_hi; ++j) {
    const Vector2d a = path_P.row(j).transpose(), b = path_P.row(j + 1).transpose();
    const double len2 = (b - a).squaredNorm();
    double f = 0.0;
    const double d = segment_distance(a, b, len2, p, &f);
    if (d < best) {
      best = d;
      s_robot = static_cast<double>(j) + f;
    }
  }
  return s_robot;
}

double Replanner::anchor(const PathTracker& tracker, const Vector2d& p, double reach) {
  const RowMatrixX2d& path_P = tracker.P();
  const Eigen::Index m = path_P.rows();
  double best = std::numeric_limits<double>::infinity(), s_best = 0.0, walked = 0.0;
  for (Eigen::Index j = 0; j + 1 < m && walked <= reach; ++j) {
    const Vector2d a = path_P.row(j).transpose(), b = path_P.row(j + 1).transpose();
    const double len2 = (b - a).squaredNorm();
    double f = 0.0;
    const double d = segment_distance(a, b, len2, p, &f);
    if (d < best) {
      best = d;
      s_best = static_cast<double>(j) + f;
    }
    walked += std::sqrt(len2);
  }
  return s_best;
}

void Replanner::charge(const OptimizerResult& out, Eigen::Index poses, Eigen::Index points) {
  const double per_sweep = static_cast<double>(poses) * static_cast<double>(points);
  double sweeps = static_cast<double>(out.sweeps);
  if (!out.attempts.empty()) {
    sweeps = 0.0;
    for (const AdaptiveAttempt& a : out.attempts) sweeps += static_cast<double>(a.sweeps);
  }
  cost_ += controller_.latency_per_work * sweeps * per_sweep +
           controller_.latency_per_attempt * static_cast<double>(out.attempts.size());
  counts_.work += sweeps * per_sweep;
  counts_.attempts += static_cast<int>(out.attempts.size());
}

RemainingPath Replanner::remaining_path(const PathTracker& tracker, double s_robot, const Pose2& r1b,
                                        const Pose2& r2b) const {
  const VectorXd& path_pre_index = tracker.pre_index();
  const Eigen::Index m = tracker.poses().rows();
  const Eigen::Index j = std::min<Eigen::Index>(m - 2, static_cast<Eigen::Index>(std::floor(s_robot)));
  const double f = s_robot - static_cast<double>(j);
  const double pre_now = (1.0 - f) * path_pre_index[j] + f * path_pre_index[j + 1];
  Eigen::Index K = std::min<Eigen::Index>(m - 1, static_cast<Eigen::Index>(std::floor(s_robot)) + 1);
  // Nearly at point K: aim past it (a spring of almost zero rest length helps nobody).
  // Points K ≥ 1 of a tracked path sit on whole preplanned indices (only point 0 is fractional).
  if (K < m - 1) {
    const Eigen::Index idx = static_cast<Eigen::Index>(std::lround(path_pre_index[K]));
    const double whole = idx > 0 ? arc_P_[idx] - arc_P_[idx - 1] : 0.0;
    if (arc_P_[idx] - preplanned_arc(arc_P_, pre_now) < 0.25 * whole) ++K;
  }

  // The believed pose, then the tracked path's points K … m − 1.
  const Eigen::Index n = 1 + (m - K);
  RemainingPath out{RowMatrixX2d(n, 2), VectorXd(n), VectorXd(n), VectorXd(n - 1), VectorXd(n - 1)};
  const Pose2 ref_here = tracker.reference_pose(s_robot);
  const double th_b = formation_heading(r1b.head<2>(), r2b.head<2>());
  out.P.row(0) = r1b.head<2>().transpose();
  out.theta[0] = ref_here.z() + wrap_angle(th_b - ref_here.z());
  out.pre_index[0] = pre_now;
  for (Eigen::Index i = 1; i < n; ++i) {
    out.pre_index[i] = path_pre_index[K + i - 1];
    if (controller_.warm_start) {
      out.P.row(i) = tracker.P().row(K + i - 1);
      out.theta[i] = tracker.poses()(K + i - 1, 2);
    } else {  // cold: points K ≥ 1 sit on whole preplanned indices
      const Eigen::Index idx = static_cast<Eigen::Index>(std::lround(out.pre_index[i]));
      out.P.row(i) = pre_.P.row(idx);
      out.theta[i] = pre_.theta[idx];
    }
  }
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    out.l0p[i] = preplanned_arc(arc_P_, out.pre_index[i + 1]) - preplanned_arc(arc_P_, out.pre_index[i]);
    out.l0q[i] = preplanned_arc(arc_Q_, out.pre_index[i + 1]) - preplanned_arc(arc_Q_, out.pre_index[i]);
  }
  return out;
}

void Replanner::gather(const LaserScan& scan, const RemainingPath& path) {
  const double spacing = controller_.point_spacing;
  const double cull2 = cull_radius_ * cull_radius_;
  const Eigen::Index n = path.P.rows();
  const Pose2& pose = scan.pose_believed;
  for (Eigen::Index k = 0; k < scan.ranges.size(); ++k) {
    const double range = scan.ranges[k];
    if (!std::isfinite(range)) continue;
    const double a = pose.z() + scan.angle_min + static_cast<double>(k) * scan.angle_increment;
    const Vector2d q(pose.x() + range * std::cos(a), pose.y() + range * std::sin(a));
    bool near = false;
    for (Eigen::Index i = 0; i < n && !near; ++i) {
      const Vector2d centre = centre_from_support(path.P.row(i).transpose(), heading_vector(path.theta[i]), s1_);
      near = (q - centre).squaredNorm() <= cull2;
    }
    if (!near) continue;
    if (spacing > 0.0) {
      const std::int64_t cx = static_cast<std::int64_t>(std::floor(q.x() / spacing));
      const std::int64_t cy = static_cast<std::int64_t>(std::floor(q.y() / spacing));
      const std::int64_t key = static_cast<std::int64_t>((static_cast<std::uint64_t>(cx) << 32) ^
                                                         (static_cast<std::uint64_t>(cy) & 0xffffffffull));
      if (!cells_.insert(key).second) continue;
    }
    scan_points_.row(count_++) = q.transpose();
  }
}

OptimizerResult Replanner::correct(const PathTracker& tracker, const std::array<Pose2, 2>& pose_believed,
                                   const std::array<LaserScan, 2>& scans, RemainingPath* path) {
  const Pose2& r1b = pose_believed[0];
  *path = remaining_path(tracker, locate(tracker, r1b.head<2>()), r1b, pose_believed[1]);
  // Both robots' returns (robot 1 first) that can reach a remaining pose, in the believed world.
  count_ = 0;
  cells_.clear();
  for (const LaserScan& scan : scans) gather(scan, *path);
  if (movers_) count_ = movers_->predict(path->P, path->theta, cull_radius_, &scan_points_, count_);
  OptimizerResult out = optimizer_->optimize(path->P, path->theta, scan_points_.topRows(count_), path->l0p, path->l0q);
  charge(out, path->P.rows(), count_);
  return out;
}

double Replanner::replan(double time, const std::array<Pose2, 2>& pose_true, const std::array<Pose2, 2>& pose_believed,
                         const Box2dWorld& world, LaserSensor& laser, PathTracker& tracker, Recorder& recorder,
                         PathTracker* live) {
  const auto wall0 = std::chrono::steady_clock::now();
  const bool stopped = tracker.at_hold();  // standing before an unclear pose since an earlier replan
  cost_ = controller_.latency_base;
  counts_ = ReplanRecord{};
  std::array<LaserScan, 2> scans{{laser.scan(world, 0, time, pose_true[0], pose_believed[0]),
                                  laser.scan(world, 1, time, pose_true[1], pose_believed[1])}};
  if (movers_) movers_->filter(time, pose_believed, &scans, recorder);  // moving returns out, tracks on
  if (sensed_)
    for (const LaserScan& scan : scans) sensed_->add(scan);
  guard_scans_ = scans;
  guard_time_ = correction_time_ = time;
  if (live) guard(time, &pose_believed, pose_believed[0].head<2>(), *live, recorder);
  ReplanRecord rec;
  rec.time = time;
  if (every_replan_) {
    replan_se2(time, pose_believed, tracker, recorder, &rec);
  } else {
    RemainingPath path;
    OptimizerResult out = correct(tracker, pose_believed, scans, &path);
    bool uncertified = out.returned_attempt >= 0 && out.certified_attempt < 0;
    streak_ = uncertified ? streak_ + 1 : 0;
    // The local correction cannot certify a way on: plan globally, then correct and certify that.
    if (uncertified && sensed_ && (streak_ >= scene_->replanning.after_uncertified || stopped) &&
        plan_global(time, pose_believed, tracker, recorder)) {
      rec.global_plan = true;
      out = correct(tracker, pose_believed, scans, &path);
      uncertified = out.returned_attempt >= 0 && out.certified_attempt < 0;
      streak_ = uncertified ? 1 : 0;
    }
    tracker.set_path(out.object_poses, out.P, out.Q, path.pre_index);
    rec.P = out.P;
    rec.Q = out.Q;
    rec.theta = out.theta;
    rec.obstacle_points = static_cast<int>(count_);
    rec.active_points = out.active_points;
    if (uncertified) hold_uncertified(time, out, pose_true, tracker, recorder, &rec);
    else uncertified_ = false;
  }
  rec.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  rec.cost = controller_.latency == LatencyModel::modelled   ? cost_
             : controller_.latency == LatencyModel::measured ? rec.wall_time
                                                             : 0.0;
  rec.applied_time = time + rec.cost;  // the simulator rounds it up to the control step it applies in
  rec.work = counts_.work;
  rec.attempts = counts_.attempts;
  rec.planner_iterations = counts_.planner_iterations;
  const double cost = rec.cost;
  recorder.add_replan(std::move(rec));
  return cost;
}

bool Replanner::plan_global(double time, const std::array<Pose2, 2>& pose_believed, PathTracker& tracker,
                            Recorder& recorder) {
  const Vector2d p1 = pose_believed[0].head<2>(), p2 = pose_believed[1].head<2>();
  const Pose2 start = object_pose_from_support(p1, formation_heading(p1, p2), s1_);
  const int max_replans = scene_->replanning.max_replans;
  if (global_count_ >= max_replans && !every_replan_) {
    end_run(ReplanVerdict::gave_up, "the local correction certified no way on after " + std::to_string(max_replans) +
                                        " global SE(2) replans (replanning.max_replans)");
    return false;
  }
  const GlobalPlan plan = plan_globally(*scene_, sensed_->obstacles(), start, global_count_);
  SimulationResult& res = recorder.summary();
  res.global_replan_wall_time += plan.seconds;
  cost_ += controller_.latency_global_base +
           controller_.latency_per_planner_iteration * static_cast<double>(plan.iterations);
  counts_.planner_iterations += plan.iterations;
  if (!plan.solved) {
    end_run(plan.blocked ? ReplanVerdict::blocked : ReplanVerdict::gave_up, plan.reason);
    return false;
  }
  ++global_count_;
  ++res.global_replans;
  rebase(plan.path);
  VectorXd index(plan.path.P.rows());
  for (Eigen::Index i = 0; i < index.size(); ++i) index[i] = static_cast<double>(i);
  tracker.set_path(plan.path.object_poses, plan.path.P, plan.path.Q, index);
  double length = 0.0;
  for (Eigen::Index i = 0; i + 1 < plan.path.object_poses.rows(); ++i)
    length += (plan.path.object_poses.row(i + 1).head<2>() - plan.path.object_poses.row(i).head<2>()).norm();
  recorder.add_event(SimulationEvent{time, EventKind::global_replan, start.head<2>(), -1, length});
  return true;
}

void Replanner::replan_se2(double time, const std::array<Pose2, 2>& pose_believed, PathTracker& tracker,
                           Recorder& recorder, ReplanRecord* rec) {
  // The remaining way: the tracked poses from the segment robot 1 is on.
  const Eigen::Index m = tracker.poses().rows();
  const Eigen::Index j = std::min<Eigen::Index>(
      m - 1, static_cast<Eigen::Index>(std::floor(locate(tracker, pose_believed[0].head<2>()))));
  // The planner's motion check on each remaining segment (steps of at least `margin`, clearance
  // kept ≥ margin/2 at every checked pose, so the motion between them stays clear).
  const double tol = std::max(scene_->replanning.margin, 0.005);
  const Se2Clearance field(sensed_->obstacles(), se2_system_for(*scene_), scene_->workspace.lower,
                           scene_->workspace.upper);
  bool clear = true;
  for (Eigen::Index i = j; i + 1 < m && clear; ++i)
    clear = field.sweep(tracker.poses().row(i).transpose(), tracker.poses().row(i + 1).transpose(), 0.5 * tol, tol,
                        nullptr, nullptr);
  if (!clear && plan_global(time, pose_believed, tracker, recorder)) rec->global_plan = true;
  if (clear && tracker.holding()) {  // the collision guard stopped the robots, the way is clear again: go on
    const PathTracker held = tracker;
    RowMatrixX2d Q(held.poses().rows(), 2);
    for (Eigen::Index i = 0; i < Q.rows(); ++i) Q.row(i) = support_position(held.poses().row(i).transpose(), s2_).transpose();
    tracker.set_path(held.poses(), held.P(), Q, held.pre_index());
    tracker.resume_at(locate(held, pose_believed[0].head<2>()));
  }
  const PoseMatrix& poses = tracker.poses();
  rec->P = tracker.P();
  rec->Q.resize(poses.rows(), 2);
  for (Eigen::Index i = 0; i < poses.rows(); ++i) rec->Q.row(i) = support_position(poses.row(i).transpose(), s2_).transpose();
  rec->theta = poses.col(2);
  rec->obstacle_points = static_cast<int>(sensed_->cells());
}

void Replanner::scan_and_guard(double time, const std::array<Pose2, 2>& pose_true,
                               const std::array<Pose2, 2>& pose_believed, const Box2dWorld& world, LaserSensor& laser,
                               PathTracker& live, Recorder& recorder) {
  if (!guarded_) return;
  guard_scans_ = {laser.scan(world, 0, time, pose_true[0], pose_believed[0]),
                  laser.scan(world, 1, time, pose_true[1], pose_believed[1])};
  guard_time_ = time;
  if (sensed_)
    for (const LaserScan& scan : guard_scans_) sensed_->add(scan);
  guard(time, &pose_believed, pose_believed[0].head<2>(), live, recorder);
}

void Replanner::reguard(double time, const Vector2d& robot1, PathTracker& live, Recorder& recorder) {
  if (guarded_ && guard_time_ > correction_time_) guard(time, nullptr, robot1, live, recorder);
}

double Replanner::guard_unclear(const PathTracker& live, double s, const std::array<Pose2, 2>* believed) {
  // The poses ahead: the believed object pose (if given), the path's pose at s, its points after s.
  const PoseMatrix& path = live.poses();
  const Eigen::Index m = path.rows(), j1 = std::min<Eigen::Index>(m - 1, static_cast<Eigen::Index>(std::floor(s)) + 1);
  const Eigen::Index lead = believed ? 2 : 1, n = lead + (m - j1);
  PoseMatrix poses(n, 3);
  VectorXd param(n);
  if (believed) {
    const Vector2d p1 = (*believed)[0].head<2>(), p2 = (*believed)[1].head<2>();
    const Pose2 here = live.reference_pose(s);
    Pose2 b = object_pose_from_support(p1, formation_heading(p1, p2), s1_);
    b.z() = here.z() + wrap_angle(b.z() - here.z());
    poses.row(0) = b.transpose();
    param[0] = s;
  }
  poses.row(lead - 1) = live.reference_pose(s).transpose();
  param[lead - 1] = s;
  for (Eigen::Index i = lead; i < n; ++i) {
    poses.row(i) = path.row(j1 + i - lead);
    param[i] = static_cast<double>(j1 + i - lead);
  }
  double u = std::numeric_limits<double>::infinity();  // in rows of `poses`
  if (every_replan_) {
    const double tol = std::max(scene_->replanning.margin, 0.005);
    const Se2Clearance field(sensed_->obstacles(), se2_system_for(*scene_), scene_->workspace.lower,
                             scene_->workspace.upper);
    for (Eigen::Index i = 0; i + 1 < n && !std::isfinite(u); ++i) {
      double last = 0.0;
      if (!field.sweep(poses.row(i).transpose(), poses.row(i + 1).transpose(), 0.5 * tol, tol, &last, nullptr))
        u = static_cast<double>(i) + last;
    }
  } else {
    RemainingPath near{RowMatrixX2d(n, 2), poses.col(2), VectorXd(), VectorXd(), VectorXd()};
    for (Eigen::Index i = 0; i < n; ++i)
      near.P.row(i) = support_position(poses.row(i).transpose(), s1_).transpose();
    count_ = 0;
    cells_.clear();
    for (const LaserScan& scan : guard_scans_) gather(scan, near);
    Obstacles sensed;
    sensed.points = scan_points_.topRows(count_);
    CertificateSettings cs;
    cs.corner_tolerance = adaptive_.check_tolerance;
    u = first_unclear_parameter(poses, L_, H_, s1_, s2_, adaptive_.robot_radius, sensed, cs,
                                controller_.point_spacing > 0.0 ? controller_.point_spacing : 0.02);
  }
  if (!std::isfinite(u)) return u;
  const Eigen::Index k = std::min<Eigen::Index>(n - 2, static_cast<Eigen::Index>(std::floor(u)));
  return param[k] + (u - static_cast<double>(k)) * (param[k + 1] - param[k]);
}

bool Replanner::guard(double time, const std::array<Pose2, 2>* believed, const Vector2d& robot1, PathTracker& live,
                      Recorder& recorder) {
  if (!guarded_ || live.poses().rows() < 2) return false;
  const double s = locate(live, robot1);
  const double unclear = guard_unclear(live, s, believed);
  if (!std::isfinite(unclear)) return false;
  live.hold_before(unclear, adaptive_.uncertified_stop_distance, adaptive_.uncertified_speed_fraction);
  // Never ahead of the robot: a carrot past the stop comes back to where robot 1 is.
  if (live.sigma() > live.hold_limit()) live.resume_at(std::max(s, live.hold_limit()));
  const Pose2 here = live.reference_pose(s);
  recorder.add_event(SimulationEvent{time, EventKind::guard_stop, here.head<2>(), -1, unclear});
  return true;
}

void Replanner::end_run(ReplanVerdict verdict, const std::string& reason) {
  verdict_ = verdict;
  reason_ = reason;
}

void Replanner::hold_uncertified(double time, const OptimizerResult& out, const std::array<Pose2, 2>& pose_true,
                                 PathTracker& tracker, Recorder& recorder, ReplanRecord* rec) {
  Obstacles sensed;
  sensed.points = scan_points_.topRows(count_);
  CertificateSettings cs;
  cs.corner_tolerance = adaptive_.check_tolerance;
  const double unclear = first_unclear_parameter(out.object_poses, L_, H_, s1_, s2_, adaptive_.robot_radius, sensed,
                                                 cs, controller_.point_spacing > 0.0 ? controller_.point_spacing : 0.02);
  tracker.hold_before(unclear, adaptive_.uncertified_stop_distance, adaptive_.uncertified_speed_fraction);
  rec->uncertified = true;
  rec->unclear_parameter = unclear;
  rec->stop_parameter = tracker.hold_limit();
  ++recorder.summary().uncertified_replans;
  if (!uncertified_) {
    const Vector2d p1 = pose_true[0].head<2>(), p2 = pose_true[1].head<2>();
    const Vector2d centre = centre_from_support(p1, heading_vector(formation_heading(p1, p2)), s1_);
    const double clearance = out.attempts[static_cast<std::size_t>(out.returned_attempt)].clearance;
    recorder.add_event(SimulationEvent{time, EventKind::uncertified_slowdown, centre, -1, clearance});
  }
  uncertified_ = true;
}

void CorrectionLatency::start(Replanner& replanner, double time, const std::array<Pose2, 2>& pose_true,
                              const std::array<Pose2, 2>& pose_believed, const Box2dWorld& world, LaserSensor& laser,
                              PathTracker& tracker, Recorder& recorder) {
  if (controller_.latency == LatencyModel::none) {
    replanner.replan(time, pose_true, pose_believed, world, laser, tracker, recorder);
    return;
  }
  if (pending_) {  // a correction is under way: the robots' path is only guarded
    replanner.scan_and_guard(time, pose_true, pose_believed, world, laser, tracker, recorder);
    return;
  }
  replanner_ = &replanner;
  pending_.emplace(tracker);
  from_ = pose_believed[0].head<2>();
  due_ = time + replanner.replan(time, pose_true, pose_believed, world, laser, *pending_, recorder, &tracker);
}

void CorrectionLatency::apply_if_due(double time, const Vector2d& robot1_believed, PathTracker& tracker,
                                     Recorder& recorder) {
  if (!pending_ || time < due_ - 1e-12) return;
  // A replan that kept the path (se2_replan with the way clear) leaves the tracker as it is now.
  if (pending_->path_version() != tracker.path_version()) {
    // The new path starts at robot 1's believed pose of the start: look along it as far as the robot moved.
    const double reach = (robot1_believed - from_).norm() + controller_.lookahead;
    const double s = Replanner::anchor(*pending_, robot1_believed, reach);
    tracker = *pending_;
    tracker.resume_at(s);
    replanner_->reguard(time, robot1_believed, tracker, recorder);  // scans newer than the correction's
  }
  recorder.summary().replans_log.back().applied_time = time;
  pending_.reset();
}

}  // namespace hyperspring::detail
