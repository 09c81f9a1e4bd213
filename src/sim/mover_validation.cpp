// Scene::validate for the movers and the speed and separation monitoring (movers.hpp): key
// paths as in a scenario file ("obstacles.movers[2].speed", "separation.warning_distance").
#include <cmath>
#include <string>

#include "common/field_checks.hpp"
#include "common/validation.hpp"
#include "geometry/geometry_kernel.hpp"
#include "hyperspring/geometry/collision_certificate.hpp"
#include "sim/mover_fields.hpp"
#include "sim/mover_models.hpp"
#include "sim/scene_validation.hpp"

namespace hyperspring::detail {

namespace {

constexpr std::size_t kMaxMovers = 200;
constexpr double kMaxExtent = 1e4;  // [m], the physics world's (box2d_world.cpp)

// The mover's exact shape at its start is clear of the true obstacles (it would stand inside one).
double start_clearance(const MoverSpec& m, const Obstacles& truth) {
  if (m.kind == MoverKind::person) return disc_clearance(m.start, m.radius, truth, nullptr);
  const Pose2 pose(m.start.x(), m.start.y(), m.heading);
  double best = std::numeric_limits<double>::infinity();
  for (const ConvexPolygon& p : truth.polygons)
    best = std::min(best, rectangle_polygon_clearance(pose, m.length, m.width, p));
  for (const Circle& c : truth.circles) best = std::min(best, rectangle_circle_clearance(pose, m.length, m.width, c));
  return best;
}

void validate_mover(const MoverSpec& m, const std::string& key, const Obstacles& truth) {
  fields::check_bounds(m, key + ".");
  find_motion_model(m.model, key + ".model");
  for (int k = 0; k < 2; ++k)
    if (!(std::isfinite(m.start[k]) && std::abs(m.start[k]) <= kMaxExtent))
      throw_invalid(key + ".start must be finite with |value| <= 1e4 m, got " + format_value(m.start[k]));
  if (!std::isfinite(m.heading)) throw_invalid(key + ".heading must be finite, got " + format_value(m.heading));
  for (Eigen::Index i = 0; i < m.waypoints.rows(); ++i)
    for (int k = 0; k < 2; ++k)
      if (!(std::isfinite(m.waypoints(i, k)) && std::abs(m.waypoints(i, k)) <= kMaxExtent))
        throw_invalid(key + ".waypoints[" + std::to_string(i) + "] must be finite with |value| <= 1e4 m, got " +
                      format_value(m.waypoints(i, k)));
  if ((m.model == "waypoints" || m.model == "social_force") && m.waypoints.rows() == 0)
    throw_invalid(key + ".waypoints must list at least one point for model " + m.model);
  if (m.kind == MoverKind::person && !(m.radius >= 0.05 && m.radius <= 5.0))
    throw_invalid(key + ".radius must be in [0.05, 5] m, got " + format_value(m.radius));
  if (m.kind != MoverKind::person && !(m.length >= 0.05 && m.width >= 0.05 && m.length <= 50.0 && m.width <= 50.0))
    throw_invalid(key + ".length and .width must be in [0.05, 50] m, got " + format_value(m.length) + " and " +
                  format_value(m.width));
  const double c = start_clearance(m, truth);
  if (!(c > 0.0))
    throw_invalid(key + ".start must be clear of the true obstacles (clearance " + format_value(c) + " m)");
}

}  // namespace

void validate_movers(const Scene& scene) {
  if (scene.movers.size() > kMaxMovers)
    throw_invalid("obstacles.movers must list at most 200 movers, got " + std::to_string(scene.movers.size()));
  if (!scene.movers.empty()) {
    const Obstacles truth = scene.true_obstacles();
    for (std::size_t i = 0; i < scene.movers.size(); ++i)
      validate_mover(scene.movers[i], "obstacles.movers[" + std::to_string(i) + "]", truth);
  }
  const SeparationSettings& s = scene.separation;
  fields::check_bounds(s, "separation.");
  if (!(s.warning_distance > s.protective_distance))
    throw_invalid("separation.warning_distance must be > separation.protective_distance (" +
                  format_value(s.protective_distance) + " m), got " + format_value(s.warning_distance));
  fields::check_bounds(scene.mover_tracking, "mover_tracking.");
}

}  // namespace hyperspring::detail
