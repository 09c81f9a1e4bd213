// Scan-to-keyframe registration with surfaces and edges (scan_matcher.hpp).
#include "sim/scan_matcher.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace hyperspring::detail {

namespace {

constexpr double kRelativeFloor = 1e-3;  // as MapMatcher: unobserved below this fraction of the top eigenvalue
constexpr double kAbsoluteFloor = 0.5;   // … or below half an edge pair's worth of unit Jacobians
constexpr double kFlatness = 0.15;       // a surface: smaller principal variance ≤ this fraction of the larger
constexpr int kReach = 8;                // beams on each side that may fit a return's surface
const double kAgree = std::cos(45.0 * kPi / 180.0);  // paired normals or edge tangents within 45°
constexpr double kOffSurface = 0.1;
constexpr double kCornerNear = 0.08;  // a corner's intersection lies this close to its return [m]  // a farther return this close to an edge's surface line continues it [m]

/// Cells of the reference grid [m]: about the beam spacing at 2 m, so that a search usually ends
/// within the ring around the query's cell.
constexpr double kCell = 0.05;

Vector2d rotate(double c, double s, const Vector2d& p) { return Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y()); }

/// The returns of one surface fit: at most the return and 2·kReach beams on each side.
struct Points {
  std::array<Vector2d, 4 * kReach + 1> p;
  std::size_t n = 0;
  void push_back(const Vector2d& q) { p[n++] = q; }
  std::size_t size() const { return n; }
  const Vector2d* begin() const { return p.data(); }
  const Vector2d* end() const { return p.data() + n; }
};

struct Beams {
  const RangeScan& scan;
  std::vector<Vector2d> p;
  std::vector<char> valid;
  int n = 0;
  int at(int i) const {
    if (scan.full_turn) return ((i % n) + n) % n;
    return i >= 0 && i < n ? i : -1;
  }
  bool linked(int i, int j, double link) const { return j >= 0 && valid[static_cast<std::size_t>(j)] && (p[static_cast<std::size_t>(i)] - p[static_cast<std::size_t>(j)]).norm() <= link; }
};

/// Adds to `pts` the returns from beam i towards side s that continue its surface within `radius` of p_i.
void walk_surface(const Beams& b, int i, int s, const ScanMatchSettings& st, double radius, Points* pts) {
  int last = i;
  for (int k = 1; k <= 2 * kReach; ++k) {
    const int j = b.at(i + s * k);
    if (j == i || !b.linked(last, j, st.link)) break;
    if ((b.p[static_cast<std::size_t>(j)] - b.p[static_cast<std::size_t>(i)]).norm() > radius) break;
    pts->push_back(b.p[static_cast<std::size_t>(j)]);
    last = j;
  }
}

/// The mean and principal axes (unit normal, unit tangent) of `pts`: false unless they are flat.
bool flat_axes(const Points& pts, Vector2d* mean, Vector2d* normal, Vector2d* tangent) {
  Vector2d m = Vector2d::Zero();
  for (const Vector2d& q : pts) m += q;
  m /= static_cast<double>(pts.size());
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  for (const Vector2d& q : pts) C.noalias() += (q - m) * (q - m).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(C);
  if (!(eig.eigenvalues()[0] <= kFlatness * eig.eigenvalues()[1]) || eig.eigenvalues()[1] <= 0.0) return false;
  *mean = m;
  *normal = eig.eigenvectors().col(0);
  *tangent = eig.eigenvectors().col(1);
  return true;
}

/// Principal axes of the returns around beam i on its surface: false if too few or not flat.
bool fit_surface(const Beams& b, int i, const ScanMatchSettings& st, double radius, Vector2d* normal,
                 Vector2d* tangent) {
  Points pts;
  pts.push_back(b.p[static_cast<std::size_t>(i)]);
  for (int s : {-1, 1}) walk_surface(b, i, s, st, radius, &pts);
  Vector2d mean;
  return pts.size() >= 3 && flat_axes(pts, &mean, normal, tangent);
}

/// Whether beam i ends its surface (unit normal `normal`) on side s in front of free space, well
/// inside the range: the next two beams return nothing, or something farther that does not
/// continue the surface (a wall seen at grazing incidence is no edge).
bool is_edge(const Beams& b, int i, int s, const Vector2d& normal, const ScanMatchSettings& st) {
  const double r = b.scan.range[static_cast<std::size_t>(i)];
  if (!(r < st.range_max - st.edge_margin) || !b.linked(i, b.at(i - s), st.link)) return false;
  for (int k = 1; k <= 2; ++k) {
    const int f = b.at(i + s * k);
    if (f < 0 || f == i) return false;  // beyond the field of view: unknown
    if (!b.valid[static_cast<std::size_t>(f)]) continue;
    const double rf = b.scan.range[static_cast<std::size_t>(f)];
    const Vector2d d = b.p[static_cast<std::size_t>(f)] - b.p[static_cast<std::size_t>(i)];
    if (!(rf > r + st.link) || std::abs(normal.dot(d)) < kOffSurface) return false;
  }
  return true;
}

/// The line through the returns from beam i towards side s on one flat surface (at least three
/// within `radius` of p_i): its mean and unit tangent.
bool fit_side(const Beams& b, int i, int s, const ScanMatchSettings& st, double radius, Vector2d* mean,
              Vector2d* tangent) {
  Points pts;
  pts.push_back(b.p[static_cast<std::size_t>(i)]);
  walk_surface(b, i, s, st, radius, &pts);
  Vector2d normal;
  return pts.size() >= 4 && flat_axes(pts, mean, &normal, tangent);
}

/// Where two flat surfaces meet at beam i at more than 45° (a jamb's front corner, a box's
/// corner): the intersection of their lines, if it lies near p_i.
bool find_corner(const Beams& b, int i, const ScanMatchSettings& st, Vector2d* corner) {
  Vector2d m1, t1, m2, t2;
  if (!fit_side(b, i, -1, st, st.normal_radius, &m1, &t1) || !fit_side(b, i, 1, st, st.normal_radius, &m2, &t2))
    return false;
  if (std::abs(t1.dot(t2)) > kAgree) return false;
  // m1 + a t1 = m2 + c t2
  Eigen::Matrix2d A;
  A << t1.x(), -t2.x(), t1.y(), -t2.y();
  const Vector2d ac = A.colPivHouseholderQr().solve(m2 - m1);
  *corner = m1 + ac.x() * t1;
  return (*corner - b.p[static_cast<std::size_t>(i)]).norm() <= kCornerNear;
}

/// The cheap part of is_edge on either side: whether the next beam returns nothing or something farther.
bool may_be_edge(const Beams& b, int i, const ScanMatchSettings& st) {
  const double r = b.scan.range[static_cast<std::size_t>(i)];
  if (!(r < st.range_max - st.edge_margin)) return false;
  for (int s : {-1, 1}) {
    const int f = b.at(i + s);
    if (f >= 0 && f != i && (!b.valid[static_cast<std::size_t>(f)] || b.scan.range[static_cast<std::size_t>(f)] > r + st.link))
      return true;
  }
  return false;
}

}  // namespace

ScanFeatures extract_features(const RangeScan& scan, const ScanMatchSettings& st) {
  Beams b{scan, {}, {}, static_cast<int>(scan.range.size())};
  b.p.resize(scan.range.size(), Vector2d::Zero());
  b.valid.resize(scan.range.size(), 0);
  const bool table = scan.unit.size() == scan.range.size();
  for (int i = 0; i < b.n; ++i) {
    const std::size_t ii = static_cast<std::size_t>(i);
    const double r = scan.range[ii];
    if (!std::isfinite(r)) continue;
    b.valid[ii] = 1;
    if (table) {
      b.p[ii] = r * scan.unit[ii];
    } else {
      const double a = scan.angle_min + i * scan.angle_increment;
      b.p[ii] = Vector2d(r * std::cos(a), r * std::sin(a));
    }
  }
  ScanFeatures out;
  std::size_t corner_at = std::numeric_limits<std::size_t>::max();  // the last corner feature …
  Vector2d corner_return = Vector2d::Zero();                         // … its return …
  double corner_gap = 0.0;                                           // … and that return's distance to it
  for (int i = 0; i < b.n; ++i) {
    if (!b.valid[static_cast<std::size_t>(i)]) continue;
    const Vector2d& p = b.p[static_cast<std::size_t>(i)];
    Vector2d normal = Vector2d::Zero(), tangent = Vector2d::Zero();
    if (!fit_surface(b, i, st, st.normal_radius, &normal, &tangent)) normal.setZero(), tangent.setZero();
    if (normal.dot(p) > 0.0) normal = -normal;  // facing the sensor: a thin wall's two faces differ
    // An edge needs a flat surface behind it, fitted over twice the radius: its tangent is the
    // direction the edge's residual measures along.
    Vector2d edge = Vector2d::Zero(), en = Vector2d::Zero(), et = Vector2d::Zero();
    if (may_be_edge(b, i, st) && fit_surface(b, i, st, 2.0 * st.normal_radius, &en, &et)) {
      const bool lo = is_edge(b, i, -1, en, st), hi = is_edge(b, i, 1, en, st);
      if (lo != hi) {
        const Vector2d back = p - b.p[static_cast<std::size_t>(b.at(i - (hi ? 1 : -1)))];
        edge = et.dot(back) < 0.0 ? Vector2d(-et) : et;
        ++out.edge_count;
      }
    }
    // The last return lies short of the true corner by a uniform fraction of the beam spacing
    // along the surface (r Δφ / cos(incidence)): half of it outward is the corner's unbiased
    // estimate, so that edges seen from near and from far agree.
    Vector2d at = p;
    if (edge.squaredNorm() > 0.0) {
      const double r = p.norm(), incidence = std::max(std::abs(en.dot(p)) / r, 0.05);
      at += 0.5 * std::min(r * std::abs(scan.angle_increment) / incidence, st.link) * edge;
    }
    char corner = 0;
    Vector2d c;
    if (edge.squaredNorm() == 0.0 && normal.squaredNorm() == 0.0 && find_corner(b, i, st, &c)) {
      // One corner feature per corner, however many returns see it: the return nearest the
      // intersection (its side fits least disturbed by the other surface).
      const bool same = corner_at < out.points.size() && (c - out.points[corner_at]).norm() <= kCornerNear;
      if (!same || (c - p).norm() < corner_gap) {
        if (same) out.points[corner_at] = corner_return, out.corners[corner_at] = 0, --out.corner_count;
        at = c;
        corner = 1;
        ++out.corner_count;
        corner_at = out.points.size();
        corner_return = p;
        corner_gap = (c - p).norm();
      }
    }
    out.points.push_back(at);
    out.normals.push_back(normal);
    out.edges.push_back(edge);
    out.corners.push_back(corner);
  }
  return out;
}

void ScanToScan::set_reference(const ScanFeatures& scan, const Pose2& pose, const ScanMatchSettings& st) {
  pose_ = pose;
  points_.clear();
  normals_.clear();
  tangents_.clear();
  edges_.clear();
  corners_.clear();
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  for (std::size_t k = 0; k < scan.points.size(); ++k) {
    if (scan.normals[k].squaredNorm() == 0.0 && scan.edges[k].squaredNorm() == 0.0 && !scan.corners[k]) continue;
    if (scan.edges[k].squaredNorm() > 0.0) edges_.push_back(points_.size());
    if (scan.corners[k]) corners_.push_back(points_.size());
    points_.push_back(pose.head<2>() + rotate(c, s, scan.points[k]));
    normals_.push_back(rotate(c, s, scan.normals[k]));
    tangents_.push_back(rotate(c, s, scan.edges[k]));
  }
  cell_start_.clear();
  cell_points_.clear();
  nx_ = ny_ = 0;
  if (points_.empty()) return;
  Vector2d lo = points_[0], hi = points_[0];
  for (const Vector2d& p : points_) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  origin_ = lo;
  nx_ = static_cast<long>((hi.x() - lo.x()) / kCell) + 1;
  ny_ = static_cast<long>((hi.y() - lo.y()) / kCell) + 1;
  const auto cell_of = [&](const Vector2d& p) {
    return static_cast<std::size_t>(static_cast<long>((p.y() - lo.y()) / kCell) * nx_ +
                                    static_cast<long>((p.x() - lo.x()) / kCell));
  };
  cell_start_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
  for (std::size_t k = 0; k < points_.size(); ++k)  // only surfaces take point-to-line pairs
    if (normals_[k].squaredNorm() > 0.0) ++cell_start_[cell_of(points_[k]) + 1];
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_points_.resize(cell_start_.back());
  std::vector<std::size_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t k = 0; k < points_.size(); ++k)
    if (normals_[k].squaredNorm() > 0.0) cell_points_[fill[cell_of(points_[k])]++] = k;
  // A point within the gate of a reference point lies within ceil(gate / kCell) cells of its cell.
  near_gate_ = st.max_distance;
  const long reach = static_cast<long>(std::ceil(near_gate_ / kCell));
  near_.assign(static_cast<std::size_t>(nx_ * ny_), 0);
  for (long iy = 0; iy < ny_; ++iy)
    for (long ix = 0; ix < nx_; ++ix) {
      const std::size_t c = static_cast<std::size_t>(iy * nx_ + ix);
      if (cell_start_[c] == cell_start_[c + 1]) continue;
      for (long jy = std::max(0L, iy - reach); jy <= std::min(ny_ - 1, iy + reach); ++jy)
        for (long jx = std::max(0L, ix - reach); jx <= std::min(nx_ - 1, ix + reach); ++jx)
          near_[static_cast<std::size_t>(jy * nx_ + jx)] = 1;
    }
}

std::size_t ScanToScan::nearest(const Vector2d& q, const Vector2d& normal, double gate2) const {
  std::size_t best_k = points_.size();
  if (nx_ == 0) return best_k;
  const double fx = std::floor((q.x() - origin_.x()) / kCell), fy = std::floor((q.y() - origin_.y()) / kCell);
  const double reach = std::sqrt(gate2) / kCell + 1.0;  // rings beyond this lie outside the gate
  if (!(fx >= -reach && fy >= -reach && fx <= static_cast<double>(nx_) + reach && fy <= static_cast<double>(ny_) + reach))
    return best_k;
  const long cx = static_cast<long>(fx), cy = static_cast<long>(fy);
  const bool inside = cx >= 0 && cy >= 0 && cx < nx_ && cy < ny_;
  if (inside && gate2 <= near_gate_ * near_gate_ && !near_[static_cast<std::size_t>(cy * nx_ + cx)]) return best_k;
  double best = gate2;
  const auto visit = [&](long ix, long iy) {
    const std::size_t c = static_cast<std::size_t>(iy * nx_ + ix);
    for (std::size_t at = cell_start_[c]; at < cell_start_[c + 1]; ++at) {
      const std::size_t k = cell_points_[at];
      const double d2 = (points_[k] - q).squaredNorm();
      if (d2 > best || (d2 == best && k > best_k)) continue;
      if (normals_[k].dot(normal) < kAgree) continue;  // another face, or a surface seen from its other side
      best = d2, best_k = k;
    }
  };
  for (long ring = 0;; ++ring) {
    // Every point of ring `ring` lies at least (ring − 1)·kCell from q.
    const double near = std::max(0.0, static_cast<double>(ring - 1) * kCell);
    if (near * near > best) break;
    for (long iy = std::max(0L, cy - ring); iy <= std::min(ny_ - 1, cy + ring); ++iy) {
      const bool edge_row = iy == cy - ring || iy == cy + ring;
      if (edge_row) {
        for (long ix = std::max(0L, cx - ring); ix <= std::min(nx_ - 1, cx + ring); ++ix) visit(ix, iy);
      } else {
        if (cx - ring >= 0 && cx - ring < nx_) visit(cx - ring, iy);
        if (ring > 0 && cx + ring >= 0 && cx + ring < nx_) visit(cx + ring, iy);
      }
    }
  }
  return best_k;
}

std::size_t ScanToScan::nearest_edge(const Vector2d& q, const Vector2d& tangent, double gate2) const {
  std::size_t best_k = points_.size();
  double best = gate2;
  for (std::size_t k : edges_) {
    const double d2 = (points_[k] - q).squaredNorm();
    if (d2 < best && tangents_[k].dot(tangent) >= kAgree) best = d2, best_k = k;
  }
  return best_k;
}

std::size_t ScanToScan::nearest_corner(const Vector2d& q, double gate2) const {
  std::size_t best_k = points_.size();
  double best = gate2;
  for (std::size_t k : corners_) {
    const double d2 = (points_[k] - q).squaredNorm();
    if (d2 < best) best = d2, best_k = k;
  }
  return best_k;
}

namespace {

struct Normal {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  double wsum = 0.0, wsum2 = 0.0;
  void add(const Eigen::Vector3d& J, double r, double w) {
    H.noalias() += w * J * J.transpose();
    g.noalias() += w * r * J;
    wsum += w;
    wsum2 += w * r * r;
  }
};

}  // namespace

void ScanToScan::pair_up(const ScanFeatures& scan, const Pose2& x, double gate2, std::vector<Pair>* pairs) const {
  const double c = std::cos(x.z()), sn = std::sin(x.z());
  pairs->assign(scan.points.size(), Pair{points_.size(), 0});
  for (std::size_t k = 0; k < scan.points.size(); ++k) {
    const Vector2d q = x.head<2>() + rotate(c, sn, scan.points[k]);
    Pair& p = (*pairs)[k];
    if (scan.edges[k].squaredNorm() > 0.0) {
      p.j = nearest_edge(q, rotate(c, sn, scan.edges[k]), gate2);
      if (p.j < points_.size()) {
        p.kind = 1;
        continue;
      }
    }
    if (scan.corners[k]) {
      p.j = nearest_corner(q, gate2);
      p.kind = p.j < points_.size() ? 2 : 0;
      continue;
    }
    if (scan.normals[k].squaredNorm() == 0.0) continue;
    p.j = nearest(q, rotate(c, sn, scan.normals[k]), gate2);
    p.kind = p.j < points_.size() ? 3 : 0;
  }
}

ScanMatch ScanToScan::match(const ScanFeatures& scan, const Pose2& guess, const ScanMatchSettings& st) const {
  ScanMatch out;
  out.pose = guess;
  if (points_.empty()) return out;
  Pose2 x = guess;
  const double gate2 = st.max_distance * st.max_distance;
  const double k2 = st.kernel * st.kernel;
  int usable = 0;
  for (std::size_t k = 0; k < scan.points.size(); ++k)
    usable += scan.normals[k].squaredNorm() > 0.0 || scan.edges[k].squaredNorm() > 0.0 || scan.corners[k];
  std::vector<Pair> pairs;
  bool converged = false, repair = true;
  for (int it = 0; it < st.iterations && !converged; ++it) {
    // The pairs are searched again while the pose still moves by more than 1 mm or 1 mrad a step:
    // closer than that they no longer change, and the last steps only settle the fit.
    if (repair) pair_up(scan, x, gate2, &pairs);
    const double c = std::cos(x.z()), sn = std::sin(x.z());
    Normal ne;
    int matched = 0, edges = 0;
    for (std::size_t k = 0; k < scan.points.size(); ++k) {
      const Pair& p = pairs[k];
      if (p.kind == 0) continue;
      const Vector2d rp = rotate(c, sn, scan.points[k]);
      const Vector2d q = x.head<2>() + rp;
      ++matched;
      if (p.kind == 1) {  // an edge pair: the offset along the reference edge's tangent
        const Vector2d& t = tangents_[p.j];
        const double r = t.dot(q - points_[p.j]);
        ne.add(Eigen::Vector3d(t.x(), t.y(), t.dot(Vector2d(-rp.y(), rp.x()))), r, 1.0 / (1.0 + r * r / k2));
        ++edges;
      } else if (p.kind == 2) {  // a corner pair: point-to-point, both axes
        const Vector2d d = q - points_[p.j];
        const double w = 1.0 / (1.0 + d.squaredNorm() / k2);
        ne.add(Eigen::Vector3d(1.0, 0.0, -rp.y()), d.x(), w);
        ne.add(Eigen::Vector3d(0.0, 1.0, rp.x()), d.y(), w);
        ++edges;
      } else {  // a surface pair: point-to-line
        const Vector2d& n = normals_[p.j];
        const double r = n.dot(q - points_[p.j]);
        ne.add(Eigen::Vector3d(n.x(), n.y(), n.dot(Vector2d(-rp.y(), rp.x()))), r, 1.0 / (1.0 + r * r / k2));
      }
    }
    out.matched = matched;
    out.edges = edges;
    out.overlap = usable > 0 ? static_cast<double>(matched) / static_cast<double>(usable) : 0.0;
    out.information = ne.H;
    out.weighted_variance = ne.wsum > 0.0 ? ne.wsum2 / ne.wsum : 0.0;
    if (matched < st.min_points) return out;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(ne.H);
    const double floor = std::max(kAbsoluteFloor, kRelativeFloor * eig.eigenvalues().maxCoeff());
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
      if (eig.eigenvalues()[k] >= floor) step -= (eig.eigenvectors().col(k).dot(ne.g) / eig.eigenvalues()[k]) * eig.eigenvectors().col(k);
    x += step;
    converged = step.head<2>().norm() < 1e-4 && std::abs(step.z()) < 1e-4;  // 0.1 mm, 0.1 mrad
    repair = step.head<2>().norm() > 1e-3 || std::abs(step.z()) > 1e-3;
  }
  out.ok = (x.head<2>() - guess.head<2>()).norm() <= st.max_distance;
  if (out.ok) out.pose = x;
  return out;
}

}  // namespace hyperspring::detail
