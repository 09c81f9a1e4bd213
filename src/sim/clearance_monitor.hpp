// Private: judges the run on exact geometry in double, never on Box2D. The
// exact clearance of the object (rectangle) and of each robot's disc against the
// true obstacles, with bounding circles and the last closest obstacle as caches
// that prune the exact evaluations; the start of each contact episode becomes a
// collision event; the formation error and joint force decide a drop.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "hyperspring/geometry/obstacles.hpp"
#include "hyperspring/sim/scene.hpp"
#include "hyperspring/types.hpp"
#include "sim/box2d_world.hpp"
#include "sim/recorder.hpp"
#include "sim/segment_grid.hpp"

namespace hyperspring::detail {

/// Clearances of one physics step [m].
struct StepClearance {
  double object = 0.0;
  std::array<double, 2> robot{{0.0, 0.0}};
};

/// Load of one physics step: formation error [m], larger joint force [N], and
/// whether either passed its threshold (then `value` is the one that did).
struct JointLoad {
  double formation_error = 0.0;
  double joint_force = 0.0;
  bool drop = false;
  double value = 0.0;
};

class ClearanceMonitor {
 public:
  /// `truth`: the true obstacles; the object is L × H; robots are discs of `robot_radius`.
  ClearanceMonitor(const Obstacles& truth, double length, double width, double robot_radius);

  /// Exact clearance of the object at `pose` [m]; `witness` (optional) gets the closest obstacle point.
  double object_clearance(const Pose2& pose, Vector2d* witness);
  /// Exact clearance of a robot disc centred at `centre` [m].
  double robot_clearance(const Vector2d& centre, Vector2d* witness) const;

  /// One physics step at `time`: all clearances; the first step of a contact episode
  /// (object, then robot 1, then robot 2) adds a collision event to `recorder`.
  StepClearance check(double time, const Pose2& object, const std::array<Vector2d, 2>& robots, Recorder& recorder);

  /// Adds a true obstacle circle (fault injection: an obstacle that appears).
  void add_circle(const Circle& c) {
    truth_.circles.push_back(c);
    circle_bounds_.push_back(Bound{c.center, c.radius});
  }

  /// Formation error | |r1 − r2| − C | and joint forces against the thresholds.
  static JointLoad joint_load(const Box2dWorld& world, double C, double inv_dt, const SimulationSettings& limits);

 private:
  struct Bound {  // bounding circle of one obstacle
    Vector2d center = Vector2d::Zero();
    double radius = 0.0;
  };
  bool polygon_may_beat(std::size_t k, const Pose2& pose, double best) const;
  /// With the grid: in candidates_, ascending, every polygon whose bounding circle comes within
  /// `reach` of `p` (and a few more); false when the grid would not save work (then try all).
  bool gather(const Vector2d& p, double reach) const;

  Obstacles truth_;
  std::vector<Bound> polygon_bounds_, circle_bounds_;
  double length_, width_, object_radius_, robot_radius_;
  std::size_t last_closest_polygon_ = 0;
  // The polygons' bounding circles in a grid (many polygons only), to try only those that could
  // beat the clearance of the last closest one: the same evaluations in the same order as trying
  // all, minus those the bounding-circle test would skip anyway.
  SegmentGrid bounds_grid_;
  mutable std::vector<std::uint32_t> candidates_;
  mutable std::size_t last_robot_polygon_ = 0;
  bool object_in_collision_ = false;
  std::array<bool, 2> robot_in_collision_{{false, false}};
};

}  // namespace hyperspring::detail
