// The closed loop: physics (Box2D via the private adapter) at the physics rate,
// control at the control rate, scans + path correction at the replan rate, all
// in simulated time. Clearances are exact (double, collision_certificate); the
// world adapter is the only place that sees Box2D's floats.
#include "hyperspring/sim/simulator.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_set>

#include "sim/box2d_world.hpp"
#include "hyperspring/geometry/collision_certificate.hpp"
#include "common/validation.hpp"
#include "sim/sim_geometry.hpp"

namespace hyperspring {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double wrap_angle(double a) { return std::remainder(a, 2.0 * kPi); }

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Independent, reproducible streams from one scene seed.
std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream) { return splitmix64(seed ^ splitmix64(stream)); }

// Uniform in [0, 1) with 53 random bits, the same on every platform.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Standard normal by Box–Muller (one value per call; our own so results do not
// depend on the standard library's std::normal_distribution).
double standard_normal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

struct Fnv1a {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= 0x100000001b3ull;
    }
  }
  template <class T>
  void value(const T& v) {
    bytes(&v, sizeof(T));
  }
  template <class Derived>
  void matrix(const Eigen::DenseBase<Derived>& m) {
    const Eigen::Index r = m.rows(), c = m.cols();
    value(r);
    value(c);
    for (Eigen::Index i = 0; i < r; ++i)
      for (Eigen::Index j = 0; j < c; ++j) value(static_cast<double>(m(i, j)));
  }
};

// Bounding circle of one obstacle, for culling exact clearance evaluations.
struct Bound {
  Vector2d center;
  double radius;
};

}  // namespace

// ---------------------------------------------------------------------------------
// OdometryDrift
// ---------------------------------------------------------------------------------

OdometryDrift::OdometryDrift(const LocalizationSettings& settings, std::uint64_t seed)
    : settings_(settings), rng_(seed) {
  require_non_negative("localization.drift_xy", settings.drift_xy);
  require_non_negative("localization.drift_theta", settings.drift_theta);
}

const Pose2& OdometryDrift::advance(double distance) {
  if (!std::isfinite(distance) || distance < 0.0)
    throw_invalid("distance must be finite and >= 0, got " + format_value(distance));
  if (distance == 0.0 || (settings_.drift_xy == 0.0 && settings_.drift_theta == 0.0)) return error_;
  const double root = std::sqrt(distance);
  // Always draw three values so the stream does not depend on which σ is zero.
  const double nx = standard_normal(rng_), ny = standard_normal(rng_), nt = standard_normal(rng_);
  error_.x() += settings_.drift_xy * root * nx;
  error_.y() += settings_.drift_xy * root * ny;
  error_.z() += settings_.drift_theta * root * nt;
  return error_;
}

// ---------------------------------------------------------------------------------
// SimulationResult
// ---------------------------------------------------------------------------------

VectorXd SimulationResult::replan_wall_times() const {
  VectorXd w(static_cast<Eigen::Index>(replans_log.size()));
  for (std::size_t i = 0; i < replans_log.size(); ++i) w[static_cast<Eigen::Index>(i)] = replans_log[i].wall_time;
  return w;
}

std::uint64_t SimulationResult::hash() const {
  Fnv1a f;
  f.matrix(t);
  f.matrix(object_true);
  f.matrix(object_believed);
  f.matrix(object_reference);
  f.matrix(robot1_true);
  f.matrix(robot2_true);
  f.matrix(robot1_believed);
  f.matrix(robot2_believed);
  f.matrix(clearance);
  f.matrix(robot_clearance);
  f.matrix(formation_error);
  f.matrix(joint_force);
  for (const ReplanRecord& r : replans_log) {
    f.value(r.time);
    f.matrix(r.P);
    f.matrix(r.Q);
    f.matrix(r.theta);
    f.value(r.obstacle_points);
    f.value(r.active_points);
  }
  for (const SimulationEvent& e : events) {
    f.value(e.time);
    f.value(static_cast<int>(e.kind));
    f.value(e.position.x());
    f.value(e.position.y());
    f.value(e.robot);
    f.value(e.value);
  }
  const bool flags[6] = {reached_goal, collided, dropped, timed_out, stopped, object_collided};
  for (bool b : flags) f.value(static_cast<unsigned char>(b));
  return f.h;
}

// ---------------------------------------------------------------------------------
// Simulator
// ---------------------------------------------------------------------------------

struct Simulator::Impl {
  Scene scene;
  Obstacles truth;
  std::vector<Bound> polygon_bounds, circle_bounds;
  HyperellipticPotential potential;
  std::optional<SpringPathOptimizer> optimizer;
  std::unique_ptr<detail::Box2dWorld> world;

  // Timing.
  double dt = 0.0;        // control period [s]
  int substeps = 1;       // physics steps per control period
  double dt_phys = 0.0;   // [s]
  long replan_every = 1;  // control steps between replans

  // Geometry constants.
  double C = 0.0;              // robot distance [m]
  double object_radius = 0.0;  // half-diagonal of the object [m]
  double robot_heading = 0.0;  // robots keep their start heading (fixed rotation) [rad]
  double cull_radius = 0.0;    // scan points farther than this from every remaining pose are dropped [m]

  // Random streams.
  std::array<std::mt19937_64, 2> laser_rng;
  mutable std::mt19937_64 external_rng;  // scan() calls from outside the loop
  std::array<OdometryDrift, 2> drift;
  std::vector<double> beam_cos, beam_sin;  // beam directions in the sensor frame

  // Preplanned path and rest-length arcs.
  PreplannedPath pre;
  VectorXd arc_P, arc_Q;  // cumulative segment lengths of the preplanned P and Q [m]

  // The path being tracked: object poses, robots' points, each point's (fractional) preplanned index.
  PoseMatrix path_poses;
  RowMatrixX2d path_P, path_Q;
  VectorXd path_pre_index;
  VectorXd seg_len;  // per segment: larger of the two robots' displacements [m]
  double sigma = 0.0;  // carrot position on the path, in points

  // Robot commands.
  std::array<Vector2d, 2> v_target{{Vector2d::Zero(), Vector2d::Zero()}};
  std::array<Vector2d, 2> v_cmd{{Vector2d::Zero(), Vector2d::Zero()}};
  double formation_offset = 0.0;

  // Run state.
  long steps = 0;
  double time = 0.0;
  bool finished = false;
  std::atomic<bool> stop_requested{false};
  bool object_in_collision = false;
  bool collision_stop = false;  // stop_on_collision fired in the last physics period
  std::array<bool, 2> robot_in_collision{{false, false}};
  std::size_t last_closest_polygon = 0;
  SimulationState st;
  SimulationResult res;  // summary, events, replans (time series kept in the buffers below)
  std::vector<double> buf_t, buf_obj_true, buf_obj_bel, buf_obj_ref, buf_r1t, buf_r2t, buf_r1b, buf_r2b;
  std::vector<double> buf_clear, buf_rclear, buf_form, buf_force;
  double wall_time = 0.0;

  // Scan scratch (no allocation per beam).
  RowMatrixX2d scan_points;

  explicit Impl(const Scene& s);

  Pose2 robot_true(int i) const {
    const Vector2d p = world->robot_position(i);
    return Pose2(p.x(), p.y(), robot_heading);
  }
  Pose2 robot_believed(int i) const { return drift[static_cast<std::size_t>(i)].believed(robot_true(i)); }
  Pose2 object_from_robots(const Pose2& r1, const Pose2& r2) const {
    const Vector2d d = r2.head<2>() - r1.head<2>();
    const double th = std::atan2(d.y(), d.x());
    return Pose2(r1.x() - scene.object.s1 * std::cos(th), r1.y() - scene.object.s1 * std::sin(th), th);
  }
  Pose2 object_believed() const {
    Pose2 p = object_from_robots(robot_believed(0), robot_believed(1));
    // Keep the heading continuous with the physics body's (no 2π jumps in the series).
    const double ref = world->object_pose().z();
    p.z() = ref + wrap_angle(p.z() - ref);
    return p;
  }

  void set_path(const PoseMatrix& poses, const RowMatrixX2d& P, const RowMatrixX2d& Q, const VectorXd& pre_index);
  Pose2 reference_pose(double s) const;
  Vector2d robot_setpoint(const Pose2& ref, int i) const {
    const double s = i == 0 ? scene.object.s1 - formation_offset / 2.0 : scene.object.s2 + formation_offset / 2.0;
    return support_position(ref, s);
  }
  double pre_arc(const VectorXd& arc, double x) const {
    const Eigen::Index n = arc.size();
    if (x <= 0.0) return 0.0;
    if (x >= static_cast<double>(n - 1)) return arc[n - 1];
    const Eigen::Index j = static_cast<Eigen::Index>(std::floor(x));
    return arc[j] + (x - static_cast<double>(j)) * (arc[j + 1] - arc[j]);
  }

  LaserScan cast_scan(int robot, std::mt19937_64& rng) const;
  void replan();
  void advance_carrot();
  double object_clearance(const Pose2& pose, Vector2d* witness);
  double robot_clearance(const Vector2d& center, Vector2d* witness) const;
  void physics_period(double* clear, double* rclear, double* form, double* force);
  void record();
  void finish(EventKind kind, const Vector2d& where, double value, bool add_event = true);
  void update_state();
};

Simulator::Impl::Impl(const Scene& s)
    : scene(s),
      potential(s.potential_params()),
      laser_rng{{std::mt19937_64(stream_seed(s.seed, 1)), std::mt19937_64(stream_seed(s.seed, 2))}},
      external_rng(stream_seed(s.seed, 3)),
      drift{{OdometryDrift(s.localization, stream_seed(s.seed, 4)), OdometryDrift(s.localization, stream_seed(s.seed, 5))}} {
  truth = scene.true_obstacles();
  for (const ConvexPolygon& p : truth.polygons) {
    Bound b;
    detail::bounding_circle(p.vertices, &b.center, &b.radius);
    polygon_bounds.push_back(b);
  }
  for (const Circle& c : truth.circles) circle_bounds.push_back(Bound{c.center, c.radius});

  const ControllerSettings& c = scene.controller;
  dt = 1.0 / c.control_rate;
  substeps = std::max(1, static_cast<int>(std::lround(scene.simulation.physics_rate / c.control_rate)));
  dt_phys = dt / substeps;
  replan_every = std::max(1L, std::lround(c.control_rate / c.replan_rate));

  C = scene.object.s2 - scene.object.s1;
  object_radius = 0.5 * std::hypot(scene.object.length, scene.object.width);
  robot_heading = scene.start.z();
  if (scene.optimizer.model != ObstacleModel::none) optimizer.emplace(potential, scene.optimizer);
  const double reach_h = (1.0 + potential.d_min()) * std::hypot(potential.a(), potential.b());
  const double reach_b = scene.optimizer.baseline_radius + std::max(std::abs(scene.object.s1), std::abs(scene.object.s2));
  cull_radius = (scene.optimizer.model == ObstacleModel::compression_spring ? reach_b : reach_h) + c.cull_margin;

  const LaserSettings& L = scene.laser;
  beam_cos.resize(static_cast<std::size_t>(L.beams));
  beam_sin.resize(static_cast<std::size_t>(L.beams));
  for (int k = 0; k < L.beams; ++k) {
    const double a = L.angle_min + k * L.angle_increment;
    beam_cos[static_cast<std::size_t>(k)] = std::cos(a);
    beam_sin[static_cast<std::size_t>(k)] = std::sin(a);
  }
  scan_points.resize(2 * L.beams, 2);

  detail::WorldConfig wc;
  wc.obstacles = truth;
  wc.object_length = scene.object.length;
  wc.object_width = scene.object.width;
  wc.object_mass = scene.object.mass;
  wc.s1 = scene.object.s1;
  wc.s2 = scene.object.s2;
  wc.robot_radius = scene.robot.radius;
  wc.robot_mass = scene.robot.mass;
  wc.object_pose = scene.start;
  world = std::make_unique<detail::Box2dWorld>(wc);

  pre = scene.preplanned_path();
  const Eigen::Index n = pre.P.rows();
  arc_P = VectorXd::Zero(n);
  arc_Q = VectorXd::Zero(n);
  for (Eigen::Index i = 1; i < n; ++i) {
    arc_P[i] = arc_P[i - 1] + (pre.P.row(i) - pre.P.row(i - 1)).norm();
    arc_Q[i] = arc_Q[i - 1] + (pre.Q.row(i) - pre.Q.row(i - 1)).norm();
  }
  VectorXd pre_index(n);
  for (Eigen::Index i = 0; i < n; ++i) pre_index[i] = static_cast<double>(i);
  set_path(pre.object_poses, pre.P, pre.Q, pre_index);

  res.preplanned = pre;
  res.preplanned_clearance_prior =
      certify_path(pre.object_poses, scene.object.length, scene.object.width, scene.prior_obstacles()).min_clearance;
  res.preplanned_clearance_true =
      certify_path(pre.object_poses, scene.object.length, scene.object.width, truth).min_clearance;
  res.min_clearance = kInf;
  res.min_robot_clearance = kInf;

  const std::size_t expected = static_cast<std::size_t>(std::min(scene.simulation.timeout * c.control_rate + 2.0, 2e5));
  for (std::vector<double>* b : {&buf_t, &buf_clear, &buf_rclear, &buf_form, &buf_force}) b->reserve(expected);
  for (std::vector<double>* b : {&buf_obj_true, &buf_obj_bel, &buf_obj_ref, &buf_r1t, &buf_r2t, &buf_r1b, &buf_r2b})
    b->reserve(3 * expected);

  // Row 0: the state at t = 0.
  Vector2d w;
  const double c0 = object_clearance(world->object_pose(), &w);
  const double r0 = std::min(robot_clearance(world->robot_position(0), nullptr), robot_clearance(world->robot_position(1), nullptr));
  st.clearance = c0;
  st.robot_clearance = r0;
  res.min_clearance = c0;
  res.min_robot_clearance = r0;
  update_state();
  record();
}

void Simulator::Impl::set_path(const PoseMatrix& poses, const RowMatrixX2d& P, const RowMatrixX2d& Q,
                               const VectorXd& pre_index) {
  path_poses = poses;
  path_P = P;
  path_Q = Q;
  path_pre_index = pre_index;
  const Eigen::Index m = poses.rows();
  seg_len.resize(std::max<Eigen::Index>(m - 1, 0));
  for (Eigen::Index j = 0; j + 1 < m; ++j)
    seg_len[j] = std::max((P.row(j + 1) - P.row(j)).norm(), (Q.row(j + 1) - Q.row(j)).norm());
  sigma = 0.0;
}

Pose2 Simulator::Impl::reference_pose(double s) const {
  const Eigen::Index m = path_poses.rows();
  if (s >= static_cast<double>(m - 1)) return path_poses.row(m - 1).transpose();
  const Eigen::Index j = static_cast<Eigen::Index>(std::floor(std::max(s, 0.0)));
  const double f = std::max(s, 0.0) - static_cast<double>(j);
  return ((1.0 - f) * path_poses.row(j) + f * path_poses.row(j + 1)).transpose();
}

LaserScan Simulator::Impl::cast_scan(int robot, std::mt19937_64& rng) const {
  const LaserSettings& L = scene.laser;
  LaserScan scan;
  scan.time = time;
  scan.robot = robot;
  scan.angle_min = L.angle_min;
  scan.angle_increment = L.angle_increment;
  scan.angle_max = L.angle_min + (L.beams - 1) * L.angle_increment;
  scan.range_min = L.range_min;
  scan.range_max = L.range_max;
  scan.pose_true = robot_true(robot);
  scan.pose_believed = robot_believed(robot);
  scan.ranges.resize(L.beams);
  const double c = std::cos(scan.pose_true.z()), s = std::sin(scan.pose_true.z());
  const Vector2d origin = scan.pose_true.head<2>();
  for (int k = 0; k < L.beams; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    const Vector2d dir(c * beam_cos[kk] - s * beam_sin[kk], s * beam_cos[kk] + c * beam_sin[kk]);
    double r = world->ray_cast(origin, dir, L.range_max);
    // Draw order is fixed (dropout, then noise) so a scan's randomness is reproducible.
    if (L.dropout_probability > 0.0 && uniform01(rng) < L.dropout_probability) r = kInf;
    if (std::isfinite(r) && L.noise_std > 0.0) r += L.noise_std * standard_normal(rng);
    if (r > L.range_max) r = kInf;
    else if (r < L.range_min) r = -kInf;
    scan.ranges[k] = r;
  }
  return scan;
}

void Simulator::Impl::replan() {
  const auto wall0 = std::chrono::steady_clock::now();
  const Pose2 r1b = robot_believed(0), r2b = robot_believed(1);
  const Vector2d p_now = r1b.head<2>();
  const Eigen::Index m = path_poses.rows();

  // Where the robots are on the tracked path: project robot 1 onto segments around the carrot.
  const Eigen::Index j_hi = std::min<Eigen::Index>(m - 2, static_cast<Eigen::Index>(std::floor(sigma)));
  const Eigen::Index j_lo = std::max<Eigen::Index>(0, j_hi - 2);
  double best = kInf, s_robot = 0.0;
  for (Eigen::Index j = j_lo; j <= j_hi; ++j) {
    const Vector2d a = path_P.row(j).transpose(), b = path_P.row(j + 1).transpose();
    const double len2 = (b - a).squaredNorm();
    const double f = len2 > 0.0 ? std::clamp((p_now - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
    const double d = (a + f * (b - a) - p_now).norm();
    if (d < best) {
      best = d;
      s_robot = static_cast<double>(j) + f;
    }
  }
  const auto pre_index_at = [&](double s) {
    const Eigen::Index j = std::min<Eigen::Index>(m - 2, static_cast<Eigen::Index>(std::floor(s)));
    const double f = s - static_cast<double>(j);
    return (1.0 - f) * path_pre_index[j] + f * path_pre_index[j + 1];
  };
  const double pre_now = pre_index_at(s_robot);
  Eigen::Index K = std::min<Eigen::Index>(m - 1, static_cast<Eigen::Index>(std::floor(s_robot)) + 1);
  // Nearly at point K: aim past it (a spring of almost zero rest length helps nobody).
  // Points K ≥ 1 of a tracked path sit on whole preplanned indices (only point 0 is fractional).
  if (K < m - 1) {
    const Eigen::Index idx = static_cast<Eigen::Index>(std::lround(path_pre_index[K]));
    const double whole = idx > 0 ? arc_P[idx] - arc_P[idx - 1] : 0.0;
    if (arc_P[idx] - pre_arc(arc_P, pre_now) < 0.25 * whole) ++K;
  }

  // The remaining path: the believed pose, then the tracked path's points K … m − 1.
  const Eigen::Index n = 1 + (m - K);
  RowMatrixX2d P(n, 2);
  VectorXd theta(n), pre_index(n), l0p(n - 1), l0q(n - 1);
  const Pose2 ref_here = reference_pose(s_robot);
  const double th_b = std::atan2(r2b.y() - r1b.y(), r2b.x() - r1b.x());
  P.row(0) = p_now.transpose();
  theta[0] = ref_here.z() + wrap_angle(th_b - ref_here.z());
  pre_index[0] = pre_now;
  for (Eigen::Index i = 1; i < n; ++i) {
    pre_index[i] = path_pre_index[K + i - 1];
    if (scene.controller.warm_start) {
      P.row(i) = path_P.row(K + i - 1);
      theta[i] = path_poses(K + i - 1, 2);
    } else {  // cold: points K ≥ 1 sit on whole preplanned indices
      const Eigen::Index idx = static_cast<Eigen::Index>(std::lround(pre_index[i]));
      P.row(i) = pre.P.row(idx);
      theta[i] = pre.theta[idx];
    }
  }
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    l0p[i] = pre_arc(arc_P, pre_index[i + 1]) - pre_arc(arc_P, pre_index[i]);
    l0q[i] = pre_arc(arc_Q, pre_index[i + 1]) - pre_arc(arc_Q, pre_index[i]);
  }

  // Scan with both robots; keep believed-world points that can reach a remaining pose.
  Eigen::Index count = 0;
  std::unordered_set<std::int64_t> cells;
  const double spacing = scene.controller.point_spacing;
  const double cull2 = cull_radius * cull_radius;
  for (int r = 0; r < 2; ++r) {
    const LaserScan scan = cast_scan(r, laser_rng[static_cast<std::size_t>(r)]);
    const Pose2& pose = scan.pose_believed;
    for (Eigen::Index k = 0; k < scan.ranges.size(); ++k) {
      const double range = scan.ranges[k];
      if (!std::isfinite(range)) continue;
      const double a = pose.z() + scan.angle_min + static_cast<double>(k) * scan.angle_increment;
      const Vector2d q(pose.x() + range * std::cos(a), pose.y() + range * std::sin(a));
      bool near = false;
      for (Eigen::Index i = 0; i < n && !near; ++i) {
        const Vector2d centre = P.row(i).transpose() - scene.object.s1 * Vector2d(std::cos(theta[i]), std::sin(theta[i]));
        near = (q - centre).squaredNorm() <= cull2;
      }
      if (!near) continue;
      if (spacing > 0.0) {
        const std::int64_t cx = static_cast<std::int64_t>(std::floor(q.x() / spacing));
        const std::int64_t cy = static_cast<std::int64_t>(std::floor(q.y() / spacing));
        const std::int64_t key = static_cast<std::int64_t>((static_cast<std::uint64_t>(cx) << 32) ^ (static_cast<std::uint64_t>(cy) & 0xffffffffull));
        if (!cells.insert(key).second) continue;
      }
      scan_points.row(count++) = q.transpose();
    }
  }

  const OptimizerResult out = optimizer->optimize(P, theta, scan_points.topRows(count), l0p, l0q);
  const auto wall1 = std::chrono::steady_clock::now();

  set_path(out.object_poses, out.P, out.Q, pre_index);
  ReplanRecord rec;
  rec.time = time;
  rec.P = out.P;
  rec.Q = out.Q;
  rec.theta = out.theta;
  rec.obstacle_points = static_cast<int>(count);
  rec.active_points = out.active_points;
  rec.wall_time = std::chrono::duration<double>(wall1 - wall0).count();
  res.optimizer_wall_time += rec.wall_time;
  res.replans_log.push_back(std::move(rec));
  ++res.replans;
}

void Simulator::Impl::advance_carrot() {
  const Eigen::Index m = path_poses.rows();
  const Pose2 ref = reference_pose(sigma);
  double lag = 0.0;
  for (int i = 0; i < 2; ++i) lag = std::max(lag, (robot_setpoint(ref, i) - robot_believed(i).head<2>()).norm());
  if (lag > scene.controller.lookahead) return;  // wait for the robots
  // Brake toward the end: the carrot is never faster than a robot that decelerates at half
  // its limit could stop within the remaining path, so the robots do not overshoot the goal.
  double remaining = 0.0;
  for (Eigen::Index j = static_cast<Eigen::Index>(std::floor(sigma)); j + 1 < m; ++j)
    remaining += seg_len[j] * (j == static_cast<Eigen::Index>(std::floor(sigma)) ? 1.0 - (sigma - std::floor(sigma)) : 1.0);
  const double v_stop = std::sqrt(scene.robot.max_acceleration * remaining);
  double budget = std::min(scene.controller.cruise_speed, std::max(v_stop, 0.02)) * dt;
  while (budget > 0.0 && sigma < static_cast<double>(m - 1)) {
    const Eigen::Index j = static_cast<Eigen::Index>(std::floor(sigma));
    const double f = sigma - static_cast<double>(j);
    const double len = seg_len[j];
    const double rest = (1.0 - f) * len;
    if (len <= 1e-12 || budget >= rest) {
      budget -= std::max(rest, 0.0);
      sigma = static_cast<double>(j + 1);
    } else {
      sigma += budget / len;
      budget = 0.0;
    }
  }
}

double Simulator::Impl::object_clearance(const Pose2& pose, Vector2d* witness) {
  const double L = scene.object.length, H = scene.object.width;
  double best = kInf;
  std::size_t best_poly = polygon_bounds.size(), best_circle = circle_bounds.size();
  // Start with the obstacle that was closest last time: a good bound prunes most of the rest.
  const auto try_polygon = [&](std::size_t k) {
    const Bound& b = polygon_bounds[k];
    if ((pose.head<2>() - b.center).norm() - object_radius - b.radius >= best) return;
    // Tighter for long walls, whose bounding circles are large: the clearance is at least
    // the centre's distance to the polygon minus the object's half-diagonal.
    if (detail::point_polygon_signed_distance(pose.head<2>(), truth.polygons[k].vertices, nullptr) - object_radius >= best)
      return;
    const double d = rectangle_polygon_clearance(pose, L, H, truth.polygons[k]);
    if (d < best) {
      best = d;
      best_poly = k;
      best_circle = circle_bounds.size();
    }
  };
  if (last_closest_polygon < polygon_bounds.size()) try_polygon(last_closest_polygon);
  for (std::size_t k = 0; k < polygon_bounds.size(); ++k) try_polygon(k);
  for (std::size_t k = 0; k < circle_bounds.size(); ++k) {
    const Bound& b = circle_bounds[k];
    if ((pose.head<2>() - b.center).norm() - object_radius - b.radius >= best) continue;
    const double d = rectangle_circle_clearance(pose, L, H, truth.circles[k]);
    if (d < best) {
      best = d;
      best_circle = k;
      best_poly = polygon_bounds.size();
    }
  }
  if (best_poly < polygon_bounds.size()) last_closest_polygon = best_poly;
  if (witness && std::isfinite(best)) {
    // The certificate names the closest obstacle point; ask it about the closest obstacle only.
    Obstacles one;
    if (best_poly < polygon_bounds.size()) one.polygons.push_back(truth.polygons[best_poly]);
    else if (best_circle < circle_bounds.size()) one.circles.push_back(truth.circles[best_circle]);
    PoseMatrix p(1, 3);
    p.row(0) = pose.transpose();
    *witness = certify_path(p, L, H, one).witness_point;
  }
  return best;
}

double Simulator::Impl::robot_clearance(const Vector2d& center, Vector2d* witness) const {
  const double r = scene.robot.radius;
  // detail::disc_clearance, with the polygons' bounding circles skipping the far ones.
  double best = kInf;
  Vector2d q;
  for (std::size_t k = 0; k < polygon_bounds.size(); ++k) {
    const Bound& b = polygon_bounds[k];
    if ((center - b.center).norm() - r - b.radius >= best) continue;
    detail::keep_closest(detail::point_polygon_signed_distance(center, truth.polygons[k].vertices, &q) - r, q, &best,
                         witness);
  }
  for (const Circle& c : truth.circles) detail::keep_closest(detail::disc_circle_clearance(center, r, c, &q), q, &best, witness);
  return best;
}

void Simulator::Impl::physics_period(double* clear, double* rclear, double* form, double* force) {
  const SimulationSettings& m = scene.simulation;
  const double a_max = scene.robot.max_acceleration;
  *clear = kInf;
  *rclear = kInf;
  *form = 0.0;
  *force = 0.0;
  Vector2d prev_centre = world->object_pose().head<2>();
  for (int k = 0; k < substeps; ++k) {
    // Acceleration limit, applied jointly so both robots keep the ratio of their commands.
    const Vector2d d0 = v_target[0] - v_cmd[0], d1 = v_target[1] - v_cmd[1];
    const double dmax = std::max(d0.norm(), d1.norm());
    const double f = dmax > 0.0 ? std::min(1.0, a_max * dt_phys / dmax) : 0.0;
    v_cmd[0] += f * d0;
    v_cmd[1] += f * d1;
    if (!world->attached()) v_cmd = {Vector2d::Zero(), Vector2d::Zero()};
    world->set_robot_velocity(0, v_cmd[0]);
    world->set_robot_velocity(1, v_cmd[1]);
    world->step(dt_phys, m.velocity_iterations, m.position_iterations);
    time += dt_phys;

    const Pose2 obj = world->object_pose();
    res.path_length += (obj.head<2>() - prev_centre).norm();
    prev_centre = obj.head<2>();

    // Exact clearances (double) at the true poses.
    Vector2d w = obj.head<2>();
    const double c = object_clearance(obj, nullptr);
    *clear = std::min(*clear, c);
    if (c <= 0.0 && !object_in_collision) {
      object_clearance(obj, &w);
      res.events.push_back(SimulationEvent{time, EventKind::object_collision, w, -1, c});
      res.object_collided = true;
    }
    object_in_collision = c <= 0.0;
    for (int i = 0; i < 2; ++i) {
      Vector2d wr;
      const double d = robot_clearance(world->robot_position(i), &wr);
      *rclear = std::min(*rclear, d);
      if (d <= 0.0 && !robot_in_collision[static_cast<std::size_t>(i)]) {
        res.events.push_back(SimulationEvent{time, EventKind::robot_collision, wr, i, d});
        res.robot_collided = true;
      }
      robot_in_collision[static_cast<std::size_t>(i)] = d <= 0.0;
    }

    // A collision that ends the run takes precedence over what it does to the joints.
    if (m.stop_on_collision && (c <= 0.0 || *rclear <= 0.0)) {
      collision_stop = true;
      break;
    }

    // Formation and joint load: past a threshold the object falls off.
    if (world->attached()) {
      const double fe = std::abs((world->robot_position(1) - world->robot_position(0)).norm() - C);
      const double jf = std::max(world->joint_force(0, 1.0 / dt_phys), world->joint_force(1, 1.0 / dt_phys));
      *form = std::max(*form, fe);
      *force = std::max(*force, jf);
      if (fe > m.max_formation_error || jf > m.max_joint_force) {
        world->detach();
        res.dropped = true;
        res.events.push_back(SimulationEvent{time, EventKind::dropped, obj.head<2>(), -1,
                                             fe > m.max_formation_error ? fe : jf});
        break;
      }
    }
  }
}

void Simulator::Impl::update_state() {
  st.time = time;
  st.step = steps;
  st.object_true = world->object_pose();
  st.robot1_true = robot_true(0);
  st.robot2_true = robot_true(1);
  st.robot1_believed = robot_believed(0);
  st.robot2_believed = robot_believed(1);
  st.object_believed = object_believed();
  st.object_reference = reference_pose(sigma);
  st.progress = sigma;
  st.replans = res.replans;
  st.finished = finished;
  st.reached_goal = res.reached_goal;
  st.collided = res.object_collided || res.robot_collided;
  st.dropped = res.dropped;
}

void Simulator::Impl::record() {
  const auto pose = [](std::vector<double>& b, const Pose2& p) {
    b.push_back(p.x());
    b.push_back(p.y());
    b.push_back(p.z());
  };
  buf_t.push_back(st.time);
  pose(buf_obj_true, st.object_true);
  pose(buf_obj_bel, st.object_believed);
  pose(buf_obj_ref, st.object_reference);
  pose(buf_r1t, st.robot1_true);
  pose(buf_r2t, st.robot2_true);
  pose(buf_r1b, st.robot1_believed);
  pose(buf_r2b, st.robot2_believed);
  buf_clear.push_back(st.clearance);
  buf_rclear.push_back(st.robot_clearance);
  buf_form.push_back(st.formation_error);
  buf_force.push_back(st.joint_force);
}

void Simulator::Impl::finish(EventKind kind, const Vector2d& where, double value, bool add_event) {
  if (finished) return;
  finished = true;
  if (add_event) res.events.push_back(SimulationEvent{time, kind, where, -1, value});
  if (kind == EventKind::timeout) res.timed_out = true;
  if (kind == EventKind::stopped) res.stopped = true;
  const Pose2 obj = world->object_pose();
  res.goal_position_error = (obj.head<2>() - scene.goal.head<2>()).norm();
  res.goal_heading_error = std::abs(wrap_angle(obj.z() - scene.goal.z()));
  res.reached_goal = !res.dropped && res.goal_position_error <= scene.controller.goal_tolerance &&
                     res.goal_heading_error <= scene.controller.goal_heading_tolerance;
}

Simulator::Simulator(const Scene& scene) {
  scene.validate();
  impl_ = std::make_unique<Impl>(scene);
}

Simulator::~Simulator() = default;

bool Simulator::step() {
  Impl& s = *impl_;
  if (s.finished) return false;
  const auto wall0 = std::chrono::steady_clock::now();
  if (s.stop_requested.load()) {
    s.finish(EventKind::stopped, s.world->object_pose().head<2>(), 0.0);
    s.update_state();
    return false;
  }

  // 1. Scan and correct the remaining path at the replan rate.
  if (s.optimizer && s.steps % s.replan_every == 0) s.replan();

  // 2. Move the carrot and command the robots: feedforward + P on the believed positions.
  const Pose2 ref_old = s.reference_pose(s.sigma);
  s.advance_carrot();
  const Pose2 ref_new = s.reference_pose(s.sigma);
  const RobotSpec& rb = s.scene.robot;
  for (int i = 0; i < 2; ++i) {
    const Vector2d sp_new = s.robot_setpoint(ref_new, i), sp_old = s.robot_setpoint(ref_old, i);
    const Vector2d ff = (sp_new - sp_old) / s.dt;
    s.v_target[static_cast<std::size_t>(i)] = ff + s.scene.controller.kp * (sp_new - s.robot_believed(i).head<2>());
  }
  // One speed limit for both: scaling them together keeps the commanded motion rigid.
  const double vmax = std::max(s.v_target[0].norm(), s.v_target[1].norm());
  if (vmax > rb.max_speed) {
    s.v_target[0] *= rb.max_speed / vmax;
    s.v_target[1] *= rb.max_speed / vmax;
  }

  // 3. Physics at the physics rate.
  std::array<Vector2d, 2> before{{s.world->robot_position(0), s.world->robot_position(1)}};
  double clear, rclear, form, force;
  s.physics_period(&clear, &rclear, &form, &force);
  ++s.steps;
  s.time = static_cast<double>(s.steps) * s.dt;  // no drift from summing dt_phys

  // 4. Odometry: the believed poses drift with the distance each robot travelled.
  for (int i = 0; i < 2; ++i)
    s.drift[static_cast<std::size_t>(i)].advance((s.world->robot_position(i) - before[static_cast<std::size_t>(i)]).norm());

  // 5. Bookkeeping.
  s.st.clearance = clear;
  s.st.robot_clearance = rclear;
  s.st.formation_error = form;
  s.st.joint_force = force;
  s.res.min_clearance = std::min(s.res.min_clearance, clear);
  s.res.min_robot_clearance = std::min(s.res.min_robot_clearance, rclear);
  s.res.max_formation_error = std::max(s.res.max_formation_error, form);
  s.res.max_joint_force = std::max(s.res.max_joint_force, force);

  const Pose2 obj = s.world->object_pose();
  const bool collided_now = clear <= 0.0 || rclear <= 0.0;
  if (s.res.dropped) {
    s.finish(EventKind::dropped, obj.head<2>(), form, /*add_event=*/false);  // recorded where it happened
  } else if (s.collision_stop || (collided_now && s.scene.simulation.stop_on_collision)) {
    s.finish(EventKind::stopped, obj.head<2>(), std::min(clear, rclear));
  } else {
    const Pose2 bel = s.object_believed();
    const bool at_end = s.sigma >= static_cast<double>(s.path_poses.rows() - 1);
    if (at_end && (bel.head<2>() - s.scene.goal.head<2>()).norm() <= s.scene.controller.goal_tolerance &&
        std::abs(wrap_angle(bel.z() - s.scene.goal.z())) <= s.scene.controller.goal_heading_tolerance) {
      s.finish(EventKind::goal_reached, obj.head<2>(), (bel.head<2>() - s.scene.goal.head<2>()).norm());
    } else if (s.time >= s.scene.simulation.timeout - 1e-12) {
      s.finish(EventKind::timeout, obj.head<2>(), s.time);
    }
  }
  s.update_state();
  s.record();
  s.wall_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return !s.finished;
}

SimulationResult Simulator::run(const SimulationObserver& observer) {
  while (!impl_->finished) {
    const long before = impl_->steps;
    const bool more = step();
    if (observer && impl_->steps != before) observer(impl_->st);
    if (!more) break;
  }
  return result();
}

LaserScan Simulator::scan(int robot) const {
  if (robot != 0 && robot != 1) throw std::out_of_range("robot must be 0 or 1, got " + std::to_string(robot));
  return impl_->cast_scan(robot, impl_->external_rng);
}

SimulationState Simulator::state() const { return impl_->st; }

void Simulator::request_stop() { impl_->stop_requested.store(true); }

bool Simulator::finished() const { return impl_->finished; }

const Scene& Simulator::scene() const { return impl_->scene; }

void Simulator::set_formation_offset(double offset) {
  require_finite("offset", offset);
  impl_->formation_offset = offset;
}

SimulationResult Simulator::result() const {
  const Impl& s = *impl_;
  SimulationResult r = s.res;
  const Eigen::Index T = static_cast<Eigen::Index>(s.buf_t.size());
  const auto vec = [&](const std::vector<double>& b) { return VectorXd(Eigen::Map<const VectorXd>(b.data(), T)); };
  const auto poses = [&](const std::vector<double>& b) { return PoseMatrix(Eigen::Map<const PoseMatrix>(b.data(), T, 3)); };
  r.t = vec(s.buf_t);
  r.object_true = poses(s.buf_obj_true);
  r.object_believed = poses(s.buf_obj_bel);
  r.object_reference = poses(s.buf_obj_ref);
  r.robot1_true = poses(s.buf_r1t);
  r.robot2_true = poses(s.buf_r2t);
  r.robot1_believed = poses(s.buf_r1b);
  r.robot2_believed = poses(s.buf_r2b);
  r.clearance = vec(s.buf_clear);
  r.robot_clearance = vec(s.buf_rclear);
  r.formation_error = vec(s.buf_form);
  r.joint_force = vec(s.buf_force);
  r.collided = r.object_collided || r.robot_collided;
  r.time = s.time;
  r.wall_time = s.wall_time;
  r.real_time_factor = s.wall_time > 0.0 ? s.time / s.wall_time : 0.0;
  r.object_robot_contacts = s.world->contacts().object_robot;
  if (!s.finished) {
    const Pose2 obj = s.world->object_pose();
    r.goal_position_error = (obj.head<2>() - s.scene.goal.head<2>()).norm();
    r.goal_heading_error = std::abs(wrap_angle(obj.z() - s.scene.goal.z()));
  }
  return r;
}

SimulationResult simulate(const Scene& scene, const SimulationObserver& observer) {
  Simulator sim(scene);
  return sim.run(observer);
}

}  // namespace hyperspring
