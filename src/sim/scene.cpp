// Scene validation and the geometry and preplanned path derived from a scene.
// Every message names the field by the key path a scenario file gives it
// ("object.length", "robots.radius", "supports.s1", "obstacles.boxes[2].size",
// "method.optimizer.k", "sensor.laser.beams"): the loader checks only structure and
// types and reports these rules, so each rule is written once, here.
#include "hyperspring/sim/scene.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "hyperspring/geometry/collision_certificate.hpp"
#include "common/field_checks.hpp"
#include "common/validation.hpp"
#include "method/settings_validation.hpp"
#include "sim/global_replan.hpp"
#include "sim/scene_validation.hpp"
#include "sim/localizer_registry.hpp"
#include "sim/robot_model.hpp"
#include "sim/scene_fields.hpp"
#include "geometry/geometry_kernel.hpp"

namespace hyperspring {

namespace {

/// Most merged occupied-cell rectangles in one obstacle set's grids (docs/reliability.md, "Memory").
constexpr std::size_t kMaxGridRectangles = 20'000;
constexpr int kMaxPathPoints = 100'000;  // poses of a path (docs/reliability.md, "Limits")

std::string idx(const std::string& base, std::size_t i) { return base + "[" + std::to_string(i) + "]"; }

void positive(const std::string& name, double v) { require_positive(name.c_str(), v); }
void finite(const std::string& name, double v) { require_finite(name.c_str(), v); }

ConvexPolygon box_polygon(const BoxObstacle& b) { return make_box(b.center, b.size_x, b.size_y, b.theta); }

void validate_set(const std::string& name, const ObstacleSet& set) {
  for (std::size_t i = 0; i < set.boxes.size(); ++i) {
    const std::string b = idx(name + ".boxes", i);
    const BoxObstacle& box = set.boxes[i];
    finite(b + ".center.x", box.center.x());
    finite(b + ".center.y", box.center.y());
    finite(b + ".theta", box.theta);
    // size = [size_x, size_y]: finite and at least 5 mm each (Box2D's smallest edge).
    if (!std::isfinite(box.size_x) || !std::isfinite(box.size_y) || std::min(box.size_x, box.size_y) < 0.005)
      throw_invalid(b + ".size must be finite and >= 0.005 m in x and y, got [" + format_value(box.size_x) + ", " +
                    format_value(box.size_y) + "]");
  }
  for (std::size_t i = 0; i < set.circles.size(); ++i) {
    const std::string c = idx(name + ".circles", i);
    finite(c + ".center.x", set.circles[i].center.x());
    finite(c + ".center.y", set.circles[i].center.y());
    positive(c + ".radius", set.circles[i].radius);
  }
  for (std::size_t i = 0; i < set.polygons.size(); ++i) validate_polygon(set.polygons[i], idx(name + ".polygons", i) + ".vertices", kSimulatedPolygon);
  std::size_t rectangles = 0;
  for (std::size_t i = 0; i < set.grids.size(); ++i) {
    try {
      set.grids[i].validate();
    } catch (const std::invalid_argument& e) {
      throw_invalid(idx(name + ".grids", i) + ": " + e.what());
    }
    // Memory bound: the simulator builds one Box2D body part per merged rectangle.
    rectangles += static_cast<std::size_t>(merge_occupied_boxes(set.grids[i], set.grid_unknown_is_occupied).rows());
    if (rectangles > kMaxGridRectangles)
      throw_invalid(idx(name + ".grids", i) + ": the occupied cells merge into more than " +
                    std::to_string(kMaxGridRectangles) + " rectangles (the simulator's limit, about " +
                    std::to_string(kMaxGridRectangles / 1000) + " MB of physics shapes); use a coarser resolution");
  }
}

bool inside_workspace(const Workspace& w, const Vector2d& p) {
  return p.x() >= w.lower.x() && p.x() <= w.upper.x() && p.y() >= w.lower.y() && p.y() <= w.upper.y();
}

// The object's corners at `pose` must lie in the workspace; its exact clearance and
// the robots' against the true obstacles must be > 0.
void validate_pose_free(const std::string& name, const Scene& s, const Pose2& pose, const Obstacles& truth) {
  require_finite_pose(name.c_str(), pose);
  const double c = std::cos(pose.z()), sn = std::sin(pose.z());
  const double hx = s.object.length / 2.0, hy = s.object.width / 2.0;
  const double corners[4][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  for (const auto& k : corners) {
    const Vector2d p(pose.x() + c * k[0] - sn * k[1], pose.y() + sn * k[0] + c * k[1]);
    if (!inside_workspace(s.workspace, p))
      throw_invalid(name + " is outside the workspace: object corner (" + format_value(p.x()) + ", " +
                    format_value(p.y()) + ") not in [" + format_value(s.workspace.lower.x()) + ", " +
                    format_value(s.workspace.upper.x()) + "] x [" + format_value(s.workspace.lower.y()) + ", " +
                    format_value(s.workspace.upper.y()) + "]");
  }
  PoseMatrix one(1, 3);
  one.row(0) = pose.transpose();
  const CertificateResult cert = certify_path(one, s.object.length, s.object.width, truth);
  if (!(cert.min_clearance > 0.0))
    throw_invalid(name + ": the object overlaps a true obstacle there (exact clearance " +
                  format_value(cert.min_clearance) + " m at (" + format_value(cert.witness_point.x()) + ", " +
                  format_value(cert.witness_point.y()) + "))");
  const double supports[2] = {s.object.s1, s.object.s2};
  for (int i = 0; i < 2; ++i) {
    Vector2d w;
    const double d = detail::disc_clearance(support_position(pose, supports[i]), s.robot.radius, truth, &w);
    if (!(d > 0.0))
      throw_invalid(name + ": robot " + std::to_string(i + 1) + " overlaps a true obstacle there (clearance " +
                    format_value(d) + " m at (" + format_value(w.x()) + ", " + format_value(w.y()) + "))");
  }
}

// The localisation model (map correction) and formation control settings: the rules beyond
// the declared ranges (validate_closed_loop checks those).
void validate_localization_and_formation(const Scene& scene) {
  const LocalizationSettings& l = scene.localization;
  detail::localizer_infos().get(l.model, "localization.model");  // a registered localiser
  if (l.correction_rate > scene.controller.control_rate)
    throw_invalid("localization.correction_rate must be <= controller.control_rate, got " +
                  format_value(l.correction_rate) + " > " + format_value(scene.controller.control_rate));
  const int f = static_cast<int>(scene.controller.formation);
  if (f < 0 || f > 2)
    throw_invalid("controller.formation must be automatic, independent or relative, got " + std::to_string(f));
  const int lat = static_cast<int>(scene.controller.latency);
  if (lat < 0 || lat > 2)
    throw_invalid("controller.latency must be none, modelled or measured, got " + std::to_string(lat));
}

// Sensors, localisation, control and timing of a scene (part of Scene::validate): the declared
// ranges (sim/scene_fields.hpp), then the rules between fields.
void validate_closed_loop(const Scene& s, const detail::SceneKeys& keys) {
  hyperspring::validate(s.laser, keys.laser.c_str());
  const ControllerSettings& c = s.controller;
  const SimulationSettings& m = s.simulation;
  const std::string ctl = keys.controller + ".", sim = keys.simulation + ".";
  fields::check_bounds(s.localization, "localization.");
  fields::check_bounds(c, ctl);
  fields::check_bounds(m, sim);
  if (c.replan_rate > c.control_rate)
    throw_invalid(ctl + "replan_rate must be <= " + ctl + "control_rate, got " + format_value(c.replan_rate) + " > " +
                  format_value(c.control_rate));
  if (c.cruise_speed > s.robot.max_speed)
    throw_invalid(ctl + "cruise_speed must be <= robots.max_speed, got " + format_value(c.cruise_speed) + " > " +
                  format_value(s.robot.max_speed));
  if (m.physics_rate < c.control_rate)
    throw_invalid(ctl + "control_rate must be <= " + sim + "physics_rate, got " + format_value(c.control_rate) +
                  " > " + format_value(m.physics_rate));
  if (m.physics_rate / c.control_rate > 1000.0)
    throw_invalid(sim + "physics_rate / " + ctl + "control_rate must be <= 1000 physics steps per control step, got " +
                  format_value(m.physics_rate / c.control_rate));
  if (m.timeout * c.control_rate > 1e8)
    throw_invalid(sim + "timeout * " + ctl + "control_rate must be <= 1e8 control steps, got " +
                  format_value(m.timeout * c.control_rate));
}

}  // namespace

void add_walls(const Workspace& w, Obstacles* out) {
  if (!w.walls) return;
  const double t = w.wall_thickness;
  const Vector2d lo = w.lower, hi = w.upper;
  const Vector2d mid = (lo + hi) / 2.0;
  const double sx = hi.x() - lo.x() + 2.0 * t, sy = hi.y() - lo.y() + 2.0 * t;
  const BoxObstacle walls[4] = {
      {Vector2d(mid.x(), lo.y() - t / 2.0), sx, t, 0.0},
      {Vector2d(mid.x(), hi.y() + t / 2.0), sx, t, 0.0},
      {Vector2d(lo.x() - t / 2.0, mid.y()), t, sy, 0.0},
      {Vector2d(hi.x() + t / 2.0, mid.y()), t, sy, 0.0},
  };
  for (const BoxObstacle& b : walls) out->polygons.push_back(make_box(b.center, b.size_x, b.size_y, b.theta));
}

OccupancyGrid rasterize(const ObstacleSet& set, const Workspace& workspace, double resolution) {
  Obstacles shapes;
  for (const BoxObstacle& b : set.boxes) shapes.polygons.push_back(box_polygon(b));
  shapes.polygons.insert(shapes.polygons.end(), set.polygons.begin(), set.polygons.end());
  shapes.circles = set.circles;
  return rasterize(shapes, set.grids, set.grid_unknown_is_occupied, workspace.lower, workspace.upper, resolution);
}

namespace {

void sample_loop(const RowMatrixX2d& v, double spacing, std::vector<Vector2d>* out) {
  for (Eigen::Index i = 0; i < v.rows(); ++i) {
    const Vector2d a = v.row(i).transpose(), b = v.row((i + 1) % v.rows()).transpose();
    const Vector2d e = b - a;
    const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(e.x(), e.y()) / spacing)));
    for (int j = 0; j < n; ++j) out->push_back(a + (static_cast<double>(j) / n) * e);
  }
}

}  // namespace

RowMatrixX2d boundary_points(const ObstacleSet& set, const Workspace& workspace, double spacing) {
  require_positive("spacing", spacing);
  std::vector<Vector2d> pts;
  for (const BoxObstacle& b : set.boxes) sample_loop(box_polygon(b).vertices, spacing, &pts);
  for (const ConvexPolygon& p : set.polygons) sample_loop(p.vertices, spacing, &pts);
  for (const Circle& c : set.circles) {
    const int n = std::max(8, static_cast<int>(std::ceil(kTwoPi * c.radius / spacing)));
    for (int j = 0; j < n; ++j) {
      const double a = (j * 2.0) * kPi / n;
      pts.emplace_back(c.center.x() + c.radius * std::cos(a), c.center.y() + c.radius * std::sin(a));
    }
  }
  for (const OccupancyGrid& g : set.grids) {
    const RowMatrixX2d cells = occupied_boundary_points(g, set.grid_unknown_is_occupied);
    for (Eigen::Index i = 0; i < cells.rows(); ++i) pts.push_back(cells.row(i).transpose());
  }
  if (workspace.walls) {
    RowMatrixX2d box(4, 2);
    box << workspace.lower.x(), workspace.lower.y(), workspace.upper.x(), workspace.lower.y(), workspace.upper.x(),
        workspace.upper.y(), workspace.lower.x(), workspace.upper.y();
    sample_loop(box, spacing, &pts);
  }
  RowMatrixX2d out(static_cast<Eigen::Index>(pts.size()), 2);
  for (std::size_t i = 0; i < pts.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = pts[i].transpose();
  return out;
}

Obstacles to_obstacles(const ObstacleSet& set) {
  Obstacles out;
  for (const BoxObstacle& b : set.boxes) out.polygons.push_back(box_polygon(b));
  out.polygons.insert(out.polygons.end(), set.polygons.begin(), set.polygons.end());
  out.circles = set.circles;
  for (const OccupancyGrid& g : set.grids) {
    std::vector<ConvexPolygon> cells = merge_occupied_cells(g, set.grid_unknown_is_occupied);
    out.polygons.insert(out.polygons.end(), cells.begin(), cells.end());
  }
  return out;
}

Obstacles Scene::true_obstacles() const {
  Obstacles o = to_obstacles(obstacles);
  add_walls(workspace, &o);
  return o;
}

Obstacles Scene::prior_obstacles() const {
  Obstacles o = to_obstacles(prior_map);
  add_walls(workspace, &o);
  return o;
}

PotentialParams Scene::potential_params() const {
  PotentialParams p = potential;
  p.length = object.length;
  p.width = object.width;
  p.s1 = object.s1;
  p.s2 = object.s2;
  p.robot_distance.reset();
  return p;
}

PreplannedPath Scene::preplanned_path() const {
  if (path_poses.rows() > 0) {  // given poses (an SE(2) plan)
    PreplannedPath out;
    out.object_poses = path_poses;
    out.theta = path_poses.col(2);
    out.P.resize(path_poses.rows(), 2);
    out.Q.resize(path_poses.rows(), 2);
    for (Eigen::Index i = 0; i < path_poses.rows(); ++i) {
      out.P.row(i) = support_position(path_poses.row(i).transpose(), object.s1).transpose();
      out.Q.row(i) = support_position(path_poses.row(i).transpose(), object.s2).transpose();
    }
    return out;
  }
  RowMatrixX2d poly(waypoints.rows() + 2, 2);
  Eigen::Index k = 0;
  poly.row(k++) = start.head<2>().transpose();
  for (Eigen::Index i = 0; i < waypoints.rows(); ++i) {
    if ((waypoints.row(i) - poly.row(k - 1)).norm() <= 1e-9) continue;
    poly.row(k++) = waypoints.row(i);
  }
  if ((goal.head<2>().transpose() - poly.row(k - 1)).norm() > 1e-9) poly.row(k++) = goal.head<2>().transpose();
  else poly.row(k - 1) = goal.head<2>().transpose();
  const RowMatrixX2d centres = resample_polyline(poly.topRows(k), path_points);
  PreplannedPath out;
  out.theta = path_headings(centres, heading_rule, start.z(), goal.z());
  const Eigen::Index n = centres.rows();
  out.object_poses.resize(n, 3);
  out.P.resize(n, 2);
  out.Q.resize(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Pose2 pose(centres(i, 0), centres(i, 1), out.theta[i]);
    out.object_poses.row(i) = pose.transpose();
    out.P.row(i) = support_position(pose, object.s1).transpose();
    out.Q.row(i) = support_position(pose, object.s2).transpose();
  }
  return out;
}

namespace {
// The object, its supports and the robots (part of Scene::validate).
void validate_object_and_robots(const Scene& scene) {
  const ObjectSpec& object = scene.object;
  const RobotSpec& robot = scene.robot;
  positive("object.length", object.length);
  positive("object.width", object.width);
  positive("object.mass", object.mass);
  // The physics works in float32 (docs/reliability.md, "Limits").
  if (object.mass < 1e-6 || object.mass > 1e12)
    throw_invalid("object.mass must be in [1e-6, 1e12] kg (the physics' float32 range), got " + format_value(object.mass));
  finite("supports.s1", object.s1);
  finite("supports.s2", object.s2);
  if (!(object.s1 < object.s2))
    throw_invalid("supports.s1 must be < supports.s2, got " + format_value(object.s1) + " >= " + format_value(object.s2));
  if (object.s1 < -object.length / 2.0 || object.s2 > object.length / 2.0)
    throw_invalid("supports.s1 and supports.s2 must lie in [-object.length/2, object.length/2] = [" +
                  format_value(-object.length / 2.0) + ", " + format_value(object.length / 2.0) + "], got " +
                  format_value(object.s1) + ", " + format_value(object.s2));
  positive("robots.radius", robot.radius);
  if (object.s2 - object.s1 <= 2.0 * robot.radius)
    throw_invalid("supports.s2 - supports.s1 (robot distance C = " + format_value(object.s2 - object.s1) +
                  " m) must exceed 2 * robots.radius = " + format_value(2.0 * robot.radius) +
                  " m so the robots do not overlap");
  positive("robots.mass", robot.mass);
  if (robot.mass < 1e-6 || robot.mass > 1e12)
    throw_invalid("robots.mass must be in [1e-6, 1e12] kg (the physics' float32 range), got " + format_value(robot.mass));
  positive("robots.max_speed", robot.max_speed);
  positive("robots.max_acceleration", robot.max_acceleration);
  detail::validate_robot_drive(robot);  // robots.drive and its parameters (sim/robot_model.cpp)
  if (scene.path_poses.rows() > 0 && (scene.path_poses.rows() != scene.path_points || !scene.path_poses.allFinite()))
    throw_invalid("path_poses must be empty or path.points × 3 finite poses, got " +
                  std::to_string(scene.path_poses.rows()) + " rows for path.points = " + std::to_string(scene.path_points));
}

}  // namespace

void detail::validate_obstacle_set(const ObstacleSet& set, const std::string& name) { validate_set(name, set); }

void Scene::validate() const { detail::validate_scene(*this, detail::SceneKeys{}); }

void detail::validate_scene(const Scene& scene, const SceneKeys& keys) {
  const Workspace& workspace = scene.workspace;
  const RowMatrixX2d& waypoints = scene.waypoints;
  // ---- workspace ----
  finite("workspace.lower.x", workspace.lower.x());
  finite("workspace.lower.y", workspace.lower.y());
  finite("workspace.upper.x", workspace.upper.x());
  finite("workspace.upper.y", workspace.upper.y());
  if (!(workspace.upper.x() > workspace.lower.x()) || !(workspace.upper.y() > workspace.lower.y()))
    throw_invalid("workspace.upper must exceed workspace.lower in x and y, got lower (" +
                  format_value(workspace.lower.x()) + ", " + format_value(workspace.lower.y()) + "), upper (" +
                  format_value(workspace.upper.x()) + ", " + format_value(workspace.upper.y()) + ")");
  if (!std::isfinite(workspace.wall_thickness) || workspace.wall_thickness < 0.05)
    throw_invalid("workspace.wall_thickness must be >= 0.05 m, got " + format_value(workspace.wall_thickness));

  // ---- obstacles ----
  validate_set("obstacles", scene.obstacles);
  validate_set("prior_map", scene.prior_map);

  validate_object_and_robots(scene);

  // ---- path ----
  if (scene.path_points < 2) throw_invalid("path.points must be >= 2, got " + std::to_string(scene.path_points));
  if (scene.path_points > kMaxPathPoints)
    throw_invalid("path.points must be <= " + std::to_string(kMaxPathPoints) + " (poses of the path), got " +
                  std::to_string(scene.path_points));
  require_finite_points("path.waypoints", waypoints);
  for (Eigen::Index i = 0; i < waypoints.rows(); ++i)
    if (!inside_workspace(workspace, waypoints.row(i).transpose()))
      throw_invalid("path.waypoints[" + std::to_string(i) + "] (" + format_value(waypoints(i, 0)) + ", " +
                    format_value(waypoints(i, 1)) + ") is outside the workspace");
  const Pose2& start = scene.start;
  const Pose2& goal = scene.goal;
  require_finite_pose("start", start);
  require_finite_pose("goal", goal);
  if ((goal.head<2>() - start.head<2>()).norm() < 1e-6)
    throw_invalid("goal must be at least 1e-6 m from start, got " + format_value((goal.head<2>() - start.head<2>()).norm()));

  // ---- method ----
  // The potential's messages start with the field's name ("n must be ..."); its object
  // fields (length, width, s1, s2) were checked above under their own keys.
  try {
    HyperellipticPotential check(scene.potential_params());
    (void)check;
  } catch (const std::invalid_argument& e) {
    throw_invalid(std::string("method.potential.") + e.what());
  }
  // The baseline's fields are the file's method.baseline section, the adaptive settings its
  // method.adaptive section (neither is quick-overridden).
  const KeyPaths optimizer_keys{keys.optimizer + ".",
                                {{"baseline_radius", "method.baseline.radius"}, {"baseline_k", "method.baseline.k"}},
                                {{"adaptive.", "method.adaptive."}}};
  validate_optimizer(scene.optimizer, optimizer_keys);

  validate_closed_loop(scene, keys);
  validate_localization_and_formation(scene);
  validate_faults(scene);
  validate_movers(scene);
  validate_replanning(scene);

  // ---- start and goal against the truth (exact geometry) ----
  const Obstacles truth = scene.true_obstacles();
  validate_pose_free("start", scene, start, truth);
  validate_pose_free("goal", scene, goal, truth);
}

}  // namespace hyperspring
