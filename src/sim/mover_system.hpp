// Private: the movers in the closed loop (docs/movers.md). Owns each mover's true state and
// motion model, moves them in the world before every physics step, attributes every contact
// with the formation that begins (mover_hit: the robots or the object moved towards the
// mover; mover_walk_in: it walked into a formation that stood or moved away), and runs the
// speed and separation monitoring: the commanded speed scaled down inside the warning field,
// a protective stop inside the protective field, resumed once it has been clear for a while.
// Without movers it does nothing and is never consulted.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "hyperspring/sim/scene.hpp"
#include "sim/box2d_world.hpp"
#include "sim/mover_models.hpp"
#include "sim/recorder.hpp"

namespace hyperspring::detail {

class MoverSystem {
 public:
  /// `truth`: the true static obstacles (what the walkers avoid); `robot_radius`: the robots' discs [m].
  MoverSystem(const Scene& scene, const Obstacles& truth, double robot_radius);

  bool active() const { return !specs_.empty(); }
  /// The movers' shapes and start poses for the world (WorldConfig::movers).
  std::vector<MoverShape> shapes() const;
  /// The movers' true poses now (x, y, θ).
  const std::vector<Pose2>& poses() const { return poses_; }

  /// Before a physics step of `dt` [s] at `time` [s]: every model's velocity; the world moves them.
  void before_step(double time, double dt, Box2dWorld& world);
  /// After it: the contacts that began, attributed (events), and the separation distance.
  void after_step(double time, Box2dWorld& world, Recorder& recorder);

  /// Once per control period of `dt` [s]: updates the protective stop; true while it holds the robots.
  bool hold(double time, double dt, Recorder& recorder, const Vector2d& where);
  /// Scales commanded velocities by the warning field (no change outside it, or while inactive).
  void scale(std::array<Vector2d, 2>* velocity) const;
  /// The speed factor the warning field gives now, in [min_speed_fraction, 1] (0 in a stop).
  double speed_scale() const { return stopped_ ? 0.0 : scale_; }
  /// Smallest distance of a mover's exact shape to the object or a robot at the last step [m].
  double distance() const { return distance_; }

  /// The movers' summary fields of a result (min distances, time stopped, gave_way, time to goal).
  void report(SimulationResult& result) const;

 private:
  MoverView view(const Box2dWorld& world) const;
  void attribute(double time, const MoverContact& contact, Recorder& recorder);

  std::vector<MoverSpec> specs_;
  std::vector<std::unique_ptr<MotionModel>> models_;
  std::vector<MoverState> states_;
  std::vector<Pose2> poses_;
  SeparationSettings sep_;
  Obstacles truth_;
  Vector2d lower_, upper_;
  double length_, width_, robot_radius_;
  std::vector<std::array<double, 3>> last_contact_;  // per mover: time of the last contact, object / robot 1 / 2
  double distance_ = std::numeric_limits<double>::infinity();
  double min_distance_ = std::numeric_limits<double>::infinity();
  double min_person_ = std::numeric_limits<double>::infinity();
  double scale_ = 1.0;
  bool stopped_ = false;
  bool gave_way_now_ = false;  // slowed or stopped since the speed was last full
  double clear_for_ = 0.0;     // how long the field has been clear during a stop [s]
  double time_stopped_ = 0.0;
  int gave_way_ = 0;
};

}  // namespace hyperspring::detail
