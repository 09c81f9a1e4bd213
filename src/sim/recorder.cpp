// The recorder (time series, events, replans) and SimulationResult's own methods.
#include "sim/recorder.hpp"

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <utility>

namespace hyperspring {

namespace {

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

}  // namespace

VectorXd SimulationResult::replan_wall_times() const {
  VectorXd w(static_cast<Eigen::Index>(replans_log.size()));
  for (std::size_t i = 0; i < replans_log.size(); ++i) w[static_cast<Eigen::Index>(i)] = replans_log[i].wall_time;
  return w;
}

std::uint64_t SimulationResult::hash() const {
  Fnv1a f;
  f.matrix(t);
  for (const PoseMatrix* p : {&object_true, &object_believed, &object_reference, &robot1_true, &robot2_true,
                              &robot1_believed, &robot2_believed})
    f.matrix(*p);
  for (const VectorXd* v : {&clearance, &robot_clearance, &formation_error, &joint_force}) f.matrix(*v);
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

namespace detail {

Recorder::Recorder(std::size_t expected_rows, std::size_t max_rows)
    : max_rows_(std::max<std::size_t>(2, max_rows & ~std::size_t{1})) {
  expected_rows = std::min(expected_rows, max_rows_);
  for (std::vector<double>* b : {&t_, &clear_, &rclear_, &form_, &force_, &loc_rej_}) b->reserve(expected_rows);
  for (std::vector<double>* b : {&obj_true_, &obj_bel_, &obj_ref_, &r1t_, &r2t_, &r1b_, &r2b_})
    b->reserve(3 * expected_rows);
  loc_std_.reserve(6 * expected_rows);
}

void Recorder::record(const SimulationState& st) {
  const auto pose = [](std::vector<double>& b, const Pose2& p) {
    b.push_back(p.x());
    b.push_back(p.y());
    b.push_back(p.z());
  };
  if (calls_++ % stride_ != 0) return;
  if (t_.size() >= max_rows_) decimate();
  t_.push_back(st.time);
  pose(obj_true_, st.object_true);
  pose(obj_bel_, st.object_believed);
  pose(obj_ref_, st.object_reference);
  pose(r1t_, st.robot1_true);
  pose(r2t_, st.robot2_true);
  pose(r1b_, st.robot1_believed);
  pose(r2b_, st.robot2_believed);
  clear_.push_back(st.clearance);
  rclear_.push_back(st.robot_clearance);
  form_.push_back(st.formation_error);
  force_.push_back(st.joint_force);
  loc_rej_.push_back(static_cast<double>(st.localization_rejected));
  loc_std_.insert(loc_std_.end(), st.localization_std.begin(), st.localization_std.end());
  if (movers_src_)
    for (const Pose2& p : *movers_src_) pose(movers_, p);
}

void Recorder::decimate() {
  const auto keep_even = [](std::vector<double>& b, std::size_t width) {
    const std::size_t rows = b.size() / width;
    std::size_t out = 0;
    for (std::size_t r = 0; r < rows; r += 2)
      for (std::size_t j = 0; j < width; ++j) b[out++] = b[r * width + j];
    b.resize(out);
  };
  for (std::vector<double>* b : {&t_, &clear_, &rclear_, &form_, &force_, &loc_rej_}) keep_even(*b, 1);
  for (std::vector<double>* b : {&obj_true_, &obj_bel_, &obj_ref_, &r1t_, &r2t_, &r1b_, &r2b_}) keep_even(*b, 3);
  keep_even(loc_std_, 6);
  if (movers_src_ && !movers_src_->empty()) keep_even(movers_, 3 * movers_src_->size());
  stride_ *= 2;
}

void Recorder::add_event(const SimulationEvent& event) {
  summary_.events.push_back(event);
  switch (event.kind) {
    case EventKind::object_collision: summary_.object_collided = true; break;
    case EventKind::robot_collision: summary_.robot_collided = true; break;
    case EventKind::dropped: summary_.dropped = true; break;
    case EventKind::timeout: summary_.timed_out = true; break;
    case EventKind::stopped: summary_.stopped = true; break;
    case EventKind::aborted: summary_.aborted = true; break;
    case EventKind::emergency_stop: break;
    case EventKind::uncertified_slowdown: break;
    case EventKind::uncertified_stop: ++summary_.uncertified_stops; break;
    case EventKind::goal_reached: break;  // reached_goal is judged on the true pose at the end
    case EventKind::global_replan: break;
    case EventKind::blocked: break;
    case EventKind::gave_up: break;
    case EventKind::mover_hit: ++summary_.mover_hits; break;
    case EventKind::mover_walk_in: ++summary_.mover_walk_ins; break;
    case EventKind::protective_stop: ++summary_.protective_stops; break;
    case EventKind::separation_resumed: break;
    case EventKind::guard_stop: break;
  }
}

void Recorder::add_replan(ReplanRecord record) {
  summary_.optimizer_wall_time += record.wall_time;
  summary_.replans_log.push_back(std::move(record));
  ++summary_.replans;
}

// The localisation error series, derived from the recorded poses (not hashed).
void Recorder::localization_series(SimulationResult& r) const {
  const Eigen::Index T = r.t.size();
  r.localization_error.resize(T, 2);
  r.object_localization_error.resize(T, 2);
  for (Eigen::Index k = 0; k < T; ++k) {
    r.localization_error(k, 0) = (r.robot1_believed.row(k).head<2>() - r.robot1_true.row(k).head<2>()).norm();
    r.localization_error(k, 1) = (r.robot2_believed.row(k).head<2>() - r.robot2_true.row(k).head<2>()).norm();
    r.object_localization_error(k, 0) = (r.object_believed.row(k).head<2>() - r.object_true.row(k).head<2>()).norm();
    r.object_localization_error(k, 1) = std::abs(std::remainder(r.object_believed(k, 2) - r.object_true(k, 2), 2.0 * kPi));
  }
  r.localization_rejections = VectorXd(Eigen::Map<const VectorXd>(loc_rej_.data(), T));
  using Std = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;
  r.localization_std = Std(Eigen::Map<const Std>(loc_std_.data(), T, 6));
  r.max_localization_error = T > 0 ? r.localization_error.maxCoeff() : 0.0;
}

SimulationResult Recorder::result() const {
  SimulationResult r = summary_;
  const Eigen::Index T = static_cast<Eigen::Index>(t_.size());
  const auto vec = [&](const std::vector<double>& b) { return VectorXd(Eigen::Map<const VectorXd>(b.data(), T)); };
  const auto poses = [&](const std::vector<double>& b) { return PoseMatrix(Eigen::Map<const PoseMatrix>(b.data(), T, 3)); };
  r.t = vec(t_);
  // Deliberately one line per series: the fields of SimulationResult, in its order.
  r.object_true = poses(obj_true_);
  r.object_believed = poses(obj_bel_);
  r.object_reference = poses(obj_ref_);
  r.robot1_true = poses(r1t_);
  r.robot2_true = poses(r2t_);
  r.robot1_believed = poses(r1b_);
  r.robot2_believed = poses(r2b_);
  r.clearance = vec(clear_);
  r.robot_clearance = vec(rclear_);
  r.formation_error = vec(form_);
  r.joint_force = vec(force_);
  r.collided = r.object_collided || r.robot_collided;
  const Eigen::Index mover_rows = static_cast<Eigen::Index>(movers_.size() / 3);
  r.movers = PoseMatrix(Eigen::Map<const PoseMatrix>(movers_.data(), mover_rows, 3));
  localization_series(r);
  return r;
}

namespace {
std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}
}  // namespace

void classify_outcome(SimulationResult& r, bool finished, const std::string& replan_reason,
                      const ControllerSettings& controller) {
  r.outcome_reason.clear();
  if (!finished) {
    r.outcome = "running";
    return;
  }
  if (r.reached_goal) {
    r.outcome = "reached";
    return;
  }
  EventKind last = EventKind::timeout;
  for (const SimulationEvent& e : r.events)
    if (e.kind != EventKind::global_replan && e.kind != EventKind::uncertified_slowdown &&
        e.kind != EventKind::uncertified_stop && e.kind != EventKind::emergency_stop && e.kind != EventKind::mover_hit &&
        e.kind != EventKind::mover_walk_in && e.kind != EventKind::protective_stop &&
        e.kind != EventKind::separation_resumed && e.kind != EventKind::guard_stop)
      last = e.kind;
  r.outcome = last == EventKind::blocked ? "blocked" : "failed";
  const std::string unc = " (" + std::to_string(r.uncertified_replans) + " uncertified replans)";
  if (last == EventKind::blocked || last == EventKind::gave_up) r.outcome_reason = replan_reason;
  else if (r.dropped) r.outcome_reason = "the object was dropped (formation error or joint force past its threshold)";
  else if (r.aborted) r.outcome_reason = "the safety monitor aborted the run";
  else if (r.stopped && r.collided) r.outcome_reason = "stopped at a collision";
  else if (r.stopped) r.outcome_reason = "stopped on request";
  else if (r.timed_out) r.outcome_reason = "timed out at " + fmt(r.time) + " s" + unc;
  else
    r.outcome_reason = "the robots believed the object at the goal; its true pose is " + fmt(r.goal_position_error) +
                       " m and " + fmt(r.goal_heading_error) + " rad off (tolerances " + fmt(controller.goal_tolerance) +
                       " m, " + fmt(controller.goal_heading_tolerance) + " rad)";
  if (r.collided && r.outcome_reason.find("collision") == std::string::npos) r.outcome_reason += "; it collided";
}

}  // namespace detail
}  // namespace hyperspring
