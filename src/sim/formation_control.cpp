// Formation control from measured relative geometry, with compliance (formation_control.hpp).
#include "sim/formation_control.hpp"

#include <cmath>

#include "hyperspring/formation.hpp"
#include "sim/random_streams.hpp"
#include "geometry/geometry_kernel.hpp"

namespace hyperspring::detail {

namespace {

bool resolve(const Scene& scene) {
  switch (scene.controller.formation) {
    case hyperspring::FormationControl::independent: return false;
    case hyperspring::FormationControl::relative: return true;
    case hyperspring::FormationControl::automatic: break;
  }
  return scene.localization.drift_xy > 0.0 || scene.localization.drift_theta > 0.0;
}

}  // namespace

FormationController::FormationController(const Scene& scene)
    : relative_(resolve(scene)),
      s1_(scene.object.s1),
      s2_(scene.object.s2),
      noise_(scene.controller.relative_heading_noise),
      compliance_(scene.controller.compliance),
      rng_(stream_seed(scene.seed, Stream::relative_heading)) {}

std::array<Pose2, 2> FormationController::believed(const std::array<Pose2, 2>& localized,
                                                const std::array<Pose2, 2>& truth, double object_heading,
                                                const std::array<double, 2>& variance) {
  if (!relative_) return localized;
  // Each support reads the object heading relative to its robot; the robot adds its believed heading.
  double estimate[2];
  for (std::size_t i = 0; i < 2; ++i) {
    const double reading = wrap_angle(object_heading - truth[i].z()) + (noise_ > 0.0 ? noise_ * standard_normal(rng_) : 0.0);
    estimate[i] = localized[i].z() + reading;
  }
  const double heading = estimate[0] + 0.5 * wrap_angle(estimate[1] - estimate[0]);
  const Vector2d u = heading_vector(heading);
  const double sum = variance[0] + variance[1];
  const double w1 = sum > 0.0 ? variance[1] / sum : 0.5;  // weight of robot 1's estimate
  const Vector2d centre = w1 * (localized[0].head<2>() - s1_ * u) + (1.0 - w1) * (localized[1].head<2>() - s2_ * u);
  std::array<Pose2, 2> out = localized;
  out[0].head<2>() = centre + s1_ * u;
  out[1].head<2>() = centre + s2_ * u;
  return out;
}

void FormationController::comply(SupportCommand& command, const std::array<Vector2d, 2>& force,
                              const std::array<Pose2, 2>& believed) const {
  if (!relative_ || compliance_ == 0.0) return;
  const Vector2d d = believed[1].head<2>() - believed[0].head<2>();
  const double len = d.norm();
  if (!(len > 0.0)) return;
  const Vector2d axis = d / len;
  for (std::size_t i = 0; i < 2; ++i) command.velocity[i] += compliance_ * force[i].dot(axis) * axis;
}

}  // namespace hyperspring::detail
