// Exact clearances of the object and the robots, collision episodes and drops.
#include "sim/clearance_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hyperspring/geometry/collision_certificate.hpp"
#include "geometry/geometry_kernel.hpp"

namespace hyperspring::detail {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kGridFrom = 16;  // polygons from which the bounding circles are gridded
constexpr double kSlack = 1e-6;        // [m] above rounding: the grid names a superset
}  // namespace

ClearanceMonitor::ClearanceMonitor(const Obstacles& truth, double length, double width, double robot_radius)
    : truth_(truth),
      length_(length),
      width_(width),
      object_radius_(0.5 * std::hypot(length, width)),
      robot_radius_(robot_radius) {
  for (const ConvexPolygon& p : truth_.polygons) {
    Bound b;
    bounding_circle(p.vertices, &b.center, &b.radius);
    polygon_bounds_.push_back(b);
  }
  for (const Circle& c : truth_.circles) circle_bounds_.push_back(Bound{c.center, c.radius});
  if (polygon_bounds_.size() >= kGridFrom) {
    std::vector<SegmentGrid::Box> boxes;
    Vector2d lo = Vector2d::Constant(kInf), hi = -lo;
    for (const Bound& b : polygon_bounds_) {
      boxes.push_back({b.center.array() - b.radius, b.center.array() + b.radius});
      lo = lo.cwiseMin(boxes.back().lo);
      hi = hi.cwiseMax(boxes.back().hi);
    }
    const double area = std::max((hi - lo).prod(), 1e-6);
    bounds_grid_.build(boxes, std::clamp(std::sqrt(area / static_cast<double>(boxes.size())), 0.25, 4.0));
  }
}

bool ClearanceMonitor::gather(const Vector2d& p, double reach) const {
  if (bounds_grid_.empty() || !std::isfinite(reach)) return false;
  const double half = std::max(reach, 0.0) + kSlack;
  const double span = 2.0 * half / bounds_grid_.cell_size() + 2.0;
  if (span * span > 0.5 * static_cast<double>(polygon_bounds_.size())) return false;  // about all of them
  candidates_.clear();
  bounds_grid_.for_each_in(p.array() - half, p.array() + half,
                           [&](std::size_t k) { candidates_.push_back(static_cast<std::uint32_t>(k)); });
  std::sort(candidates_.begin(), candidates_.end());
  return true;
}

bool ClearanceMonitor::polygon_may_beat(std::size_t k, const Pose2& pose, double best) const {
  const Bound& b = polygon_bounds_[k];
  if ((pose.head<2>() - b.center).norm() - object_radius_ - b.radius >= best) return false;
  // Tighter for long walls, whose bounding circles are large: the clearance is at least
  // the centre's distance to the polygon minus the object's half-diagonal.
  return !(point_polygon_signed_distance(pose.head<2>(), truth_.polygons[k].vertices, nullptr) - object_radius_ >= best);
}

double ClearanceMonitor::object_clearance(const Pose2& pose, Vector2d* witness) {
  double best = kInf;
  std::size_t best_poly = polygon_bounds_.size(), best_circle = circle_bounds_.size();
  // Start with the obstacle that was closest last time: a good bound prunes most of the rest.
  const auto try_polygon = [&](std::size_t k) {
    if (!polygon_may_beat(k, pose, best)) return;
    const double d = rectangle_polygon_clearance(pose, length_, width_, truth_.polygons[k]);
    if (d < best) {
      best = d;
      best_poly = k;
      best_circle = circle_bounds_.size();
    }
  };
  if (last_closest_polygon_ < polygon_bounds_.size()) try_polygon(last_closest_polygon_);
  // The others in index order; with the grid only those whose bounding circle could beat `best`.
  if (gather(pose.head<2>(), best + object_radius_)) {
    for (const std::uint32_t k : candidates_) try_polygon(k);
  } else {
    for (std::size_t k = 0; k < polygon_bounds_.size(); ++k) try_polygon(k);
  }
  for (std::size_t k = 0; k < circle_bounds_.size(); ++k) {
    const Bound& b = circle_bounds_[k];
    if ((pose.head<2>() - b.center).norm() - object_radius_ - b.radius >= best) continue;
    const double d = rectangle_circle_clearance(pose, length_, width_, truth_.circles[k]);
    if (d < best) {
      best = d;
      best_circle = k;
      best_poly = polygon_bounds_.size();
    }
  }
  if (best_poly < polygon_bounds_.size()) last_closest_polygon_ = best_poly;
  if (witness && std::isfinite(best)) {
    // The certificate names the closest obstacle point; ask it about the closest obstacle only.
    Obstacles one;
    if (best_poly < polygon_bounds_.size()) one.polygons.push_back(truth_.polygons[best_poly]);
    else if (best_circle < circle_bounds_.size()) one.circles.push_back(truth_.circles[best_circle]);
    PoseMatrix p(1, 3);
    p.row(0) = pose.transpose();
    *witness = certify_path(p, length_, width_, one).witness_point;
  }
  return best;
}

double ClearanceMonitor::robot_clearance(const Vector2d& center, Vector2d* witness) const {
  const double r = robot_radius_;
  // disc_clearance, with the polygons' bounding circles skipping the far ones.
  double best = kInf;
  Vector2d q = Vector2d::Zero();
  const auto try_polygon = [&](std::size_t k) {
    const Bound& b = polygon_bounds_[k];
    if ((center - b.center).norm() - r - b.radius >= best) return;
    const double before = best;
    keep_closest(point_polygon_signed_distance(center, truth_.polygons[k].vertices, &q) - r, q, &best, witness);
    if (best < before) last_robot_polygon_ = k;
  };
  // With the grid: only the polygons whose bounding circle comes closer than the last closest
  // one's clearance (plus slack), tried in index order from +inf as below; every other polygon
  // would be skipped by the bounding-circle test once one of those has set `best`.
  const double hint = last_robot_polygon_ < polygon_bounds_.size()
                          ? point_polygon_signed_distance(center, truth_.polygons[last_robot_polygon_].vertices, nullptr) - r
                          : kInf;
  if (polygon_bounds_.size() >= kGridFrom && gather(center, hint + kSlack + r)) {
    for (const std::uint32_t k : candidates_) try_polygon(k);
  } else {
    for (std::size_t k = 0; k < polygon_bounds_.size(); ++k) try_polygon(k);
  }
  for (const Circle& c : truth_.circles) keep_closest(disc_circle_clearance(center, r, c, &q), q, &best, witness);
  return best;
}

StepClearance ClearanceMonitor::check(double time, const Pose2& object, const std::array<Vector2d, 2>& robots,
                                      Recorder& recorder) {
  StepClearance out;
  out.object = object_clearance(object, nullptr);
  if (out.object <= 0.0 && !object_in_collision_) {
    Vector2d w = object.head<2>();
    object_clearance(object, &w);
    recorder.add_event(SimulationEvent{time, EventKind::object_collision, w, -1, out.object});
  }
  object_in_collision_ = out.object <= 0.0;
  for (int i = 0; i < 2; ++i) {
    const std::size_t ii = static_cast<std::size_t>(i);
    Vector2d wr = robots[ii];
    const double d = robot_clearance(robots[ii], &wr);
    out.robot[ii] = d;
    if (d <= 0.0 && !robot_in_collision_[ii]) recorder.add_event(SimulationEvent{time, EventKind::robot_collision, wr, i, d});
    robot_in_collision_[ii] = d <= 0.0;
  }
  return out;
}

JointLoad ClearanceMonitor::joint_load(const Box2dWorld& world, double C, double inv_dt, const SimulationSettings& limits) {
  JointLoad out;
  out.formation_error = std::abs((world.robot_position(1) - world.robot_position(0)).norm() - C);
  out.joint_force = std::max(world.joint_force(0, inv_dt), world.joint_force(1, inv_dt));
  if (out.formation_error > limits.max_formation_error || out.joint_force > limits.max_joint_force) {
    out.drop = true;
    out.value = out.formation_error > limits.max_formation_error ? out.formation_error : out.joint_force;
  }
  return out;
}

}  // namespace hyperspring::detail
