// The formation certificate (see the header): certify_path for the rectangle, and
// for each disc a sub-sampled sweep of its centre with grid queries for the points
// and direct distances for circles and polygons.
#include "hyperspring/geometry/formation_certificate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/validation.hpp"
#include "geometry/point_grid.hpp"
#include "hyperspring/cancellation.hpp"

namespace hyperspring {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Signed clearance of a disc (centre x, radius r) against every obstacle, capped at `cap`.
class DiscProbe {
 public:
  DiscProbe(const Obstacles& o, double r, double cap)
      : o_(o), r_(r), cap_(cap), grid_(o.points, std::max(0.05, 0.5 * (r + cap))) {}
  double clearance(const Vector2d& x) const {
    double best = cap_;
    const Vector2d half = Vector2d::Constant(r_ + cap_);
    grid_.for_each_in_box(x - half, x + half, [&](const Vector2d& p, int) { best = std::min(best, (p - x).norm() - r_); });
    for (const Circle& c : o_.circles) best = std::min(best, (c.center - x).norm() - c.radius - r_);
    for (const ConvexPolygon& g : o_.polygons) best = std::min(best, polygon_signed_distance(g, x) - r_);
    return best;
  }

 private:
  const Obstacles& o_;
  double r_, cap_;
  PointGrid grid_;
};

Vector2d disc_centre(const Pose2& p, double s) { return Vector2d(p.x() + s * std::cos(p.z()), p.y() + s * std::sin(p.z())); }

}  // namespace

FormationCertificateResult certify_formation(const PosesRef& poses, double length, double width, double s1, double s2,
                                             double robot_radius, const Obstacles& obstacles,
                                             const CertificateSettings& settings, double robot_cap) {
  require_finite("s1", s1);
  require_finite("s2", s2);
  require_non_negative("robot_radius", robot_radius);
  require_positive("robot_cap", robot_cap);
  FormationCertificateResult out;
  out.object = certify_path(poses, length, width, obstacles, settings);  // checks poses, sizes, obstacles
  const bool empty = obstacles.points.rows() == 0 && obstacles.polygons.empty() && obstacles.circles.empty();
  if (empty) {
    out.robot_clearance = out.clearance_lower_bound = kInf;
    out.collision_free = true;
    return out;
  }
  const DiscProbe probe(obstacles, robot_radius, robot_cap);
  const double tol = settings.corner_tolerance, reach = std::max(std::abs(s1), std::abs(s2));
  double best = kInf, largest_step = 0.0;
  const Eigen::Index n = poses.rows();
  auto visit = [&](const Pose2& p, Eigen::Index seg) {
    for (int robot = 1; robot <= 2; ++robot) {
      const double c = probe.clearance(disc_centre(p, robot == 1 ? s1 : s2));
      if (c < best) {
        best = c;
        out.robot_segment = seg;
        out.robot = robot;
      }
    }
  };
  if (n == 1) visit(poses.row(0).transpose(), 0);
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    poll_cancellation();
    const Pose2 a = poses.row(i).transpose(), b = poses.row(i + 1).transpose();
    const double motion = std::hypot(b.x() - a.x(), b.y() - a.y()) + reach * std::abs(b.z() - a.z());
    const Eigen::Index m = static_cast<Eigen::Index>(std::max(1.0, std::ceil(motion / tol)));
    largest_step = std::max(largest_step, motion / static_cast<double>(m));
    for (Eigen::Index k = 0; k < m; ++k) visit(a + (static_cast<double>(k) / static_cast<double>(m)) * (b - a), i);
    if (i + 2 == n) visit(b, i);
  }
  out.robot_clearance = best;
  out.clearance_lower_bound = std::min(out.object.clearance_lower_bound, best - 0.5 * largest_step);
  out.collision_free = out.object.collision_free && best > 0.0;
  return out;
}

}  // namespace hyperspring
