// Path helpers: resampling a polyline by arc length and deriving continuous
// headings along it. Paths are N×2 [m]; headings are radians, unwrapped (no
// 2π jumps between consecutive entries).
#pragma once

#include <optional>

#include "hyperspring/types.hpp"

namespace hyperspring {

/// Arc-length parameter of each vertex, starting at 0 [m].
VectorXd arc_length(const PointsRef& polyline);

/// `count` points (≥ 2) equally spaced by arc length along the polyline (≥ 2
/// vertices, total length > 0). The first and last vertices are kept exactly.
RowMatrixX2d resample_polyline(const PointsRef& polyline, Eigen::Index count);

/// Unwraps angles so that consecutive entries differ by at most π.
VectorXd unwrap_angles(const Eigen::Ref<const VectorXd>& angles);

enum class HeadingRule {
  tangent,      ///< direction of the path (central differences), the object travels lengthwise
  interpolate,  ///< start heading to goal heading, linear in arc length
};

/// Headings along a path (N ≥ 2), continuous. When given, the start and goal
/// headings replace the first and last entries (the whole sequence unwrapped
/// around them); `interpolate` requires both.
VectorXd path_headings(const PointsRef& path, HeadingRule rule = HeadingRule::tangent,
                       std::optional<double> start_heading = std::nullopt,
                       std::optional<double> goal_heading = std::nullopt);

}  // namespace hyperspring
