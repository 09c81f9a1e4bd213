// The closed loop: physics (Box2D via the private adapter) at the physics rate, control at the
// control rate, scans + path correction at the replan rate, all in simulated time. This file only
// orchestrates the parts, each a file of its own: box2d_world (the Box2D adapter, the only place
// Box2D and floats are seen), robot_model (how a robot drives), laser_sensor (scans with noise and
// dropouts), localizer (believed poses), formation_control (robot 2 from measured relative
// geometry), path_tracker (the carrot and the support commands), replanner (scans → correction →
// the corrected path), clearance_monitor (exact clearances, collisions, drops), mover_system
// (people, carts, forklifts; contacts attributed; speed and separation) and recorder (time
// series, events, replans, the result and its hash).
#include "hyperspring/sim/simulator.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

#include "common/validation.hpp"
#include "hyperspring/cancellation.hpp"
#include "hyperspring/formation.hpp"
#include "hyperspring/geometry/collision_certificate.hpp"
#include "sim/box2d_world.hpp"
#include "sim/clearance_monitor.hpp"
#include "sim/laser_sensor.hpp"
#include "sim/formation_control.hpp"
#include "sim/localizer.hpp"
#include "sim/mover_system.hpp"
#include "sim/path_tracker.hpp"
#include "sim/recorder.hpp"
#include "sim/replanner.hpp"
#include "sim/robot_model.hpp"
#include "sim/safety_system.hpp"
#include "geometry/geometry_kernel.hpp"
#include "sim/use_guard.hpp"

namespace hyperspring {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Control timing from the scene's rates.
struct Timing {
  double dt = 0.0;        // control period [s]
  int substeps = 1;       // physics steps per control period
  double dt_phys = 0.0;   // [s]
  long replan_every = 1;  // control steps between replans
};

Timing timing(const Scene& scene) {
  const ControllerSettings& c = scene.controller;
  Timing t;
  t.dt = 1.0 / c.control_rate;
  t.substeps = std::max(1, static_cast<int>(std::lround(scene.simulation.physics_rate / c.control_rate)));
  t.dt_phys = t.dt / t.substeps;
  t.replan_every = std::max(1L, std::lround(c.control_rate / c.replan_rate));
  return t;
}

std::size_t expected_rows(const Scene& scene) {
  return static_cast<std::size_t>(std::min(scene.simulation.timeout * scene.controller.control_rate + 2.0, 2e5));
}

/// Extremes of one control period.
struct PeriodStats {
  double clearance = kInf, robot_clearance = kInf, formation_error = 0.0, joint_force = 0.0;
};

}  // namespace

struct Simulator::Impl {
  Scene scene;
  Obstacles truth;  // the true obstacles' exact geometry
  Timing tm;
  double C = 0.0;  // robot distance [m]
  std::unique_ptr<detail::RobotModel> robot;
  detail::MoverSystem movers;  // none in the scene: never consulted
  std::unique_ptr<detail::Box2dWorld> world;
  detail::LaserSensor laser;
  std::unique_ptr<detail::Localizer> localizer;
  detail::FormationController formation;
  detail::ClearanceMonitor monitor;
  detail::Recorder recorder;
  detail::PathTracker tracker;
  std::unique_ptr<detail::Replanner> replanner;
  detail::CorrectionLatency latency;  // a correction under way (controller.latency)
  detail::SafetySystem safety;  // faults and the safety monitor (inactive: never consulted)

  // Run state.
  long steps = 0;
  double time = 0.0;
  bool finished = false;
  std::atomic<bool> stop_requested{false};
  std::atomic<std::thread::id> owner{};  ///< the thread inside step/run/scan/state/result, if any
  bool collision_stop = false;  // stop_on_collision fired in the last physics period
  bool at_hold = false;  // the carrot stood at an uncertified path's stop after the last control step
  bool external = false;  // command_supports was called: no replanner, no tracker, these velocities [m/s]
  std::array<Vector2d, 2> external_velocity{{Vector2d::Zero(), Vector2d::Zero()}};
  SimulationState st;
  double wall_time = 0.0;
  std::array<Pose2, 2> believed{{Pose2::Zero(), Pose2::Zero()}};  // what the robots act on (refresh_believed)
  std::array<Vector2d, 2> force{{Vector2d::Zero(), Vector2d::Zero()}};  // mean force on each robot, last period [N]

  explicit Impl(const Scene& s);

  Pose2 robot_true(int i) const { return robot->true_pose(*world, i); }
  Pose2 robot_believed(int i) const { return believed[static_cast<std::size_t>(i)]; }
  std::array<Pose2, 2> robots_true() const { return {{robot_true(0), robot_true(1)}}; }
  const std::array<Pose2, 2>& robots_believed() const { return believed; }
  /// After the localisation changed: the localised poses, then the formation's view of them.
  void refresh_believed() {
    const std::array<Pose2, 2> truth = robots_true();
    std::array<Pose2, 2> localized{{localizer->believed(0, truth[0]), localizer->believed(1, truth[1])}};
    if (safety.active()) localized = {{localized[0] + safety.jump(0), localized[1] + safety.jump(1)}};
    believed = formation.believed(localized, truth, world->object_pose().z(),
                                  {{localizer->variance(0), localizer->variance(1)}});
  }
  std::array<Vector2d, 2> robot_positions() const { return {{world->robot_position(0), world->robot_position(1)}}; }
  Pose2 object_believed() const {
    const Pose2 r1 = robot_believed(0), r2 = robot_believed(1);
    Pose2 p = object_pose_from_support(r1.head<2>(), formation_heading(r1.head<2>(), r2.head<2>()), scene.object.s1);
    // Keep the heading continuous with the physics body's (no 2π jumps in the series).
    const double ref = world->object_pose().z();
    p.z() = ref + detail::wrap_angle(p.z() - ref);
    return p;
  }

  void control();
  PeriodStats physics_period();
  void judge(const PeriodStats& period);
  void finish(EventKind kind, const Vector2d& where, double value, bool add_event = true);
  void update_state();
  void final_errors(SimulationResult& res) const;
  void react(const PeriodStats& period);
};

namespace {

std::unique_ptr<detail::Box2dWorld> make_world(const Scene& scene, const Obstacles& truth,
                                               const detail::RobotFootprint& footprint,
                                               std::vector<detail::MoverShape> movers) {
  detail::WorldConfig wc;
  wc.obstacles = truth;
  wc.object_length = scene.object.length;
  wc.object_width = scene.object.width;
  wc.object_mass = scene.object.mass;
  wc.s1 = scene.object.s1;
  wc.s2 = scene.object.s2;
  wc.robot_radius = footprint.radius;
  wc.robot_mass = footprint.mass;
  wc.robot_fixed_rotation = footprint.fixed_rotation;
  wc.object_pose = scene.start;
  wc.movers = std::move(movers);
  return std::make_unique<detail::Box2dWorld>(wc);
}

}  // namespace

Simulator::Impl::Impl(const Scene& s)
    : scene(s),
      truth(s.true_obstacles()),
      tm(timing(s)),
      C(s.object.s2 - s.object.s1),
      robot(detail::make_robot_model(s, s.robot.drive)),
      movers(s, truth, robot->footprint().radius),
      world(make_world(s, truth, robot->footprint(), movers.shapes())),
      laser(s.laser, s.seed),
      localizer(detail::make_localizer(s)),
      formation(s),
      monitor(truth, s.object.length, s.object.width, robot->footprint().radius),
      recorder(expected_rows(s)),
      tracker(s, tm.dt),
      latency(s.controller),
      safety(s, tm.dt) {
  if (safety.active()) laser.set_fault_filter(&safety);
  recorder.record_movers(&movers.poses());
  const PreplannedPath pre = scene.preplanned_path();
  replanner = std::make_unique<detail::Replanner>(scene, pre);
  VectorXd pre_index(pre.P.rows());
  for (Eigen::Index i = 0; i < pre_index.size(); ++i) pre_index[i] = static_cast<double>(i);
  tracker.set_path(pre.object_poses, pre.P, pre.Q, pre_index);

  SimulationResult& res = recorder.summary();
  res.preplanned = pre;
  const double L = scene.object.length, H = scene.object.width;
  res.preplanned_clearance_prior = certify_path(pre.object_poses, L, H, scene.prior_obstacles()).min_clearance;
  res.preplanned_clearance_true = certify_path(pre.object_poses, L, H, truth).min_clearance;

  // Row 0: the state at t = 0.
  Vector2d w = Vector2d::Zero();
  st.clearance = monitor.object_clearance(world->object_pose(), &w);
  st.robot_clearance = std::min(monitor.robot_clearance(world->robot_position(0), nullptr),
                                monitor.robot_clearance(world->robot_position(1), nullptr));
  res.min_clearance = st.clearance;
  res.min_robot_clearance = st.robot_clearance;
  res.localization_model = localizer->name();
  res.relative_formation = formation.relative();
  refresh_believed();
  update_state();
  recorder.record(st);
}

// Carrot and commands: feed-forward + P on the believed positions, through the robot model.
void Simulator::Impl::control() {
  // Emergency or protective stop: no carrot, zero command (the model decelerates).
  if (safety.holding() || movers.hold(time, tm.dt, recorder, world->object_pose().head<2>())) {
    detail::SupportCommand hold;
    hold.setpoint = {{believed[0].head<2>(), believed[1].head<2>()}};
    robot->command(hold, believed);
    return;
  }
  if (external) {  // commanded from outside (Simulator::command_supports): the velocities as given
    detail::SupportCommand ext;
    ext.velocity = external_velocity;
    for (std::size_t i = 0; i < 2; ++i) ext.setpoint[i] = believed[i].head<2>() + tm.dt * external_velocity[i];
    robot->command(ext, believed);
    return;
  }
  detail::SupportCommand command = tracker.step({{believed[0].head<2>(), believed[1].head<2>()}});
  // Nothing certified (adaptive): the carrot has come to the stop short of the first unclear pose.
  if (tracker.at_hold() && !at_hold)
    recorder.add_event(SimulationEvent{time, EventKind::uncertified_stop, world->object_pose().head<2>(), -1,
                                       tracker.hold_gap()});
  at_hold = tracker.at_hold();
  formation.comply(command, force, believed);
  movers.scale(&command.velocity);  // speed and separation: the warning field
  if (safety.active()) safety.apply_wheels(time, &command.velocity);
  robot->command(command, believed);
}

PeriodStats Simulator::Impl::physics_period() {
  const SimulationSettings& m = scene.simulation;
  SimulationResult& res = recorder.summary();
  PeriodStats p;
  Vector2d prev_centre = world->object_pose().head<2>();
  // Force on each robot (relative formation's compliance): mass × the velocity change the
  // joints and contacts imposed during the physics step, averaged over the period.
  const bool sense = formation.relative();
  const double mass = robot->footprint().mass;
  std::array<Vector2d, 2> f_sum{{Vector2d::Zero(), Vector2d::Zero()}};
  int sensed = 0;
  for (int k = 0; k < tm.substeps; ++k) {
    robot->apply(*world, tm.dt_phys);
    const std::array<Vector2d, 2> v_set{{world->robot_velocity(0), world->robot_velocity(1)}};
    if (movers.active()) movers.before_step(time, tm.dt_phys, *world);
    world->step(tm.dt_phys, m.velocity_iterations, m.position_iterations);
    time += tm.dt_phys;
    if (movers.active()) movers.after_step(time, *world, recorder);
    if (sense) {
      for (int i = 0; i < 2; ++i)
        f_sum[static_cast<std::size_t>(i)] += mass * (world->robot_velocity(i) - v_set[static_cast<std::size_t>(i)]) / tm.dt_phys;
      ++sensed;
    }

    const Pose2 obj = world->object_pose();
    res.path_length += (obj.head<2>() - prev_centre).norm();
    prev_centre = obj.head<2>();

    // Exact clearances (double) at the true poses.
    const detail::StepClearance c = monitor.check(time, obj, robot_positions(), recorder);
    p.clearance = std::min(p.clearance, c.object);
    for (double d : c.robot) p.robot_clearance = std::min(p.robot_clearance, d);

    // A collision that ends the run takes precedence over what it does to the joints.
    if (m.stop_on_collision && (c.object <= 0.0 || p.robot_clearance <= 0.0)) {
      collision_stop = true;
      break;
    }

    // Formation and joint load: past a threshold the object falls off.
    if (world->attached()) {
      const detail::JointLoad load = detail::ClearanceMonitor::joint_load(*world, C, 1.0 / tm.dt_phys, m);
      p.formation_error = std::max(p.formation_error, load.formation_error);
      p.joint_force = std::max(p.joint_force, load.joint_force);
      if (load.drop) {
        world->detach();
        recorder.add_event(SimulationEvent{time, EventKind::dropped, obj.head<2>(), -1, load.value});
        break;
      }
    }
  }
  if (sensed > 0) force = {{f_sum[0] / sensed, f_sum[1] / sensed}};
  return p;
}

// After a control period: extremes, then how (and whether) the run ends.
void Simulator::Impl::judge(const PeriodStats& p) {
  SimulationResult& res = recorder.summary();
  st.clearance = p.clearance;
  st.robot_clearance = p.robot_clearance;
  st.formation_error = p.formation_error;
  st.joint_force = p.joint_force;
  res.min_clearance = std::min(res.min_clearance, p.clearance);
  res.min_robot_clearance = std::min(res.min_robot_clearance, p.robot_clearance);
  res.max_formation_error = std::max(res.max_formation_error, p.formation_error);
  res.max_joint_force = std::max(res.max_joint_force, p.joint_force);

  const Pose2 obj = world->object_pose();
  const bool collided_now = p.clearance <= 0.0 || p.robot_clearance <= 0.0;
  const ControllerSettings& c = scene.controller;
  if (res.dropped) {
    finish(EventKind::dropped, obj.head<2>(), p.formation_error, /*add_event=*/false);  // recorded where it happened
  } else if (collision_stop || (collided_now && scene.simulation.stop_on_collision)) {
    finish(EventKind::stopped, obj.head<2>(), std::min(p.clearance, p.robot_clearance));
  } else {
    const Pose2 bel = object_believed();
    const double miss = (bel.head<2>() - scene.goal.head<2>()).norm();
    if ((external || tracker.at_end()) && miss <= c.goal_tolerance &&
        std::abs(detail::wrap_angle(bel.z() - scene.goal.z())) <= c.goal_heading_tolerance) {
      finish(EventKind::goal_reached, obj.head<2>(), miss);
    } else if (time >= scene.simulation.timeout - 1e-12) {
      finish(EventKind::timeout, obj.head<2>(), time);
    }
  }
}

// The safety monitor after a period: hold (emergency stop), resume or abort (faults.hpp).
void Simulator::Impl::react(const PeriodStats& p) {
  const double load = std::max(p.formation_error / scene.simulation.max_formation_error,
                               p.joint_force / scene.simulation.max_joint_force);
  const bool was_holding = safety.holding();
  // The path a few points ahead of the carrot: where resuming would head (the carrot itself sits
  // at the robots while they hold).
  const detail::SafetyAction a = safety.check(time, *world, laser, robots_true(), believed, object_believed(),
                                               tracker.reference_pose(tracker.sigma() + 3.0), load);
  const Vector2d where = world->object_pose().head<2>();
  if (safety.holding() && !was_holding)
    recorder.add_event(SimulationEvent{time, EventKind::emergency_stop, where, -1, load});
  if (a == detail::SafetyAction::abort) finish(EventKind::aborted, where, load);
}

void Simulator::Impl::update_state() {
  const SimulationResult& res = recorder.summary();
  st.time = time;
  st.step = steps;
  st.object_true = world->object_pose();
  st.robot1_true = robot_true(0);
  st.robot2_true = robot_true(1);
  st.robot1_believed = robot_believed(0);
  st.robot2_believed = robot_believed(1);
  st.object_believed = object_believed();
  st.object_reference = tracker.reference();
  st.progress = tracker.sigma();
  st.replans = res.replans;
  st.finished = finished;
  st.reached_goal = res.reached_goal;
  st.collided = res.object_collided || res.robot_collided;
  st.dropped = res.dropped;
  st.localization_std = detail::localization_std(*localizer);
}

// The believed object pose against the goal and against the truth.
void Simulator::Impl::final_errors(SimulationResult& res) const {
  const Pose2 obj = world->object_pose(), bel = object_believed();
  res.final_believed_position_error = (bel.head<2>() - scene.goal.head<2>()).norm();
  res.final_believed_heading_error = std::abs(detail::wrap_angle(bel.z() - scene.goal.z()));
  res.final_localization_error = (bel.head<2>() - obj.head<2>()).norm();
  res.final_localization_heading_error = std::abs(detail::wrap_angle(bel.z() - obj.z()));
}

void Simulator::Impl::finish(EventKind kind, const Vector2d& where, double value, bool add_event) {
  if (finished) return;
  finished = true;
  if (add_event) recorder.add_event(SimulationEvent{time, kind, where, -1, value});
  SimulationResult& res = recorder.summary();
  const Pose2 obj = world->object_pose();
  res.goal_position_error = (obj.head<2>() - scene.goal.head<2>()).norm();
  res.goal_heading_error = std::abs(detail::wrap_angle(obj.z() - scene.goal.z()));
  final_errors(res);
  res.reached_goal = !res.dropped && res.goal_position_error <= scene.controller.goal_tolerance &&
                     res.goal_heading_error <= scene.controller.goal_heading_tolerance;
}

Simulator::Simulator(const Scene& scene) : impl_((scene.validate(), std::make_unique<Impl>(scene))) {}

Simulator::~Simulator() = default;

bool Simulator::step() {
  Impl& s = *impl_;
  const UseGuard guard(s.owner);
  if (s.finished) return false;
  const auto wall0 = std::chrono::steady_clock::now();
  if (s.stop_requested.load()) {
    s.finish(EventKind::stopped, s.world->object_pose().head<2>(), 0.0);
    s.update_state();
    return false;
  }

  if (s.safety.active()) s.safety.begin_step(s.time, s.world->object_pose(), *s.world, s.monitor);

  // 0. Localisation: map correction when due (the model decides its rate).
  if (s.localizer->correct(s.steps, *s.world, s.robots_true(), &s.st.localization_rejected)) s.refresh_believed();

  // 1. Scan and correct at the replan rate or when a mover track asks (during a correction, ticks only scan and guard).
  if (!s.external && s.replanner->enabled() && (s.steps % s.tm.replan_every == 0 ||
       (!s.latency.busy() && s.replanner->track(s.time, s.robots_true(), s.robots_believed(), *s.world, s.laser))))
    s.latency.start(*s.replanner, s.time, s.robots_true(), s.robots_believed(), *s.world, s.laser, s.tracker, s.recorder);
  s.latency.apply_if_due(s.time, s.believed[0].head<2>(), s.tracker, s.recorder);
  // Global replanning found no way on, or gave up: the run ends here (outcome_reason says why).
  if (!s.latency.busy() && s.replanner->verdict() != detail::ReplanVerdict::none) {
    s.finish(s.replanner->verdict() == detail::ReplanVerdict::blocked ? EventKind::blocked : EventKind::gave_up,
             s.world->object_pose().head<2>(), 0.0);
    s.update_state();
    return false;
  }

  // 2. Move the carrot and command the robots.
  s.control();

  // 3. Physics at the physics rate.
  const std::array<Vector2d, 2> before = s.robot_positions();
  const PeriodStats period = s.physics_period();
  ++s.steps;
  s.time = static_cast<double>(s.steps) * s.tm.dt;  // no drift from summing dt_phys

  // 4. Odometry: the believed poses drift with the distance each robot travelled.
  const std::array<Vector2d, 2> after = s.robot_positions();
  s.localizer->advance({{(after[0] - before[0]).norm(), (after[1] - before[1]).norm()}});
  s.refresh_believed();

  // 5. Bookkeeping and the end of the run.
  s.judge(period);
  if (s.safety.monitoring() && !s.finished) s.react(period);
  s.update_state();
  s.recorder.record(s.st);
  s.wall_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return !s.finished;
}

SimulationResult Simulator::run(const SimulationObserver& observer) {
  const UseGuard guard(impl_->owner);
  while (!impl_->finished) {
    poll_cancellation();
    const long before = impl_->steps;
    const bool more = step();
    if (observer && impl_->steps != before) observer(impl_->st);
    if (!more) break;
  }
  return result();
}

LaserScan Simulator::scan(int robot) const {
  if (robot != 0 && robot != 1) throw std::out_of_range("robot must be 0 or 1, got " + std::to_string(robot));
  const Impl& s = *impl_;
  const UseGuard guard(impl_->owner);
  return s.laser.scan_external(*s.world, robot, s.time, s.robot_true(robot), s.robot_believed(robot));
}

SimulationState Simulator::state() const {
  const UseGuard guard(impl_->owner);
  return impl_->st;
}

void Simulator::command_supports(const Vector2d& v1, const Vector2d& v2) {
  const UseGuard guard(impl_->owner);
  for (const double v : {v1.x(), v1.y(), v2.x(), v2.y()}) require_finite("support velocity", v);
  impl_->external = true;
  impl_->external_velocity = {{v1, v2}};
}

void Simulator::request_stop() { impl_->stop_requested.store(true); }

bool Simulator::finished() const { return impl_->finished; }
const Scene& Simulator::scene() const { return impl_->scene; }

void Simulator::set_formation_offset(double offset) {
  require_finite("offset", offset);
  impl_->tracker.set_formation_offset(offset);
}

SimulationResult Simulator::result() const {
  const Impl& s = *impl_;
  const UseGuard guard(impl_->owner);
  SimulationResult r = s.recorder.result();
  r.time = s.time;
  r.wall_time = s.wall_time;
  r.real_time_factor = s.wall_time > 0.0 ? s.time / s.wall_time : 0.0;
  r.object_robot_contacts = s.world->contacts().object_robot;
  if (!s.finished) {
    const Pose2 obj = s.world->object_pose();
    r.goal_position_error = (obj.head<2>() - s.scene.goal.head<2>()).norm();
    r.goal_heading_error = std::abs(detail::wrap_angle(obj.z() - s.scene.goal.z()));
    s.final_errors(r);
  }
  detail::report_localization(*s.localizer, r);
  r.safety_log = s.safety.log();
  s.movers.report(r);
  detail::classify_outcome(r, s.finished, s.replanner->reason(), s.scene.controller);
  return r;
}

SimulationResult simulate(const Scene& scene, const SimulationObserver& observer) {
  Simulator sim(scene);
  return sim.run(observer);
}

}  // namespace hyperspring
