// Point-to-line ICP against the prior map's exact geometry (map_matcher.hpp).
#include "sim/map_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace hyperspring::detail {

namespace {

/// Fraction of the largest eigenvalue under which a direction counts as unobserved,
/// and the absolute floor (a handful of returns' worth of unit normals).
constexpr double kRelativeFloor = 1e-3;
constexpr double kAbsoluteFloor = 2.0;
/// Rotation is scaled by this length [m] so that its eigenvalue compares with translation's.
constexpr double kRotationScale = 1.0;

double point_segment(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double f = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + f * ab - p).norm();
}

/// Distance between segment a–b and the axis-aligned box [lo, hi] (0 if they meet).
double segment_box(const Vector2d& a, const Vector2d& b, const Vector2d& lo, const Vector2d& hi) {
  // Liang–Barsky clip: does the segment enter the box?
  double t0 = 0.0, t1 = 1.0;
  const Vector2d d = b - a;
  bool meets = true;
  for (int k = 0; k < 2 && meets; ++k) {
    if (d[k] == 0.0) {
      meets = a[k] >= lo[k] && a[k] <= hi[k];
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    meets = t0 <= t1;
  }
  if (meets) return 0.0;
  const auto box_point = [&](const Vector2d& p) { return (p - p.cwiseMax(lo).cwiseMin(hi)).norm(); };
  double best = std::min(box_point(a), box_point(b));
  const Vector2d corners[4] = {lo, Vector2d(hi.x(), lo.y()), hi, Vector2d(lo.x(), hi.y())};
  for (const Vector2d& c : corners) best = std::min(best, point_segment(c, a, b));
  return best;
}

}  // namespace

MapMatcher::MapMatcher(const Obstacles& prior, double max_distance) : max_distance_(max_distance) {
  Vector2d lo = Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const ConvexPolygon& poly : prior.polygons) {
    const RowMatrixX2d& v = poly.vertices;
    const Eigen::Index n = v.rows();
    for (Eigen::Index i = 0; i < n; ++i) {
      const Vector2d a = v.row(i).transpose(), b = v.row((i + 1) % n).transpose();
      lo = lo.cwiseMin(a);
      hi = hi.cwiseMax(a);
      segments_.push_back(Segment{a, b});
    }
  }
  for (const Circle& c : prior.circles) {
    circles_.push_back(c);
    lo = lo.cwiseMin(c.center - Vector2d::Constant(c.radius));
    hi = hi.cwiseMax(c.center + Vector2d::Constant(c.radius));
  }
  if (segments_.empty() && circles_.empty()) return;
  origin_ = lo - Vector2d::Constant(2.0 * max_distance_);
  const Vector2d extent = hi - lo + Vector2d::Constant(4.0 * max_distance_);
  // Cells of half the gate keep the candidate lists short (a few edges each) on grid maps.
  cell_size_ = std::max({0.5 * max_distance_, extent.x() / 1024.0, extent.y() / 1024.0});
  nx_ = static_cast<long>(std::ceil(extent.x() / cell_size_)) + 1;
  ny_ = static_cast<long>(std::ceil(extent.y() / cell_size_)) + 1;
  buckets_.assign(static_cast<std::size_t>(nx_ * ny_), {});
  const Vector2d d = Vector2d::Constant(max_distance_);
  for (std::size_t k = 0; k < segments_.size(); ++k)
    insert(k, segments_[k].a.cwiseMin(segments_[k].b) - d, segments_[k].a.cwiseMax(segments_[k].b) + d);
  for (std::size_t k = 0; k < circles_.size(); ++k) {
    const Vector2d r = Vector2d::Constant(circles_[k].radius) + d;
    insert(segments_.size() + k, circles_[k].center - r, circles_[k].center + r);
  }
  prune();
}

// Keeps in each cell only the edges that can be nearest to some point of it: an edge
// whose distance to the cell exceeds the smallest farthest-point distance of another
// edge (a convex function's maximum over the cell is at a corner) never wins there.
// Circles are always kept. On grid maps this cuts the lists from tens to a few.
void MapMatcher::prune() {
  for (long iy = 0; iy < ny_; ++iy) {
    for (long ix = 0; ix < nx_; ++ix) {
      std::vector<std::size_t>& items = buckets_[cell(ix, iy)];
      if (items.size() < 2) continue;
      const Vector2d lo = origin_ + cell_size_ * Vector2d(static_cast<double>(ix), static_cast<double>(iy));
      const Vector2d hi = lo + Vector2d::Constant(cell_size_);
      const Vector2d corners[4] = {lo, Vector2d(hi.x(), lo.y()), hi, Vector2d(lo.x(), hi.y())};
      double upper = std::numeric_limits<double>::infinity();
      for (std::size_t item : items) {
        if (item >= segments_.size()) continue;
        double far = 0.0;
        for (const Vector2d& c : corners) far = std::max(far, point_segment(c, segments_[item].a, segments_[item].b));
        upper = std::min(upper, far);
      }
      items.erase(std::remove_if(items.begin(), items.end(),
                                 [&](std::size_t item) {
                                   return item < segments_.size() &&
                                          segment_box(segments_[item].a, segments_[item].b, lo, hi) > upper;
                                 }),
                  items.end());
    }
  }
}


void MapMatcher::insert(std::size_t item, const Vector2d& lo, const Vector2d& hi) {
  const long x0 = std::max(0L, static_cast<long>(std::floor((lo.x() - origin_.x()) / cell_size_)));
  const long y0 = std::max(0L, static_cast<long>(std::floor((lo.y() - origin_.y()) / cell_size_)));
  const long x1 = std::min(nx_ - 1, static_cast<long>(std::floor((hi.x() - origin_.x()) / cell_size_)));
  const long y1 = std::min(ny_ - 1, static_cast<long>(std::floor((hi.y() - origin_.y()) / cell_size_)));
  for (long iy = y0; iy <= y1; ++iy)
    for (long ix = x0; ix <= x1; ++ix) buckets_[cell(ix, iy)].push_back(item);
}

bool MapMatcher::nearest(const Vector2d& q, Vector2d* point, Vector2d* normal) const {
  return nearest(q, point, normal, Vector2d::Zero(), -2.0);
}

bool MapMatcher::nearest(const Vector2d& q, Vector2d* point, Vector2d* normal, const Vector2d& facing,
                         double agreement) const {
  if (buckets_.empty()) return false;
  const double fx = std::floor((q.x() - origin_.x()) / cell_size_), fy = std::floor((q.y() - origin_.y()) / cell_size_);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < static_cast<double>(nx_) && fy < static_cast<double>(ny_))) return false;
  double best = max_distance_ * max_distance_;
  bool found = false;
  for (std::size_t item : buckets_[cell(static_cast<long>(fx), static_cast<long>(fy))]) {
    Vector2d m, n;
    if (item < segments_.size()) {
      const Segment& s = segments_[item];
      const Vector2d ab = s.b - s.a;
      const double len2 = ab.squaredNorm();
      const double f = len2 > 0.0 ? std::clamp((q - s.a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      m = s.a + f * ab;
      n = Vector2d(ab.y(), -ab.x()) / std::sqrt(len2);  // outward for counter-clockwise polygons
    } else {
      const Circle& c = circles_[item - segments_.size()];
      const Vector2d r = q - c.center;
      const double rn = r.norm();
      n = rn > 0.0 ? Vector2d(r / rn) : Vector2d(1.0, 0.0);
      m = c.center + c.radius * n;
    }
    if (agreement >= -1.0 && n.dot(facing) < agreement) continue;
    const double d2 = (q - m).squaredNorm();
    if (d2 <= best) {
      best = d2;
      *point = m;
      *normal = n;
      found = true;
    }
  }
  return found;
}

MatchResult MapMatcher::match(const std::vector<Vector2d>& local, const Pose2& guess, const MatchSettings& s,
                              const std::vector<Vector2d>* normals) const {
  if (normals && normals->size() != local.size())
    throw std::invalid_argument("MapMatcher::match: one normal per return needed");
  MatchResult out;
  out.pose = guess;
  out.valid = static_cast<int>(local.size());
  Pose2 x = guess;
  for (int it = 0; it < s.iterations; ++it) {
    const double c = std::cos(x.z()), sn = std::sin(x.z());
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    int matched = 0;
    double sum2 = 0.0, wsum = 0.0, wsum2 = 0.0;
    for (std::size_t k = 0; k < local.size(); ++k) {
      const Vector2d& p = local[k];
      const Vector2d rp(c * p.x() - sn * p.y(), sn * p.x() + c * p.y());
      const Vector2d q = x.head<2>() + rp;
      Vector2d m, n;
      const Vector2d* pn = normals ? &(*normals)[k] : nullptr;
      const bool check = pn && s.normal_agreement >= -1.0 && pn->squaredNorm() > 0.0;
      const Vector2d facing = check ? Vector2d(c * pn->x() - sn * pn->y(), sn * pn->x() + c * pn->y()) : Vector2d::Zero();
      if (!nearest(q, &m, &n, facing, check ? s.normal_agreement : -2.0)) continue;
      const double r = n.dot(q - m);
      const double w = s.cauchy ? 1.0 / (1.0 + (r / s.huber) * (r / s.huber))
                                : std::abs(r) <= s.huber ? 1.0 : s.huber / std::abs(r);
      const Eigen::Vector3d J(n.x(), n.y(), n.dot(Vector2d(-rp.y(), rp.x())) / kRotationScale);
      H.noalias() += w * J * J.transpose();
      g.noalias() += w * r * J;
      sum2 += r * r;
      wsum += w;
      wsum2 += w * r * r;
      ++matched;
    }
    out.matched = matched;
    out.rms = matched > 0 ? std::sqrt(sum2 / matched) : 0.0;
    out.weighted_variance = wsum > 0.0 ? wsum2 / wsum : 0.0;
    const Eigen::Vector3d unscale(1.0, 1.0, kRotationScale);  // back to θ in radians
    out.information = unscale.asDiagonal() * H * unscale.asDiagonal();
    if (matched < s.min_points) break;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(H);
    const double floor = std::max(kAbsoluteFloor, kRelativeFloor * eig.eigenvalues().maxCoeff());
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    out.observed_directions = 0;
    for (int k = 0; k < 3; ++k) {
      if (eig.eigenvalues()[k] < floor) continue;
      const Eigen::Vector3d v = eig.eigenvectors().col(k);
      step -= (v.dot(g) / eig.eigenvalues()[k]) * v;
      ++out.observed_directions;
    }
    if (out.observed_directions == 0) break;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> txy(H.topLeftCorner<2, 2>());
    out.variance = std::max(out.rms * out.rms, 1e-6) / std::max(txy.eigenvalues().minCoeff(), 1.0);
    x += Pose2(step.x(), step.y(), step.z() / kRotationScale);
    if (step.head<2>().norm() < 1e-5 && std::abs(step.z()) < 1e-5) break;  // 10 µm, 10 µrad
  }
  if (out.matched < s.min_points) {
    out.status = MatchStatus::few_points;
  } else if (out.observed_directions == 0) {
    out.status = MatchStatus::degenerate;
  } else if (out.matched < s.min_inlier_fraction * out.valid || (x.head<2>() - guess.head<2>()).norm() > s.max_distance) {
    out.status = MatchStatus::map_mismatch;
  } else {
    out.status = MatchStatus::accepted;
    out.pose = x;
  }
  return out;
}

}  // namespace hyperspring::detail
