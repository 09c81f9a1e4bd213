// Laser settings validation and scan → world points (ROS LaserScan conventions).
#include "hyperspring/sim/laser_scan.hpp"

#include <cmath>
#include <string>

#include "common/validation.hpp"

namespace hyperspring {

void validate(const LaserSettings& s, const char* name) {
  const std::string p = std::string(name) + ".";
  if (s.beams < 1) throw_invalid(p + "beams must be >= 1, got " + std::to_string(s.beams));
  require_finite((p + "angle_min").c_str(), s.angle_min);
  require_positive((p + "angle_increment").c_str(), s.angle_increment);
  const double span = (s.beams - 1) * s.angle_increment;
  if (span >= kTwoPi + 1e-9)
    throw_invalid(p + "angle_increment: (beams - 1) * angle_increment must be < 2*pi (no repeated beam), got " +
                  format_value(span) + " rad");
  require_non_negative((p + "range_min").c_str(), s.range_min);
  require_positive((p + "range_max").c_str(), s.range_max);
  if (!(s.range_min < s.range_max))
    throw_invalid(p + "range_min must be < range_max, got " + format_value(s.range_min) + " >= " +
                  format_value(s.range_max));
  require_non_negative((p + "noise_std").c_str(), s.noise_std);
  if (!std::isfinite(s.dropout_probability) || s.dropout_probability < 0.0 || s.dropout_probability >= 1.0)
    throw_invalid(p + "dropout_probability must be in [0, 1), got " + format_value(s.dropout_probability));
}

RowMatrixX2d LaserScan::points_world(const Pose2& sensor_pose) const {
  RowMatrixX2d out(valid_returns(), 2);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < ranges.size(); ++i) {
    const double r = ranges[i];
    if (!std::isfinite(r)) continue;
    const double a = sensor_pose.z() + angle_min + static_cast<double>(i) * angle_increment;
    out(k, 0) = sensor_pose.x() + r * std::cos(a);
    out(k, 1) = sensor_pose.y() + r * std::sin(a);
    ++k;
  }
  return out;
}

Eigen::Index LaserScan::valid_returns() const {
  Eigen::Index n = 0;
  for (Eigen::Index i = 0; i < ranges.size(); ++i) n += std::isfinite(ranges[i]) ? 1 : 0;
  return n;
}

}  // namespace hyperspring
