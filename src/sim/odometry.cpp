// OdometryDrift (public) and the two robots' Odometry (private).
#include "sim/odometry.hpp"

#include <cmath>

#include "common/validation.hpp"
#include "sim/random_streams.hpp"

namespace hyperspring {

OdometryDrift::OdometryDrift(const LocalizationSettings& settings, std::uint64_t seed)
    : settings_(settings), rng_(seed) {
  require_non_negative("localization.drift_xy", settings.drift_xy);
  require_non_negative("localization.drift_theta", settings.drift_theta);
}

const Pose2& OdometryDrift::advance(double distance) {
  if (!std::isfinite(distance) || distance < 0.0)
    throw_invalid("distance must be finite and >= 0, got " + format_value(distance));
  if (distance == 0.0 || (settings_.drift_xy == 0.0 && settings_.drift_theta == 0.0)) return error_;
  const double root = std::sqrt(distance);
  // Always draw three values so the stream does not depend on which σ is zero.
  const double nx = detail::standard_normal(rng_), ny = detail::standard_normal(rng_),
               nt = detail::standard_normal(rng_);
  error_.x() += settings_.drift_xy * root * nx;
  error_.y() += settings_.drift_xy * root * ny;
  error_.z() += settings_.drift_theta * root * nt;
  return error_;
}

namespace detail {

Odometry::Odometry(const LocalizationSettings& settings, std::uint64_t seed)
    : drift_{{OdometryDrift(settings, stream_seed(seed, Stream::drift_robot1)),
              OdometryDrift(settings, stream_seed(seed, Stream::drift_robot2))}} {}

void Odometry::advance(const std::array<double, 2>& distance) {
  for (std::size_t i = 0; i < 2; ++i) drift_[i].advance(distance[i]);
}

}  // namespace detail
}  // namespace hyperspring
