// The movers' motion models (mover_models.hpp), registered by name:
//   waypoints          start → waypoints (→ start, round again with `loop`) at `speed`
//   constant_velocity  straight at `speed`, a random turn every `turn_interval` (N(0, turn_std)),
//                      reflected off the workspace's bounds and the true obstacles
//   social_force       the waypoint route as the goal of a Helbing walker: relaxation towards the
//                      desired velocity plus exponential repulsion of the object, both robots and
//                      the true obstacles; the formation's also steers it round (sidestep)
#include "sim/mover_models.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "geometry/geometry_kernel.hpp"
#include "hyperspring/geometry/collision_certificate.hpp"
#include "sim/random_streams.hpp"

namespace hyperspring::detail {

namespace {

// The route of waypoints and social_force: start, the waypoints, and back to start when looping.
class Route {
 public:
  explicit Route(const MoverSpec& s) : loop_(s.loop) {
    points_.push_back(s.start);
    for (Eigen::Index i = 0; i < s.waypoints.rows(); ++i) points_.push_back(s.waypoints.row(i).transpose());
  }
  /// The point being walked to, after passing every point within `reach` [m] of `p`; none at the end.
  const Vector2d* target(const Vector2d& p, double reach) {
    while (next_ < points_.size() && (points_[next_] - p).norm() <= reach) advance();
    return next_ < points_.size() ? &points_[next_] : nullptr;
  }
  /// Gives up the point being walked to: on to the next one.
  void skip() { advance(); }

 private:
  void advance() {
    ++next_;
    if (next_ == points_.size() && loop_ && points_.size() > 1) next_ = 0;
    ++passed_;
    if (passed_ > 4 * points_.size()) next_ = points_.size();  // all points coincide: stand
  }
  std::vector<Vector2d> points_;
  std::size_t next_ = 1;
  std::size_t passed_ = 0;
  bool loop_;
};

class WaypointModel final : public MotionModel {
 public:
  explicit WaypointModel(const MoverSpec& s) : route_(s), speed_(s.speed), start_time_(s.start_time) {}
  Vector2d velocity(double time, double dt, const MoverState& st, const MoverView&) override {
    if (time < start_time_ || speed_ <= 0.0) return Vector2d::Zero();
    const Vector2d* goal = route_.target(st.position, 1e-9);
    if (!goal) return Vector2d::Zero();
    const Vector2d d = *goal - st.position;
    const double dist = d.norm();
    return d / dist * std::min(speed_, dist / dt);  // lands on the point rather than overshooting it
  }

 private:
  Route route_;
  double speed_, start_time_;
};

// A unit normal pointing from the nearest obstacle, workspace bound or formation part towards p,
// with the clearance of a disc of `radius` at p [m]; +inf when there is nothing.
struct Nearest {
  double clearance = std::numeric_limits<double>::infinity();
  Vector2d normal = Vector2d::UnitX();
};

void keep(Nearest* n, double clearance, const Vector2d& from, const Vector2d& p) {
  if (!(clearance < n->clearance)) return;
  const Vector2d d = p - from;
  if (d.norm() < 1e-12) return;
  n->clearance = clearance;
  n->normal = d.normalized();
}

Nearest nearest_static(const Vector2d& p, double radius, const MoverView& v) {
  Nearest n;
  if (v.obstacles) {
    Vector2d w = Vector2d::Zero();
    const double c = disc_clearance(p, radius, *v.obstacles, &w);
    if (std::isfinite(c)) keep(&n, c, w, p);
  }
  if (v.upper.x() > v.lower.x()) {
    keep(&n, p.x() - v.lower.x() - radius, Vector2d(v.lower.x(), p.y()), p);
    keep(&n, v.upper.x() - p.x() - radius, Vector2d(v.upper.x(), p.y()), p);
    keep(&n, p.y() - v.lower.y() - radius, Vector2d(p.x(), v.lower.y()), p);
    keep(&n, v.upper.y() - p.y() - radius, Vector2d(p.x(), v.upper.y()), p);
  }
  return n;
}

class ConstantVelocityModel final : public MotionModel {
 public:
  ConstantVelocityModel(const MoverSpec& s, std::uint64_t seed)
      : rng_(seed), heading_(s.heading), speed_(s.speed), interval_(s.turn_interval), turn_std_(s.turn_std),
        start_time_(s.start_time), radius_(mover_bound_radius(s)), next_turn_(s.start_time + s.turn_interval) {}
  Vector2d velocity(double time, double dt, const MoverState& st, const MoverView& view) override {
    if (time < start_time_ || speed_ <= 0.0) return Vector2d::Zero();
    while (time >= next_turn_) {  // one draw per interval, whatever the step
      heading_ += turn_std_ * standard_normal(rng_);
      next_turn_ += interval_;
    }
    Vector2d v = speed_ * Vector2d(std::cos(heading_), std::sin(heading_));
    // Reflect off whatever the next step would come within 5 cm of.
    const Nearest n = nearest_static(st.position + dt * v, radius_ + 0.05, view);
    if (n.clearance <= 0.0 && v.dot(n.normal) < 0.0) {
      v -= 2.0 * v.dot(n.normal) * n.normal;
      heading_ = std::atan2(v.y(), v.x());
    }
    return v;
  }

 private:
  std::mt19937_64 rng_;
  double heading_, speed_, interval_, turn_std_, start_time_, radius_, next_turn_;
};

// Nearest point of the object rectangle to p (p itself when inside).
Vector2d rectangle_nearest(const Pose2& pose, double length, double width, const Vector2d& p) {
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  const Vector2d d = p - pose.head<2>();
  const double lx = std::clamp(c * d.x() + s * d.y(), -length / 2.0, length / 2.0);
  const double ly = std::clamp(-s * d.x() + c * d.y(), -width / 2.0, width / 2.0);
  return pose.head<2>() + Vector2d(c * lx - s * ly, s * lx + c * ly);
}

/// A social_force walker takes no step towards anything closer than this [m].
constexpr double kKeepOff = 0.05;
/// ... and gives up its point after being held up beside the formation this long [s].
constexpr double kGiveUp = 2.0;

class SocialForceModel final : public MotionModel {
 public:
  explicit SocialForceModel(const MoverSpec& s)
      : route_(s), speed_(s.speed), start_time_(s.start_time), tau_(s.relaxation_time), a_(s.repulsion),
        b_(s.repulsion_range), radius_(mover_bound_radius(s)) {}
  Vector2d velocity(double time, double dt, const MoverState& st, const MoverView& view) override {
    if (time < start_time_ || speed_ <= 0.0) return Vector2d::Zero();
    const Vector2d p = st.position;
    const Vector2d* goal = route_.target(p, std::max(0.2, radius_));
    const Vector2d desired = goal ? Vector2d(speed_ * (*goal - p).normalized()) : Vector2d::Zero();
    Vector2d accel = (desired - v_) / tau_;
    // The formation pushes the walker away and, as much again, round it on the side that keeps
    // it going (its right when head-on): a walker that only backs off would stand in front of a
    // stopped formation for ever.
    const Vector2d ahead = desired.norm() > 0.0 ? Vector2d(desired.normalized()) : Vector2d::Zero();
    std::vector<Vector2d> touching;  // normals of what is within kKeepOff: no step towards it
    const auto push = [&](double clearance, const Vector2d& from) {
      const Vector2d d = p - from;
      if (d.norm() <= 1e-12) return;
      const Vector2d n = d.normalized();
      Vector2d round(-n.y(), n.x());
      if (round.dot(ahead + 1e-3 * Vector2d(ahead.y(), -ahead.x())) < 0.0) round = -round;
      accel += a_ * std::exp(-std::max(clearance, 0.0) / b_) * (n + round);
      if (clearance < kKeepOff) touching.push_back(n);
    };
    const Vector2d on_object = rectangle_nearest(view.object, view.length, view.width, p);
    const double object_clearance = (p - on_object).norm() - radius_;
    const bool near_formation = object_clearance < 1.0;
    push(object_clearance, on_object);
    for (const Vector2d& r : view.robots) push((p - r).norm() - radius_ - view.robot_radius, r);
    const Nearest n = nearest_static(p, radius_, view);
    if (std::isfinite(n.clearance)) {
      accel += a_ * std::exp(-std::max(n.clearance, 0.0) / b_) * n.normal;
      if (n.clearance < kKeepOff) touching.push_back(n.normal);
    }
    v_ += dt * accel;
    const double cap = 1.3 * speed_;  // a walker hurries a little to get round, no more
    if (v_.norm() > cap) v_ *= cap / v_.norm();
    for (const Vector2d& t : touching)  // a walker does not walk into what it touches
      if (v_.dot(t) < 0.0) v_ -= v_.dot(t) * t;
    // Held up by the formation (slower than a fifth of its speed beside it for kGiveUp): it
    // turns to its next point, as a person who cannot get by goes another way.
    const bool held = goal && v_.norm() < 0.2 * speed_ && near_formation;
    stuck_for_ = held ? stuck_for_ + dt : 0.0;
    if (stuck_for_ >= kGiveUp) {
      route_.skip();
      stuck_for_ = 0.0;
    }
    return v_;
  }

 private:
  Route route_;
  double speed_, start_time_, tau_, a_, b_, radius_;
  Vector2d v_ = Vector2d::Zero();
  double stuck_for_ = 0.0;  // [s]
};

std::unique_ptr<MotionModel> make_waypoints(const MoverSpec& s, std::uint64_t) {
  return std::make_unique<WaypointModel>(s);
}
std::unique_ptr<MotionModel> make_constant_velocity(const MoverSpec& s, std::uint64_t seed) {
  return std::make_unique<ConstantVelocityModel>(s, seed);
}
std::unique_ptr<MotionModel> make_social_force(const MoverSpec& s, std::uint64_t) {
  return std::make_unique<SocialForceModel>(s);
}

}  // namespace

namespace {

Registry<MotionModelEntry>& motion_models() {
  static Registry<MotionModelEntry> registry = [] {
    Registry<MotionModelEntry> r("motion model");
    r.add({"waypoints", "start, the waypoints (and back, with loop) at speed", &make_waypoints});
    r.add({"constant_velocity", "straight at speed, a random turn every turn_interval, reflected off obstacles",
           &make_constant_velocity});
    r.add({"social_force", "a Helbing walker along the waypoints, repelled by the formation and obstacles",
           &make_social_force});
    return r;
  }();
  return registry;
}

}  // namespace

const Registry<MotionModelEntry>& motion_model_registry() { return motion_models(); }

const MotionModelEntry& register_motion_model(MotionModelEntry entry) {
  if (!entry.make) throw std::invalid_argument("motion model '" + entry.name + "': make is required");
  return motion_models().add(std::move(entry));
}

const MotionModelEntry& find_motion_model(const std::string& name, const std::string& key) {
  return motion_models().get(name, key);
}

double mover_bound_radius(const MoverSpec& s) {
  return s.kind == MoverKind::person ? s.radius : 0.5 * std::hypot(s.length, s.width);
}

double mover_formation_distance(const MoverSpec& s, const MoverState& st, const MoverView& v) {
  double best;
  if (s.kind == MoverKind::person) {
    best = rectangle_point_clearance(v.object, v.length, v.width, st.position) - s.radius;
    for (const Vector2d& r : v.robots) best = std::min(best, (st.position - r).norm() - s.radius - v.robot_radius);
    return best;
  }
  const ConvexPolygon box = make_box(st.position, s.length, s.width, st.heading);
  best = rectangle_polygon_clearance(v.object, v.length, v.width, box);
  for (const Vector2d& r : v.robots)
    best = std::min(best, point_polygon_signed_distance(r, box.vertices, nullptr) - v.robot_radius);
  return best;
}

}  // namespace hyperspring::detail
