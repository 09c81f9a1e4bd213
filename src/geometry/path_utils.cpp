// Path helpers. Resampling walks the polyline once; headings are atan2 of
// finite differences, unwrapped by whole turns so consecutive entries differ by
// at most π.
#include "hyperspring/geometry/path_utils.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "common/validation.hpp"

namespace hyperspring {

namespace {


void require_vertices(const char* name, const PointsRef& points, Eigen::Index at_least) {
  if (points.rows() < at_least)
    throw_invalid(std::string(name) + " must be N×2 with N ≥ " + std::to_string(at_least) + ", got " +
                  std::to_string(points.rows()) + "×2");
  require_finite_points(name, points);
}

/// Cumulative arc length; the caller has checked the points.
VectorXd cumulative_length(const PointsRef& p) {
  VectorXd s(p.rows());
  if (p.rows() == 0) return s;
  s[0] = 0.0;
  for (Eigen::Index i = 1; i < p.rows(); ++i) s[i] = s[i - 1] + std::hypot(p(i, 0) - p(i - 1, 0), p(i, 1) - p(i - 1, 1));
  return s;
}

double require_total_length(const char* name, const VectorXd& s) {
  const double total = s[s.size() - 1];
  if (!std::isfinite(total) || !(total > 0.0))
    throw_invalid(std::string(name) + " must have a finite total length > 0, got " + format_value(total) + " m");
  return total;
}

}  // namespace

VectorXd arc_length(const PointsRef& polyline) {
  require_vertices("polyline", polyline, 1);
  return cumulative_length(polyline);
}

RowMatrixX2d resample_polyline(const PointsRef& polyline, Eigen::Index count) {
  require_vertices("polyline", polyline, 2);
  if (count < 2) throw_invalid("count must be >= 2, got " + std::to_string(count));
  const VectorXd s = cumulative_length(polyline);
  const double total = require_total_length("polyline", s);
  const Eigen::Index n = polyline.rows();
  RowMatrixX2d out(count, 2);
  out.row(0) = polyline.row(0);
  Eigen::Index j = 0;  // current segment: s[j] ≤ target ≤ s[j + 1]
  for (Eigen::Index k = 1; k + 1 < count; ++k) {
    const double target = total * (static_cast<double>(k) / static_cast<double>(count - 1));
    while (j + 2 < n && s[j + 1] < target) ++j;
    const double len = s[j + 1] - s[j];
    // len > 0 here: a zero-length segment has s[j + 1] = s[j] < target, so the walk skips it
    // unless it is the last one, which the total > 0 and target < total exclude.
    const double u = len > 0.0 ? std::min(1.0, std::max(0.0, (target - s[j]) / len)) : 0.0;
    out(k, 0) = polyline(j, 0) + u * (polyline(j + 1, 0) - polyline(j, 0));
    out(k, 1) = polyline(j, 1) + u * (polyline(j + 1, 1) - polyline(j, 1));
  }
  out.row(count - 1) = polyline.row(n - 1);
  return out;
}

VectorXd unwrap_angles(const Eigen::Ref<const VectorXd>& angles) {
  require_finite_vector("angles", angles);
  VectorXd out = angles;
  for (Eigen::Index i = 1; i < angles.size(); ++i) {
    // Whole turns that bring entry i nearest its unwrapped predecessor.
    const double turns = std::round((angles[i] - out[i - 1]) / kTwoPi);
    if (turns == 0.0) continue;  // already continuous: keep the bits
    out[i] = angles[i] - turns * kTwoPi;
    // The subtraction rounds; a step of π plus an ulp would break the guarantee.
    if (out[i] - out[i - 1] > kPi) out[i] -= kTwoPi;
    if (out[i] - out[i - 1] < -kPi) out[i] += kTwoPi;
  }
  return out;
}

VectorXd path_headings(const PointsRef& path, HeadingRule rule, std::optional<double> start_heading,
                       std::optional<double> goal_heading) {
  require_vertices("path", path, 2);
  if (start_heading) require_finite("start_heading", *start_heading);
  if (goal_heading) require_finite("goal_heading", *goal_heading);
  const Eigen::Index n = path.rows();
  const VectorXd s = cumulative_length(path);
  const double total = require_total_length("path", s);

  if (rule == HeadingRule::interpolate) {
    if (!start_heading || !goal_heading)
      throw_invalid(std::string("HeadingRule.interpolate needs both start_heading and goal_heading, got ") +
                    (start_heading ? "" : "no start_heading") + (!start_heading && !goal_heading ? " and " : "") +
                    (goal_heading ? "" : "no goal_heading"));
    const double a = *start_heading, b = *goal_heading;
    VectorXd h(n);
    h[0] = a;
    for (Eigen::Index i = 1; i + 1 < n; ++i) h[i] = a + (b - a) * (s[i] / total);
    h[n - 1] = b;
    for (Eigen::Index i = 1; i < n; ++i)
      if (!(std::abs(h[i] - h[i - 1]) <= kPi))
        throw_invalid("HeadingRule.interpolate: goal_heading − start_heading = " + format_value(b - a) +
                      " rad turns more than π between pathway points " + std::to_string(i - 1) + " and " +
                      std::to_string(i) + "; use more points or a goal heading nearer the start heading");
    return h;
  }

  // Tangent: central differences inside, one-sided at the ends. A zero difference
  // (repeated vertex, or a path that doubles back on itself) has no direction: it
  // takes its nearest neighbour's heading, earlier neighbours first. A positive
  // total length guarantees at least one direction.
  VectorXd raw(n);
  std::vector<char> known(static_cast<std::size_t>(n), 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index lo = i == 0 ? 0 : i - 1, hi = i + 1 == n ? n - 1 : i + 1;
    const double dx = path(hi, 0) - path(lo, 0), dy = path(hi, 1) - path(lo, 1);
    if (dx != 0.0 || dy != 0.0) {
      raw[i] = std::atan2(dy, dx);
      known[static_cast<std::size_t>(i)] = 1;
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (known[static_cast<std::size_t>(i)]) continue;
    for (Eigen::Index d = 1; d < n; ++d) {
      if (i - d >= 0 && known[static_cast<std::size_t>(i - d)] == 1) {
        raw[i] = raw[i - d];
        break;
      }
      if (i + d < n && known[static_cast<std::size_t>(i + d)] == 1) {
        raw[i] = raw[i + d];
        break;
      }
    }
  }
  if (start_heading) raw[0] = *start_heading;
  if (goal_heading) raw[n - 1] = *goal_heading;
  return unwrap_angles(raw);
}

}  // namespace hyperspring
