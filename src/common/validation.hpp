// Argument checks shared by every public entry point. Each throws
// std::invalid_argument (ValueError in Python) with a message that names the
// argument, what it got and what it expected. Never assert, never default.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "hyperspring/types.hpp"

namespace hyperspring {

/// Formats a double with enough digits to round-trip (so a message shows the real value).
std::string format_value(double value);

[[noreturn]] void throw_invalid(const std::string& message);

/// Throws unless `value` is finite.
void require_finite(const char* name, double value);
/// Throws unless `value` is finite and > 0.
void require_positive(const char* name, double value);
/// Throws unless `value` is finite and ≥ 0.
void require_non_negative(const char* name, double value);
/// Throws unless every entry of the N×2 matrix is finite (names the first bad row).
void require_finite_points(const char* name, const PointsRef& points);
/// Throws unless the pose is finite.
void require_finite_pose(const char* name, const Pose2& pose);
/// Throws unless every entry is finite.
void require_finite_vector(const char* name, const Eigen::Ref<const VectorXd>& values);

}  // namespace hyperspring
