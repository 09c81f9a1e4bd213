// The mover tracker (mover_tracker.hpp, docs/movers.md "Tracking and prediction").
#include "sim/mover_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>
#include <unordered_map>

namespace hyperspring::detail {

namespace {

/// A visible face's centroid lies this fraction of the half extent in front of the body's centre.
constexpr double kFaceDepth = 0.7;
/// A cluster's radius is never taken smaller than this [m].
constexpr double kMinRadius = 0.1;

std::int64_t pack(std::int64_t cx, std::int64_t cy) {
  return static_cast<std::int64_t>((static_cast<std::uint64_t>(cx) << 32) ^ (static_cast<std::uint64_t>(cy) & 0xffffffffull));
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

/// The largest eigenvalue of a symmetric 2×2 matrix.
double max_eigenvalue(const Eigen::Matrix2d& m) {
  const double mean = 0.5 * (m(0, 0) + m(1, 1));
  const double half = 0.5 * (m(0, 0) - m(1, 1));
  return mean + std::sqrt(half * half + m(0, 1) * m(0, 1));
}

/// The inverse of a symmetric positive definite 2×2 matrix.
Eigen::Matrix2d inverse2(const Eigen::Matrix2d& m) {
  const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  Eigen::Matrix2d out;
  out << m(1, 1), -m(0, 1), -m(1, 0), m(0, 0);
  return out / det;
}

}  // namespace

double MoverTrack::position_std(double dt, double acceleration_std) const {
  const Eigen::Matrix2d pp = covariance.topLeftCorner<2, 2>(), pv = covariance.topRightCorner<2, 2>();
  const Eigen::Matrix2d vv = covariance.bottomRightCorner<2, 2>();
  const double q = acceleration_std * acceleration_std * std::pow(dt, 4) / 4.0;
  const Eigen::Matrix2d p = pp + dt * (pv + pv.transpose()) + dt * dt * vv + q * Eigen::Matrix2d::Identity();
  return std::sqrt(std::max(0.0, max_eigenvalue(p)));
}

MoverTracker::MoverTracker(const MoverTrackingSettings& settings, const Obstacles& prior, const Vector2d& lower,
                           const Vector2d& upper)
    : settings_(settings), lower_(lower), upper_(upper) {
  const double tol = settings_.map_tolerance;
  cell_ = std::clamp(0.5 * tol, 0.02, 0.1);
  // Every cell whose centre is within tol of an obstacle (inside counts) is explained.
  auto mark_box = [&](const Vector2d& lo, const Vector2d& hi, auto&& near) {
    const std::int64_t x0 = static_cast<std::int64_t>(std::floor((lo.x() - tol) / cell_));
    const std::int64_t x1 = static_cast<std::int64_t>(std::floor((hi.x() + tol) / cell_));
    const std::int64_t y0 = static_cast<std::int64_t>(std::floor((lo.y() - tol) / cell_));
    const std::int64_t y1 = static_cast<std::int64_t>(std::floor((hi.y() + tol) / cell_));
    for (std::int64_t cx = x0; cx <= x1; ++cx)
      for (std::int64_t cy = y0; cy <= y1; ++cy) {
        const Vector2d c((static_cast<double>(cx) + 0.5) * cell_, (static_cast<double>(cy) + 0.5) * cell_);
        if (near(c)) explained_cells_.push_back(pack(cx, cy));
      }
  };
  for (const ConvexPolygon& poly : prior.polygons) {
    const Vector2d lo = poly.vertices.colwise().minCoeff().transpose(), hi = poly.vertices.colwise().maxCoeff().transpose();
    mark_box(lo, hi, [&](const Vector2d& c) { return polygon_signed_distance(poly, c) <= tol; });
  }
  for (const Circle& circle : prior.circles) {
    const Vector2d r(circle.radius, circle.radius);
    mark_box(circle.center - r, circle.center + r,
             [&](const Vector2d& c) { return (c - circle.center).norm() <= circle.radius + tol; });
  }
  for (Eigen::Index i = 0; i < prior.points.rows(); ++i) {
    const Vector2d p = prior.points.row(i).transpose();
    mark_box(p, p, [&](const Vector2d& c) { return (c - p).norm() <= tol; });
  }
  std::sort(explained_cells_.begin(), explained_cells_.end());
  explained_cells_.erase(std::unique(explained_cells_.begin(), explained_cells_.end()), explained_cells_.end());
}

std::int64_t MoverTracker::cell_key(const Vector2d& p) const {
  return pack(static_cast<std::int64_t>(std::floor(p.x() / cell_)), static_cast<std::int64_t>(std::floor(p.y() / cell_)));
}

bool MoverTracker::explained(const Vector2d& p) const {
  const double tol = settings_.map_tolerance;
  if ((p.array() <= lower_.array() + tol).any() || (p.array() >= upper_.array() - tol).any()) return true;
  return std::binary_search(explained_cells_.begin(), explained_cells_.end(), cell_key(p));
}

std::vector<MoverCluster> MoverTracker::cluster(const std::vector<ScanPoints>& scans) const {
  std::vector<Vector2d> pts;
  std::vector<Vector2d> dirs;  // unit direction from the sensor to each return
  for (const ScanPoints& s : scans)
    for (Eigen::Index k = 0; k < s.points.rows(); ++k) {
      const Vector2d p = s.points.row(k).transpose();
      if (explained(p)) continue;
      const Vector2d d = p - s.sensor;
      pts.push_back(p);
      dirs.push_back(d.norm() > 0.0 ? Vector2d(d.normalized()) : Vector2d::Zero());
    }
  const double link = settings_.cluster_distance;
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  auto key = [&](const Vector2d& p, int dx, int dy) {
    return pack(static_cast<std::int64_t>(std::floor(p.x() / link)) + dx, static_cast<std::int64_t>(std::floor(p.y() / link)) + dy);
  };
  for (std::size_t i = 0; i < pts.size(); ++i) grid[key(pts[i], 0, 0)].push_back(static_cast<int>(i));
  std::vector<int> parent(pts.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        const auto it = grid.find(key(pts[i], dx, dy));
        if (it == grid.end()) continue;
        for (int j : it->second)
          if (static_cast<std::size_t>(j) > i && (pts[i] - pts[static_cast<std::size_t>(j)]).norm() < link)
            parent[static_cast<std::size_t>(find_root(parent, j))] = find_root(parent, static_cast<int>(i));
      }
  std::unordered_map<int, std::vector<int>> members;
  std::vector<int> roots;  // in order of first return, so the result does not depend on hashing
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const int r = find_root(parent, static_cast<int>(i));
    auto& m = members[r];
    if (m.empty()) roots.push_back(r);
    m.push_back(static_cast<int>(i));
  }
  std::vector<MoverCluster> out;
  for (int r : roots) {
    const std::vector<int>& m = members[r];
    if (static_cast<int>(m.size()) < settings_.min_points) continue;
    Vector2d mean = Vector2d::Zero(), dir = Vector2d::Zero();
    for (int i : m) {
      mean += pts[static_cast<std::size_t>(i)];
      dir += dirs[static_cast<std::size_t>(i)];
    }
    mean /= static_cast<double>(m.size());
    double extent = 0.0;
    for (std::size_t a = 0; a < m.size(); ++a)
      for (std::size_t b = a + 1; b < m.size(); ++b)
        extent = std::max(extent, (pts[static_cast<std::size_t>(m[a])] - pts[static_cast<std::size_t>(m[b])]).norm());
    if (extent > settings_.max_extent) continue;
    MoverCluster c;
    c.radius = std::max(kMinRadius, 0.5 * extent);
    // Seen from one side the mean direction is a unit vector; from opposite sides it shrinks,
    // and so does the push (both faces seen: the mean is near the centre already).
    c.centre = mean + kFaceDepth * c.radius * dir / static_cast<double>(m.size());
    c.points = static_cast<int>(m.size());
    out.push_back(c);
  }
  return out;
}

void MoverTracker::predict_all(double time) {
  const double q = settings_.acceleration_std * settings_.acceleration_std;
  for (MoverTrack& t : tracks_) {
    const double dt = time - t.time;
    if (dt <= 0.0) continue;
    Matrix4d F = Matrix4d::Identity();
    F(0, 2) = F(1, 3) = dt;
    Matrix4d Q = Matrix4d::Zero();
    const double a = q * std::pow(dt, 4) / 4.0, b = q * std::pow(dt, 3) / 2.0, c = q * dt * dt;
    Q(0, 0) = Q(1, 1) = a;
    Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = b;
    Q(2, 2) = Q(3, 3) = c;
    t.state = F * t.state;
    t.covariance = F * t.covariance * F.transpose() + Q;
    t.time = time;
  }
}

// Gated nearest neighbour: the closest (Mahalanobis) pairs first, each track and cluster once.
std::vector<int> MoverTracker::associate(const std::vector<MoverCluster>& clusters) const {
  const double r2 = settings_.measurement_std * settings_.measurement_std;
  std::vector<std::tuple<double, int, int>> pairs;  // d², track, cluster
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    const Eigen::Matrix2d S = tracks_[t].covariance.topLeftCorner<2, 2>() + r2 * Eigen::Matrix2d::Identity();
    const Eigen::Matrix2d Si = inverse2(S);
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      const Vector2d y = clusters[c].centre - tracks_[t].position();
      const double d2 = y.dot(Si * y);
      if (d2 <= settings_.gate * settings_.gate) pairs.emplace_back(d2, static_cast<int>(t), static_cast<int>(c));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> of_track(tracks_.size(), -1);
  std::vector<bool> used(clusters.size(), false);
  for (const auto& [d2, t, c] : pairs) {
    if (of_track[static_cast<std::size_t>(t)] >= 0 || used[static_cast<std::size_t>(c)]) continue;
    of_track[static_cast<std::size_t>(t)] = c;
    used[static_cast<std::size_t>(c)] = true;
  }
  return of_track;
}

void MoverTracker::correct(MoverTrack& t, const MoverCluster& c) const {
  const double r2 = settings_.measurement_std * settings_.measurement_std;
  const Eigen::Matrix2d S = t.covariance.topLeftCorner<2, 2>() + r2 * Eigen::Matrix2d::Identity();
  const Eigen::Matrix<double, 4, 2> K = t.covariance.leftCols<2>() * inverse2(S);
  t.state += K * (c.centre - t.position());
  Eigen::Matrix<double, 4, 4> IKH = Matrix4d::Identity();
  IKH.leftCols<2>() -= K;
  t.covariance = IKH * t.covariance;
  t.covariance = 0.5 * (t.covariance + t.covariance.transpose());
  t.radius = std::max(c.radius, 0.8 * t.radius + 0.2 * c.radius);
}

std::vector<int> MoverTracker::update(double time, const std::vector<ScanPoints>& scans) {
  predict_all(time);
  last_time_ = time;
  const std::vector<MoverCluster> clusters = cluster(scans);
  const std::vector<int> of_track = associate(clusters);
  std::vector<bool> used(clusters.size(), false);
  std::vector<int> new_movers;
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    MoverTrack& tr = tracks_[t];
    if (of_track[t] < 0) {
      // Inside a cluster it was not given (merged with a body passing close): it coasts.
      const bool merged = std::any_of(clusters.begin(), clusters.end(), [&](const MoverCluster& c) {
        return (tr.position() - c.centre).norm() < c.radius + tr.radius;
      });
      if (!merged) ++tr.misses;
      continue;
    }
    used[static_cast<std::size_t>(of_track[t])] = true;
    correct(tr, clusters[static_cast<std::size_t>(of_track[t])]);
    ++tr.hits;
    tr.misses = 0;
    if (tr.hits >= settings_.confirm_hits) tr.confirmed = true;
    if (tr.confirmed && !tr.moving && (tr.position() - tr.born).norm() >= settings_.min_travel) {
      tr.moving = true;
      ++movers_seen_;
      new_movers.push_back(tr.id);
    }
  }
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const MoverTrack& tr) { return tr.misses >= settings_.drop_misses; }),
                tracks_.end());
  const double v2 = settings_.initial_speed_std * settings_.initial_speed_std;
  const double r2 = settings_.measurement_std * settings_.measurement_std;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    if (used[c]) continue;
    // A cluster over a track outside its gate is that track merged with another body (two
    // people passing close): no new track, the tracks coast through it.
    const bool over_track = std::any_of(tracks_.begin(), tracks_.end(), [&](const MoverTrack& tr) {
      return (tr.position() - clusters[c].centre).norm() < clusters[c].radius + tr.radius;
    });
    if (over_track) continue;
    MoverTrack tr;
    tr.id = next_id_++;
    tr.state << clusters[c].centre, 0.0, 0.0;
    tr.covariance = Vector4d(r2, r2, v2, v2).asDiagonal();
    tr.time = time;
    tr.radius = clusters[c].radius;
    tr.born = clusters[c].centre;
    tr.hits = 1;
    tr.confirmed = settings_.confirm_hits <= 1;
    tracks_.push_back(tr);
  }
  return new_movers;
}

}  // namespace hyperspring::detail
