// The movers in the closed loop (mover_system.hpp, docs/movers.md).
#include "sim/mover_system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/random_streams.hpp"

namespace hyperspring::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// A contact is the formation's doing when the touching body moved towards the mover faster than this [m/s].
constexpr double kApproachSpeed = 0.02;
/// Contacts of the same mover and body closer in time than this are one contact [s].
constexpr double kContactDebounce = 0.5;

std::uint64_t mover_seed(std::uint64_t seed, std::size_t index) {
  return splitmix64(stream_seed(seed, Stream::movers) ^ splitmix64(static_cast<std::uint64_t>(index) + 1));
}

}  // namespace

MoverSystem::MoverSystem(const Scene& scene, const Obstacles& truth, double robot_radius)
    : specs_(scene.movers), sep_(scene.separation), truth_(truth), lower_(scene.workspace.lower),
      upper_(scene.workspace.upper), length_(scene.object.length), width_(scene.object.width),
      robot_radius_(robot_radius) {
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const MoverSpec& m = specs_[i];
    models_.push_back(find_motion_model(m.model).make(m, mover_seed(scene.seed, i)));
    MoverState st;
    st.position = m.start;
    st.heading = m.heading;
    states_.push_back(st);
    poses_.emplace_back(m.start.x(), m.start.y(), m.heading);
  }
  last_contact_.assign(specs_.size(), {{-kInf, -kInf, -kInf}});
}

std::vector<MoverShape> MoverSystem::shapes() const {
  std::vector<MoverShape> out;
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    MoverShape s;
    s.disc = specs_[i].kind == MoverKind::person;
    s.radius = specs_[i].radius;
    s.length = specs_[i].length;
    s.width = specs_[i].width;
    s.pose = poses_[i];
    out.push_back(s);
  }
  return out;
}

MoverView MoverSystem::view(const Box2dWorld& world) const {
  MoverView v;
  v.object = world.object_pose();
  v.length = length_;
  v.width = width_;
  v.robots = {{world.robot_position(0), world.robot_position(1)}};
  v.robot_radius = robot_radius_;
  v.lower = lower_;
  v.upper = upper_;
  v.obstacles = &truth_;
  return v;
}

void MoverSystem::before_step(double time, double dt, Box2dWorld& world) {
  const MoverView v = view(world);
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    MoverState& st = states_[i];
    st.velocity = models_[i]->velocity(time, dt, st, v);
    st.position += dt * st.velocity;
    if (st.velocity.norm() > 1e-9) st.heading = std::atan2(st.velocity.y(), st.velocity.x());
    poses_[i] = Pose2(st.position.x(), st.position.y(), st.heading);
    world.move_mover(i, poses_[i], dt);
  }
}

void MoverSystem::after_step(double time, Box2dWorld& world, Recorder& recorder) {
  for (const MoverContact& c : world.take_mover_contacts()) attribute(time, c, recorder);
  const MoverView v = view(world);
  distance_ = kInf;
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const double d = mover_formation_distance(specs_[i], states_[i], v);
    distance_ = std::min(distance_, d);
    if (specs_[i].kind == MoverKind::person) min_person_ = std::min(min_person_, d);
  }
  min_distance_ = std::min(min_distance_, distance_);
}

// The formation's doing when its touching body moved towards the mover; the mover's otherwise.
void MoverSystem::attribute(double time, const MoverContact& c, Recorder& recorder) {
  double& last = last_contact_.at(static_cast<std::size_t>(c.mover))[static_cast<std::size_t>(c.body + 1)];
  const bool repeat = time - last < kContactDebounce;
  last = time;
  if (repeat) return;
  const double approach = c.formation_velocity.dot(c.normal);
  const EventKind kind = approach > kApproachSpeed ? EventKind::mover_hit : EventKind::mover_walk_in;
  recorder.add_event(SimulationEvent{time, kind, c.point, c.body, approach});
}

bool MoverSystem::hold(double time, double dt, Recorder& recorder, const Vector2d& where) {
  if (!active() || !sep_.enabled) return false;
  const double d = distance_;
  if (!stopped_ && d <= sep_.protective_distance) {
    stopped_ = true;
    clear_for_ = 0.0;
    recorder.add_event(SimulationEvent{time, EventKind::protective_stop, where, -1, d});
  } else if (stopped_) {
    clear_for_ = d > sep_.protective_distance + sep_.resume_margin ? clear_for_ + dt : 0.0;
    if (clear_for_ >= sep_.resume_after) {
      stopped_ = false;
      recorder.add_event(SimulationEvent{time, EventKind::separation_resumed, where, -1, d});
    }
  }
  const double span = sep_.warning_distance - sep_.protective_distance;
  scale_ = std::clamp((d - sep_.protective_distance) / span, sep_.min_speed_fraction, 1.0);
  const bool giving_way = stopped_ || scale_ < 1.0;
  if (giving_way && !gave_way_now_) ++gave_way_;
  gave_way_now_ = giving_way;
  if (stopped_) time_stopped_ += dt;
  return stopped_;
}

void MoverSystem::scale(std::array<Vector2d, 2>* velocity) const {
  if (!active() || !sep_.enabled || scale_ >= 1.0) return;
  for (Vector2d& v : *velocity) v *= scale_;
}

void MoverSystem::report(SimulationResult& r) const {
  r.gave_way = gave_way_;
  r.time_stopped = time_stopped_;
  r.min_mover_distance = min_distance_;
  r.min_person_distance = min_person_;
  r.time_to_goal = kInf;
  if (r.reached_goal)
    for (const SimulationEvent& e : r.events)
      if (e.kind == EventKind::goal_reached) r.time_to_goal = e.time;
}

}  // namespace hyperspring::detail
