// Path helpers: resampling a polyline by arc length and deriving continuous
// headings along it. Paths are N×2 [m]; headings are radians, unwrapped (no
// 2π jumps between consecutive entries: every step is at most π in magnitude).
#pragma once

#include <optional>

#include "hyperspring/types.hpp"

namespace hyperspring {

/// Arc-length parameter of each vertex (N ≥ 1 finite vertices), starting at 0 [m].
VectorXd arc_length(const PointsRef& polyline);

/// `count` points (≥ 2) equally spaced by arc length along the polyline (≥ 2 finite
/// vertices, total length finite and > 0; repeated vertices are fine). The first and
/// last vertices are kept bit-exactly [m].
RowMatrixX2d resample_polyline(const PointsRef& polyline, Eigen::Index count);

/// Unwraps finite angles [rad] so that consecutive entries differ by at most π: each
/// entry is shifted by a whole number of turns; the first entry, and any entry already
/// less than π from its unwrapped predecessor, keeps its bits. Empty in, empty out.
VectorXd unwrap_angles(const Eigen::Ref<const VectorXd>& angles);

enum class HeadingRule {
  tangent,      ///< direction of the path (central differences), the object travels lengthwise
  interpolate,  ///< start heading to goal heading, linear in arc length
};

/// Headings along a path (N ≥ 2 finite vertices, positive length) [rad], continuous.
/// tangent: atan2 of the central difference (one-sided at the ends; at a repeated
/// vertex the nearest non-degenerate neighbour's heading), unwrapped. When given, the
/// start heading replaces the first entry exactly and the goal heading the last one
/// shifted by whole turns, the whole sequence unwrapped around them.
/// interpolate: start + (goal − start)·s/S, both required (std::invalid_argument
/// otherwise) and used literally, so goal − start sets the turn's direction and size;
/// throws if a step would exceed π.
VectorXd path_headings(const PointsRef& path, HeadingRule rule = HeadingRule::tangent,
                       std::optional<double> start_heading = std::nullopt,
                       std::optional<double> goal_heading = std::nullopt);

}  // namespace hyperspring
