// Collision certificate: exact signed clearances of the rectangle against
// points, convex polygons and circles, and the path check that sub-samples the
// motion between poses. Every kernel works in the rectangle's local frame, where
// it is the box [−L/2, L/2]×[−H/2, H/2]. Culling uses one fact: an obstacle inside
// a disc of radius r about m has clearance ≥ |m − c| − R − r from the rectangle
// centred at c with half-diagonal R (inside or out), so it cannot beat the
// current best once that bound exceeds it.
#include "hyperspring/geometry/collision_certificate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/validation.hpp"
#include "hyperspring/cancellation.hpp"
#include "geometry/point_grid.hpp"

namespace hyperspring {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The rectangle at one pose: centre, rotation and half-sizes.
struct Frame {
  double cx, cy, c, s, hx, hy;
  Frame(const Pose2& pose, double half_x, double half_y)
      : cx(pose.x()), cy(pose.y()), c(std::cos(pose.z())), s(std::sin(pose.z())), hx(half_x), hy(half_y) {}
  // World → local: Rᵀ(p − c). θ = 0 gives c = 1, s = 0, so no rounding beyond p − c.
  void to_local(double px, double py, double* lx, double* ly) const {
    const double dx = px - cx, dy = py - cy;
    *lx = c * dx + s * dy;
    *ly = c * dy - s * dx;
  }
  Vector2d to_world(double lx, double ly) const { return Vector2d(cx + (c * lx - s * ly), cy + (s * lx + c * ly)); }
};

/// Signed clearance of a local point from the box: distance outside, −(distance to
/// the nearest edge) inside. Face regions return the exact coordinate difference.
inline double box_point(double hx, double hy, double lx, double ly) {
  const double ex = std::abs(lx) - hx, ey = std::abs(ly) - hy;
  if (ex > 0.0 && ey > 0.0) return std::hypot(ex, ey);
  return std::max(ex, ey);
}

double box_circle(const Frame& f, const Circle& circle, Vector2d* witness) {
  double lx, ly;
  f.to_local(circle.center.x(), circle.center.y(), &lx, &ly);
  const double r = circle.radius;
  const double ex = std::abs(lx) - f.hx, ey = std::abs(ly) - f.hy;
  const double d = box_point(f.hx, f.hy, lx, ly);
  double wx, wy;
  if (d > 0.0) {
    // Nearest point of the circle: from its centre towards the box's nearest point.
    const double nx = std::clamp(lx, -f.hx, f.hx), ny = std::clamp(ly, -f.hy, f.hy);
    wx = lx + r * (nx - lx) / d;
    wy = ly + r * (ny - ly) / d;
  } else if (ex >= ey) {  // deepest point: opposite the nearest edge's outward normal
    wx = lx - r * (lx >= 0.0 ? 1.0 : -1.0);
    wy = ly;
  } else {
    wx = lx;
    wy = ly - r * (ly >= 0.0 ? 1.0 : -1.0);
  }
  if (witness) *witness = f.to_world(wx, wy);
  return d - r;
}

/// Rectangle–convex polygon clearance. Separation along an outward edge normal n of
/// one shape = min over the other's vertices of n·(w − v_edge); the largest over the
/// edges of both is −(penetration depth) when ≤ 0 (the Minkowski difference's facets
/// are exactly these normals). When > 0 the shapes are apart and the exact distance is
/// the smallest vertex–boundary distance in either direction. `q` is scratch (2K).
double box_polygon(const Frame& f, const RowMatrixX2d& vertices, std::vector<double>& q, Vector2d* witness) {
  const Eigen::Index K = vertices.rows();
  q.resize(static_cast<std::size_t>(2 * K));
  Eigen::Index i_minx = 0, i_maxx = 0, i_miny = 0, i_maxy = 0;
  for (Eigen::Index k = 0; k < K; ++k) {
    f.to_local(vertices(k, 0), vertices(k, 1), &q[2 * k], &q[2 * k + 1]);
    if (q[2 * k] < q[2 * i_minx]) i_minx = k;
    if (q[2 * k] > q[2 * i_maxx]) i_maxx = k;
    if (q[2 * k + 1] < q[2 * i_miny + 1]) i_miny = k;
    if (q[2 * k + 1] > q[2 * i_maxy + 1]) i_maxy = k;
  }
  const double hx = f.hx, hy = f.hy;
  // Box faces (+x, −x, +y, −y): the polygon's vertex deepest along the inward direction.
  double sep = q[2 * i_minx] - hx;
  Eigen::Index deep_vertex = i_minx, deep_edge = -1;
  double nx_best = 0.0, ny_best = 0.0;
  auto face = [&](double value, Eigen::Index idx) {
    if (value > sep) sep = value, deep_vertex = idx;
  };
  face(-q[2 * i_maxx] - hx, i_maxx);
  face(q[2 * i_miny + 1] - hy, i_miny);
  face(-q[2 * i_maxy + 1] - hy, i_maxy);
  // Polygon edges: outward normal of a CCW edge e is (e_y, −e_x)/|e|; the box's
  // deepest corner along −n sits at −(|n_x| hx + |n_y| hy).
  for (Eigen::Index k = 0; k < K; ++k) {
    const Eigen::Index j = (k + 1) % K;
    const double ex = q[2 * j] - q[2 * k], ey = q[2 * j + 1] - q[2 * k + 1];
    const double len = std::hypot(ex, ey);
    const double nx = ey / len, ny = -ex / len;
    const double value = -(std::abs(nx) * hx + std::abs(ny) * hy) - (nx * q[2 * k] + ny * q[2 * k + 1]);
    if (value > sep) sep = value, deep_edge = k, nx_best = nx, ny_best = ny;
  }
  if (sep <= 0.0) {
    if (witness) {
      if (deep_edge < 0) {
        *witness = f.to_world(q[2 * deep_vertex], q[2 * deep_vertex + 1]);
      } else {  // the deepest box corner, projected onto the penetrated polygon edge
        const double wx = -std::copysign(hx, nx_best), wy = -std::copysign(hy, ny_best);
        *witness = f.to_world(wx - sep * nx_best, wy - sep * ny_best);
      }
    }
    return sep;
  }
  // Apart: polygon vertices against the box, then box corners against polygon edges.
  double best = kInf, wx = 0.0, wy = 0.0;
  for (Eigen::Index k = 0; k < K; ++k) {
    const double d = box_point(hx, hy, q[2 * k], q[2 * k + 1]);
    if (d < best) best = d, wx = q[2 * k], wy = q[2 * k + 1];
  }
  const double corners[4][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  for (Eigen::Index k = 0; k < K; ++k) {
    const Eigen::Index j = (k + 1) % K;
    const double ax = q[2 * k], ay = q[2 * k + 1];
    const double ex = q[2 * j] - ax, ey = q[2 * j + 1] - ay;
    const double ee = ex * ex + ey * ey;
    for (const auto& w : corners) {
      const double t = std::clamp(((w[0] - ax) * ex + (w[1] - ay) * ey) / ee, 0.0, 1.0);
      const double px = ax + t * ex, py = ay + t * ey;
      const double d = std::hypot(w[0] - px, w[1] - py);
      if (d < best) best = d, wx = px, wy = py;
    }
  }
  if (witness) *witness = f.to_world(wx, wy);
  return std::max(best, sep);  // the true distance is ≥ the separation; guards rounding
}

void check_box(double length, double width) {
  require_positive("length", length);
  require_positive("width", width);
}

/// Keeps the running minimum over all checked poses, ties resolved towards the
/// earlier place on the path so the answer does not depend on the checking order.
class Evaluator {
 public:
  Evaluator(const Obstacles& obstacles, double hx, double hy)
      : obstacles_(obstacles), hx_(hx), hy_(hy), R_(std::hypot(hx, hy)) {
    if (obstacles.points.rows() > 0) grid_ = PointGrid(obstacles.points, R_);
    for (const ConvexPolygon& p : obstacles.polygons) {
      const Vector2d m = p.vertices.colwise().mean().transpose();
      const double r = (p.vertices.rowwise() - m.transpose()).rowwise().norm().maxCoeff();
      bounds_.push_back({m, r});
    }
  }

  /// Prepares the point candidates for poses whose centres lie on the segment a–b:
  /// the points within best + R of it, in input order (so that of two points with
  /// the same clearance at one pose the earlier row is the witness, whatever the grid).
  void gather(const Pose2& a, const Pose2& b) {
    candidates_.clear();
    grid_.for_each_near_segment(a.head<2>(), b.head<2>(), best_ + R_, [&](const Vector2d& p, int index) {
      candidates_.push_back({index, p.x(), p.y()});
    });
    std::sort(candidates_.begin(), candidates_.end(),
              [](const Candidate& p, const Candidate& q) { return p.index < q.index; });
  }

  void evaluate(const Pose2& pose, Eigen::Index segment, double fraction) {
    const Frame f(pose, hx_, hy_);
    double rho = best_ + R_;
    for (const Candidate& k : candidates_) {
      const double px = k.x, py = k.y;
      const double dx = px - f.cx, dy = py - f.cy;
      // rho < 0: every point has clearance ≥ −R > best, nothing here can win.
      if (rho < 0.0 || dx * dx + dy * dy > rho * rho) continue;
      const double clearance = box_point(hx_, hy_, f.c * dx + f.s * dy, f.c * dy - f.s * dx);
      if (better(clearance, segment, fraction)) {
        record(clearance, segment, fraction, pose, Vector2d(px, py));
        rho = best_ + R_;
      }
    }
    Vector2d witness;
    for (std::size_t i = 0; i < obstacles_.polygons.size(); ++i) {
      const double lower = std::hypot(bounds_[i].center.x() - f.cx, bounds_[i].center.y() - f.cy) - R_ -
                           bounds_[i].radius;
      if (lower > best_) continue;
      const double clearance = box_polygon(f, obstacles_.polygons[i].vertices, scratch_, &witness);
      if (better(clearance, segment, fraction)) record(clearance, segment, fraction, pose, witness);
    }
    for (const Circle& c : obstacles_.circles) {
      const double lower = std::hypot(c.center.x() - f.cx, c.center.y() - f.cy) - R_ - c.radius;
      if (lower > best_) continue;
      const double clearance = box_circle(f, c, &witness);
      if (better(clearance, segment, fraction)) record(clearance, segment, fraction, pose, witness);
    }
  }

  /// min(cap, clearance at `pose`) over every obstacle (cap ≥ 0): exact below cap.
  double clearance_at(const Pose2& pose, double cap) {
    const Frame f(pose, hx_, hy_);
    double c = cap;
    grid_.for_each_near_segment(pose.head<2>(), pose.head<2>(), cap + R_, [&](const Vector2d& p, int) {
      double lx, ly;
      f.to_local(p.x(), p.y(), &lx, &ly);
      c = std::min(c, box_point(hx_, hy_, lx, ly));
    });
    for (std::size_t i = 0; i < obstacles_.polygons.size(); ++i)
      if (std::hypot(bounds_[i].center.x() - f.cx, bounds_[i].center.y() - f.cy) - R_ - bounds_[i].radius < c)
        c = std::min(c, box_polygon(f, obstacles_.polygons[i].vertices, scratch_, nullptr));
    for (const Circle& k : obstacles_.circles)
      if (std::hypot(k.center.x() - f.cx, k.center.y() - f.cy) - R_ - k.radius < c)
        c = std::min(c, box_circle(f, k, nullptr));
    return c;
  }

  double best() const { return best_; }
  void fill(CertificateResult* r) const {
    r->min_clearance = best_;
    r->segment = segment_;
    r->fraction = fraction_;
    r->worst_pose = pose_;
    r->witness_point = witness_;
  }

 private:
  bool better(double clearance, Eigen::Index segment, double fraction) const {
    if (clearance != best_) return clearance < best_;
    return segment < segment_ || (segment == segment_ && fraction < fraction_);
  }
  void record(double clearance, Eigen::Index segment, double fraction, const Pose2& pose, const Vector2d& witness) {
    best_ = clearance;
    segment_ = segment;
    fraction_ = fraction;
    pose_ = pose;
    witness_ = witness;
  }

  struct Bound {
    Vector2d center;
    double radius;
  };
  struct Candidate {
    int index;
    double x, y;
  };
  const Obstacles& obstacles_;
  double hx_, hy_, R_;
  PointGrid grid_;
  std::vector<Bound> bounds_;
  std::vector<Candidate> candidates_;
  std::vector<double> scratch_;
  double best_ = kInf;
  Eigen::Index segment_ = std::numeric_limits<Eigen::Index>::max();
  double fraction_ = 0.0;
  Pose2 pose_ = Pose2::Zero();
  Vector2d witness_ = Vector2d(kNaN, kNaN);
};

}  // namespace

double rectangle_point_clearance(const Pose2& pose, double length, double width, const Vector2d& point) {
  require_finite_pose("pose", pose);
  check_box(length, width);
  if (!point.allFinite())
    throw_invalid("point must be finite, got (" + format_value(point.x()) + ", " + format_value(point.y()) + ")");
  const Frame f(pose, 0.5 * length, 0.5 * width);
  double lx, ly;
  f.to_local(point.x(), point.y(), &lx, &ly);
  return box_point(f.hx, f.hy, lx, ly);
}

double rectangle_polygon_clearance(const Pose2& pose, double length, double width, const ConvexPolygon& polygon) {
  require_finite_pose("pose", pose);
  check_box(length, width);
  validate_polygon(polygon, "polygon");
  std::vector<double> scratch;
  return box_polygon(Frame(pose, 0.5 * length, 0.5 * width), polygon.vertices, scratch, nullptr);
}

double rectangle_circle_clearance(const Pose2& pose, double length, double width, const Circle& circle) {
  require_finite_pose("pose", pose);
  check_box(length, width);
  if (!circle.center.allFinite())
    throw_invalid("circle.center must be finite, got (" + format_value(circle.center.x()) + ", " +
                  format_value(circle.center.y()) + ")");
  if (!std::isfinite(circle.radius) || !(circle.radius > 0.0))
    throw_invalid("circle.radius must be finite and > 0, got " + format_value(circle.radius));
  return box_circle(Frame(pose, 0.5 * length, 0.5 * width), circle, nullptr);
}

namespace {

/// The proof pass, run only when the sampled clearance is positive but the sampling
/// bound is not: every motion interval [a, b] on which no rectangle point moves more
/// than `len` has clearance ≥ (c(a) + c(b) − len)/2 (clearance is 1-Lipschitz in the
/// largest point displacement). Intervals where that bound is not positive are halved
/// until it is (proven), a checked pose penetrates (a real collision, recorded), or the
/// check budget runs out (unproven).
class Prover {
 public:
  Prover(Evaluator& ev, double cap, std::int64_t budget) : ev_(ev), cap_(cap), budget_(budget) {}

  /// Proves the motion a → b (segment `seg`, fractions ta → tb) with clearances ca, cb.
  bool prove(const Pose2& a, const Pose2& b, double ca, double cb, double len, Eigen::Index seg, double ta,
             double tb, int depth = 0) {
    const double bound = 0.5 * (ca + cb - len);
    if (bound > 0.0) {
      lower_ = std::min(lower_, bound);
      return true;
    }
    if (ca <= 0.0 || cb <= 0.0 || depth > 60 || budget_ <= 0) return false;
    poll_cancellation();
    --budget_;
    ++checks_;
    const Pose2 m = 0.5 * (a + b);
    const double tm = 0.5 * (ta + tb);
    ev_.gather(m, m);
    ev_.evaluate(m, seg, tm);
    const double cm = ev_.clearance_at(m, cap_);
    const bool left = prove(a, m, ca, cm, 0.5 * len, seg, ta, tm, depth + 1);
    return prove(m, b, cm, cb, 0.5 * len, seg, tm, tb, depth + 1) && left;
  }

  double lower() const { return lower_; }
  std::int64_t checks() const { return checks_; }

 private:
  Evaluator& ev_;
  double cap_;
  std::int64_t budget_;
  std::int64_t checks_ = 0;
  double lower_ = kInf;
};

/// Runs the proof pass over every motion (m(i) checks each); returns whether it proved them all.
template <class Steps, class Motion>
bool prove_motions(const PosesRef& poses, Evaluator& ev, double cap, std::int64_t budget, const Steps& steps,
                   const Motion& motion, CertificateResult* result) {
  Prover prover(ev, cap, budget);
  bool proven = true;
  const Eigen::Index n = poses.rows();
  for (Eigen::Index i = 0; i + 1 < n && proven; ++i) {
    const Eigen::Index m = static_cast<Eigen::Index>(steps(i));
    const Pose2 a = poses.row(i).transpose(), delta = poses.row(i + 1).transpose() - a;
    const double len = motion(i) / static_cast<double>(m);
    Pose2 prev = a;
    double cprev = ev.clearance_at(a, cap);
    for (Eigen::Index k = 1; k <= m && proven; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(m);
      const Pose2 cur = k == m ? Pose2(poses.row(i + 1).transpose()) : Pose2(a + t * delta);
      const double ccur = ev.clearance_at(cur, cap);
      proven = prover.prove(prev, cur, cprev, ccur, len, i, static_cast<double>(k - 1) / static_cast<double>(m), t);
      prev = cur;
      cprev = ccur;
    }
  }
  result->checks += prover.checks();
  if (proven) result->clearance_lower_bound = std::max(result->clearance_lower_bound, prover.lower());
  return proven;
}

void check_certificate_inputs(const PosesRef& poses, double length, double width, const Obstacles& obstacles,
                              const CertificateSettings& settings) {
  const Eigen::Index n = poses.rows();
  if (n < 1) throw_invalid("poses must be N×3 with N ≥ 1, got 0×3");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!poses.row(i).allFinite())
      throw_invalid("poses must be finite, got (" + format_value(poses(i, 0)) + ", " + format_value(poses(i, 1)) +
                    ", " + format_value(poses(i, 2)) + ") at row " + std::to_string(i));
  check_box(length, width);
  require_positive("settings.corner_tolerance", settings.corner_tolerance);
  if (settings.max_checks < 1)
    throw_invalid("settings.max_checks must be >= 1, got " + std::to_string(settings.max_checks));
  validate_obstacles(obstacles);
}

}  // namespace

CertificateResult certify_path(const PosesRef& poses, double length, double width, const Obstacles& obstacles,
                               const CertificateSettings& settings) {
  check_certificate_inputs(poses, length, width, obstacles, settings);
  const Eigen::Index n = poses.rows();

  const double hx = 0.5 * length, hy = 0.5 * width, R = std::hypot(hx, hy);
  const double tol = settings.corner_tolerance;
  // Checks per motion: no point of the rectangle moves more than |Δc| + R|Δθ| over it.
  auto motion = [&](Eigen::Index i) {
    return std::hypot(poses(i + 1, 0) - poses(i, 0), poses(i + 1, 1) - poses(i, 1)) +
           R * std::abs(poses(i + 1, 2) - poses(i, 2));
  };
  auto steps = [&](Eigen::Index i) { return std::max(1.0, std::ceil(motion(i) / tol)); };
  double total = static_cast<double>(n), largest_step = 0.0;
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    const double m = steps(i);
    total += m - 1.0;
    largest_step = std::max(largest_step, motion(i) / m);
  }
  if (!(total <= static_cast<double>(settings.max_checks)))
    throw_invalid("poses need " + format_value(total) + " checks at settings.corner_tolerance = " + format_value(tol) +
                  " m, more than settings.max_checks = " + std::to_string(settings.max_checks) +
                  " (poses too far apart, or raise the tolerance)");

  CertificateResult result;
  result.worst_pose = poses.row(0).transpose();
  const bool empty = obstacles.points.rows() == 0 && obstacles.polygons.empty() && obstacles.circles.empty();
  if (empty) {
    result.min_clearance = result.clearance_lower_bound = kInf;
    result.collision_free = result.sampled_collision_free = true;
    result.witness_point = Vector2d(kNaN, kNaN);
    return result;
  }

  Evaluator ev(obstacles, hx, hy);
  // The given poses first: they set a good bound early, so the motions cull hard.
  for (Eigen::Index i = 0; i < n; ++i) {
    if ((i & 255) == 0) poll_cancellation();
    const Pose2 p = poses.row(i).transpose();
    ev.gather(p, p);
    if (i + 1 < n || n == 1) ev.evaluate(p, i, 0.0);
    else ev.evaluate(p, n - 2, 1.0);
  }
  Eigen::Index checks = n;
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    poll_cancellation();
    const Eigen::Index m = static_cast<Eigen::Index>(steps(i));
    if (m < 2) continue;
    const Pose2 a = poses.row(i).transpose(), b = poses.row(i + 1).transpose();
    ev.gather(a, b);
    const Pose2 delta = b - a;
    for (Eigen::Index k = 1; k < m; ++k) {
      if ((k & 255) == 0) poll_cancellation();
      const double t = static_cast<double>(k) / static_cast<double>(m);
      ev.evaluate(a + t * delta, i, t);
    }
    checks += m - 1;
  }
  ev.fill(&result);
  result.checks = checks;
  result.clearance_lower_bound = result.min_clearance - 0.5 * largest_step;
  result.sampled_collision_free = result.min_clearance > 0.0;  // the regular sampling's verdict
  // Inconclusive (apart at every sample, bound not positive): prove by subdivision.
  if (result.min_clearance > 0.0 && !(result.clearance_lower_bound > 0.0) && n > 1) {
    const std::int64_t budget = std::max<std::int64_t>(0, settings.max_checks - static_cast<std::int64_t>(checks));
    prove_motions(poses, ev, std::max(R, tol), budget, steps, motion, &result);
    const Eigen::Index refine_checks = result.checks;
    ev.fill(&result);  // a penetration found by the proof pass is the new worst pose
    result.checks = refine_checks;
  }
  result.collision_free = result.clearance_lower_bound > 0.0;
  return result;
}

}  // namespace hyperspring
