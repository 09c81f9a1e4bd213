// Laser settings validation and scan → world points (ROS LaserScan conventions).
#include "hyperspring/sim/laser_scan.hpp"

#include <cmath>
#include <algorithm>
#include <string>
#include <utility>

#include "common/validation.hpp"

namespace hyperspring {

void validate(const LaserSettings& s, const char* name) {
  const std::string p = std::string(name) + ".";
  constexpr int kMaxBeams = 100'000;  // beams of one scan (docs/reliability.md, "Limits")
  if (s.beams < 1) throw_invalid(p + "beams must be >= 1, got " + std::to_string(s.beams));
  if (s.beams > kMaxBeams)
    throw_invalid(p + "beams must be <= " + std::to_string(kMaxBeams) + " (beams of one scan), got " +
                  std::to_string(s.beams));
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
    if (!(std::isfinite(r) && r >= range_min && r <= range_max)) continue;
    const double a = sensor_pose.z() + angle_min + static_cast<double>(i) * angle_increment;
    out(k, 0) = sensor_pose.x() + r * std::cos(a);
    out(k, 1) = sensor_pose.y() + r * std::sin(a);
    ++k;
  }
  return out;
}

void validate(const LaserScan& s, const char* name) {
  const std::string p = std::string(name) + ".";
  for (const auto& [field, v] : {std::pair<const char*, double>{"angle_min", s.angle_min},
                                 {"angle_max", s.angle_max}, {"angle_increment", s.angle_increment},
                                 {"range_min", s.range_min}, {"range_max", s.range_max}, {"time", s.time}})
    if (!std::isfinite(v)) throw_invalid(p + field + " must be finite, got " + format_value(v));
  if (s.angle_increment == 0.0) throw_invalid(p + "angle_increment must be non-zero");
  if (!(s.range_min >= 0.0)) throw_invalid(p + "range_min must be >= 0, got " + format_value(s.range_min));
  if (!(s.range_min < s.range_max))
    throw_invalid(p + "range_max must be > range_min, got " + format_value(s.range_max) + " <= " +
                  format_value(s.range_min));
  if (s.ranges.size() < 1) throw_invalid(p + "ranges must hold at least one beam");
  const double steps = (s.angle_max - s.angle_min) / s.angle_increment;
  const double beams = static_cast<double>(s.ranges.size());
  if (!(steps > -1e-6) || std::abs(steps + 1.0 - beams) > 0.01)
    throw_invalid(p + "ranges holds " + std::to_string(s.ranges.size()) + " beams, but (angle_max - angle_min) / " +
                  "angle_increment + 1 = " + format_value(steps + 1.0) + " (angle_max is the last beam's angle)");
  if (s.intensities.size() != 0 && s.intensities.size() != s.ranges.size())
    throw_invalid(p + "intensities must be empty or hold one value per beam (" + std::to_string(s.ranges.size()) +
                  "), got " + std::to_string(s.intensities.size()));
  if (!s.pose_true.allFinite() || !s.pose_believed.allFinite()) throw_invalid(p + "pose must be finite");
}

Eigen::Index LaserScan::valid_returns() const {
  Eigen::Index n = 0;
  for (Eigen::Index i = 0; i < ranges.size(); ++i)
    n += std::isfinite(ranges[i]) && ranges[i] >= range_min && ranges[i] <= range_max ? 1 : 0;
  return n;
}

}  // namespace hyperspring
