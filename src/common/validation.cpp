// Argument checks: every message names the argument, the value and the expectation.
#include "common/validation.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace hyperspring {

// The shortest text that reads back as `value`, in %g style without a needless
// exponent: "0.049" (not "0.049000000000000002"), "20", "1e-05".
std::string format_value(double value) {
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  char buf[40];
  int digits = 1;
  for (; digits < std::numeric_limits<double>::max_digits10; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  std::snprintf(buf, sizeof buf, "%.*e", digits - 1, value);
  const int exponent = value == 0.0 ? 0 : std::atoi(std::strchr(buf, 'e') + 1);
  const int precision = exponent >= digits && exponent < 16 ? exponent + 1 : digits;
  std::snprintf(buf, sizeof buf, "%.*g", precision, value);
  return buf;
}

void throw_invalid(const std::string& message) { throw std::invalid_argument(message); }

void require_finite(const char* name, double value) {
  if (!std::isfinite(value)) throw_invalid(std::string(name) + " must be finite, got " + format_value(value));
}

void require_positive(const char* name, double value) {
  if (!std::isfinite(value) || !(value > 0.0))
    throw_invalid(std::string(name) + " must be finite and > 0, got " + format_value(value));
}

void require_non_negative(const char* name, double value) {
  if (!std::isfinite(value) || !(value >= 0.0))
    throw_invalid(std::string(name) + " must be finite and >= 0, got " + format_value(value));
}

void require_finite_points(const char* name, const PointsRef& points) {
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (!std::isfinite(points(i, 0)) || !std::isfinite(points(i, 1))) {
      throw_invalid(std::string(name) + " must be finite, got (" + format_value(points(i, 0)) + ", " +
                    format_value(points(i, 1)) + ") at row " + std::to_string(i));
    }
  }
}

void require_finite_pose(const char* name, const Pose2& pose) {
  if (!pose.allFinite())
    throw_invalid(std::string(name) + " must be finite, got (" + format_value(pose.x()) + ", " +
                  format_value(pose.y()) + ", " + format_value(pose.z()) + ")");
}

void require_finite_vector(const char* name, const Eigen::Ref<const VectorXd>& values) {
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw_invalid(std::string(name) + " must be finite, got " + format_value(values[i]) + " at index " +
                    std::to_string(i));
}

}  // namespace hyperspring
