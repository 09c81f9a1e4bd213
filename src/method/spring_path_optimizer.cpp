// The virtual-spring optimiser (Eqs. 6–9) with the hyperelliptic push (Eqs. 1–5)
// or the compression-spring baseline. One update of interior point i:
//   1. Newton step on robot 1's springs (Eq. 7) with the safeguarded Hessian,
//      then a 1-D Newton step on robot 2's springs for θ_i (Eq. 9) at the new P_i;
//      the pair is backtracked until the local spring energy does not rise;
//   2. the push at the object pose of (P_i, θ_i), split by the lever rule:
//      robot 1's share moves P_i, robot 2's share turns θ_i along Q's circle.
#include "hyperspring/method/spring_path_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "geometry/point_grid.hpp"
#include "common/validation.hpp"

namespace hyperspring {

void validate(const OptimizerSettings& s) {
  require_positive("k", s.k);
  if (s.iterations < 1) throw_invalid("iterations must be >= 1, got " + std::to_string(s.iterations));
  require_positive("levenberg", s.levenberg);
  require_positive("max_step", s.max_step);
  require_positive("max_dtheta", s.max_dtheta);
  require_non_negative("tolerance", s.tolerance);
  require_positive("baseline_radius", s.baseline_radius);
  require_non_negative("baseline_k", s.baseline_k);
}

SpringPathOptimizer::SpringPathOptimizer(const HyperellipticPotential& potential, const OptimizerSettings& settings)
    : potential_(potential), settings_(settings) {
  validate(settings_);
}

namespace {

inline Vector2d heading_vector(double theta) { return Vector2d(std::cos(theta), std::sin(theta)); }

// Below this length a spring has no direction: it contributes no gradient and
// an isotropic stiffness k (method.md: coincident points must not divide by zero).
constexpr double kTinyLength = 1e-12;

/// ½k(|X − R| − l0)².
inline double spring_energy(double k, const Vector2d& X, const Vector2d& R, double l0) {
  const double e = (X - R).norm() - l0;
  return 0.5 * k * e * e;
}

/// Adds one spring's gradient k(l − l0)u and safeguarded Hessian
/// k[uuᵀ + max(0, 1 − l0/l)(I − uuᵀ)] at X (neighbour R, rest length l0).
inline void add_spring(double k, const Vector2d& X, const Vector2d& R, double l0, Vector2d* g, Matrix2d* H) {
  const Vector2d diff = X - R;
  const double l = diff.norm();
  if (l < kTinyLength) {
    *H += k * Matrix2d::Identity();
    return;
  }
  const double inv_l = 1.0 / l;
  const Vector2d u = diff * inv_l;
  *g += k * (l - l0) * u;
  const Matrix2d uu = u * u.transpose();
  const double transverse = std::max(0.0, 1.0 - l0 * inv_l);
  *H += k * (uu + transverse * (Matrix2d::Identity() - uu));
}

/// U'(θ) and U''(θ) of one spring between Q(θ) = P + C e(θ) and R; e = e(θ) = (cos θ, sin θ).
inline void add_angular_spring(double k, double C, const Vector2d& P, const Vector2d& e, const Vector2d& R, double l0,
                               double* d1, double* d2) {
  const Vector2d dQ(-C * e.y(), C * e.x());  // dQ/dθ = C t
  const Vector2d Q = P + C * e;
  const Vector2d diff = Q - R;
  const double l = diff.norm();
  if (l < kTinyLength) {
    *d2 += k * C * C;
    return;
  }
  const double inv_l = 1.0 / l;
  const Vector2d u = diff * inv_l;
  const double ldot = u.dot(dQ);                                     // dl/dθ
  const double lddot = (C * C - ldot * ldot) * inv_l - C * u.dot(e);  // d²l/dθ², with d²Q/dθ² = −C e
  *d1 += k * (l - l0) * ldot;
  *d2 += k * (ldot * ldot + (l - l0) * lddot);
}

struct Workspace {
  RowMatrixX2d P;
  VectorXd theta;
  VectorXd l0p, l0q;
  // Caches, kept equal to the bit to what they replace: E[i] = e(θ_i) and
  // Qc[i] = P_i + C e(θ_i), refreshed whenever point i is written.
  std::vector<Vector2d> E, Qc;
};

}  // namespace

OptimizerResult SpringPathOptimizer::optimize(const PointsRef& P_in, const Eigen::Ref<const VectorXd>& theta_in,
                                              const PointsRef& obstacles, const std::optional<VectorXd>& rest_p,
                                              const std::optional<VectorXd>& rest_q) const {
  const Eigen::Index N = P_in.rows();
  if (N < 2) throw_invalid("P must be N×2 with N >= 2, got " + std::to_string(N) + "×2");
  if (theta_in.size() != N)
    throw_invalid("theta must have one entry per pathway point (" + std::to_string(N) + "), got " +
                  std::to_string(theta_in.size()));
  require_finite_points("P", P_in);
  require_finite_vector("theta", theta_in);
  // Vectorised check first; the row-by-row one names the bad row (same message).
  if (!obstacles.allFinite()) require_finite_points("obstacles", obstacles);
  for (Eigen::Index i = 0; i + 1 < N; ++i)
    if (std::abs(theta_in[i + 1] - theta_in[i]) > kPi)
      throw_invalid("theta must be continuous (|θ[i+1] − θ[i]| ≤ π; use unwrap_angles), got a jump of " +
                    format_value(theta_in[i + 1] - theta_in[i]) + " rad at index " + std::to_string(i));

  const OptimizerSettings& s = settings_;
  const double k = s.k;
  const double C = potential_.robot_distance();
  const double s1 = potential_.s1();
  const double lambda = s.levenberg * k;

  Workspace w;
  w.P = P_in;
  w.theta = theta_in;
  w.E.resize(static_cast<std::size_t>(N));
  w.Qc.resize(static_cast<std::size_t>(N));
  auto refresh = [&](Eigen::Index i) {
    w.E[i] = heading_vector(w.theta[i]);
    w.Qc[i] = Vector2d(w.P.row(i).transpose()) + C * w.E[i];
  };
  for (Eigen::Index i = 0; i < N; ++i) refresh(i);

  // Rest lengths: the preplanned segments (method.md), or the caller's.
  auto check_rest = [&](const std::optional<VectorXd>& r, const char* name) {
    if (!r) return;
    if (r->size() != N - 1)
      throw_invalid(std::string(name) + " must have N − 1 = " + std::to_string(N - 1) + " entries, got " +
                    std::to_string(r->size()));
    for (Eigen::Index j = 0; j < r->size(); ++j)
      if (!std::isfinite((*r)[j]) || (*r)[j] < 0.0)
        throw_invalid(std::string(name) + " must be finite and >= 0, got " + format_value((*r)[j]) + " at index " +
                      std::to_string(j));
  };
  check_rest(rest_p, "rest_lengths_p");
  check_rest(rest_q, "rest_lengths_q");
  w.l0p.resize(N - 1);
  w.l0q.resize(N - 1);
  for (Eigen::Index j = 0; j + 1 < N; ++j) {
    w.l0p[j] = rest_p ? (*rest_p)[j] : (w.P.row(j + 1) - w.P.row(j)).norm();
    w.l0q[j] = rest_q ? (*rest_q)[j] : (w.Qc[j + 1] - w.Qc[j]).norm();
  }

  // Obstacle index: a query box around the object's cut-off rectangle
  // |x| ≤ (1 + d_min)a, |y| ≤ (1 + d_min)b (the region where d ≤ d_min is possible).
  const double reach_x = (1.0 + potential_.d_min()) * potential_.a();
  const double reach_y = (1.0 + potential_.d_min()) * potential_.b();
  const bool hyper = s.model == ObstacleModel::hyperelliptic;
  const bool baseline = s.model == ObstacleModel::compression_spring;
  // Cell size: half of the query's short half-size. The query's rectangle is
  // reach_x × reach_y (hyperelliptic) or a 2r0 square (baseline); smaller cells
  // visit fewer points outside it at a small cost per cell. The result does not
  // depend on it: pushes are summed in input order (below).
  const double cell = std::max(0.5 * (hyper ? reach_y : s.baseline_radius), 1e-3);
  // Built for every model: the result's diagnostics (repulsion, min_distance) need it.
  // Only points that some update could ever see are kept. A point P_i moves at most
  // 2·max_step per update (spring step + push, each bounded) and is updated at most
  // `iterations` times; the object's centre lies |s1| from P_i and the hyperelliptic
  // query reaches hypot(reach_x, reach_y) from it, the baseline C + r0 from P_i.
  // Dropping the others changes nothing.
  const double travel = 2.0 * s.max_step * s.iterations;
  const double reach = std::max(std::abs(s1) + std::hypot(reach_x, reach_y), baseline ? C + s.baseline_radius : 0.0);
  const double inflate = (travel + reach) * (1.0 + 1e-9) + 1e-9;
  const Vector2d window_lo = P_in.colwise().minCoeff().transpose().array() - inflate;
  const Vector2d window_hi = P_in.colwise().maxCoeff().transpose().array() + inflate;
  const PointGrid grid = obstacles.rows() > 0 ? PointGrid(obstacles, cell, window_lo, window_hi) : PointGrid();
  const Eigen::Index M = obstacles.rows();
  // A point outside the (slightly padded) cut-off rectangle is one push_local rejects
  // by its bound max(|x|/a, |y|/b) > 1 + d_min: skip it here with two comparisons.
  const double cull_x = reach_x * (1.0 + 1e-9), cull_y = reach_y * (1.0 + 1e-9);

  RepulsionAccumulator acc(potential_);
  // The points a query finds, sorted by input row before they are summed: the sum's
  // order (and so every bit of the result) is the input order, as in net_repulsion,
  // whatever the grid's cells and whatever points outside the window were dropped.
  // Reserved once: a query never finds more than the grid holds, so no allocation.
  struct Hit {
    int index;
    double x, y;
  };
  // A query never finds more points than the grid holds: sized once, no allocation after.
  struct HitBuffer {
    std::vector<Hit> storage;
    std::size_t n = 0;
    void clear() { n = 0; }
    void push_back(const Hit& h) { storage[n++] = h; }
    Hit* begin() { return storage.data(); }
    Hit* end() { return storage.data() + n; }
    std::size_t size() const { return n; }
  } hits;
  hits.storage.resize(grid.size());
  auto sort_hits = [&] {
    std::sort(hits.begin(), hits.end(), [](const Hit& p, const Hit& q) { return p.index < q.index; });
  };
  // An obstacle point in the frame of the object centred at c with heading e, and
  // whether it lies in the cut-off rectangle grown by (grow_x, grow_y). Every query
  // below uses these same expressions, so a point gets the same bits on every path.
  auto to_local = [](const Vector2d& o, const Vector2d& c, const Vector2d& e) {
    const Vector2d rel = o - c;
    return Vector2d(e.x() * rel.x() + e.y() * rel.y(), -e.y() * rel.x() + e.x() * rel.y());
  };
  auto inside = [&](const Vector2d& local, double grow_x, double grow_y) {
    return std::abs(local.x()) <= cull_x + grow_x && std::abs(local.y()) <= cull_y + grow_y;
  };
  // Normalised push on the object at (P, e = e(θ)), from a grid query; its support
  // forces are robot 1's and robot 2's shares. With `need_distance` false (the
  // updates) min_distance is left out and most roots are skipped.
  auto hyper_push = [&](const Vector2d& P, const Vector2d& e, bool need_distance) -> NetRepulsion {
    const Vector2d c = P - s1 * e;
    hits.clear();
    grid.for_each_in_rectangle(c, e, reach_x, reach_y, [&](const Vector2d& o, int index) {
      const Vector2d local = to_local(o, c, e);
      if (inside(local, 0.0, 0.0)) hits.push_back({index, local.x(), local.y()});
    });
    sort_hits();
    acc.reset();
    if (need_distance) {
      for (const Hit& h : hits) acc.add_local(Vector2d(h.x, h.y), false);
    } else {
      for (const Hit& h : hits) acc.add_local_push_only(Vector2d(h.x, h.y));
    }
    return acc.finish(e, M);
  };
  // Per-point candidate (Verlet) lists for the updates' pushes. The list of point i
  // holds, in input order, the obstacle points within the cut-off rectangle grown by
  // (margin_x, margin_y) around the pose it was built at. It stays valid while the
  // current cut-off rectangle lies inside that grown one (the test below is exact for
  // rectangles, with a small slack for rounding): no point can then have entered the
  // cut-off rectangle from outside the list. The pushes are accumulated from it in the
  // same order and with the same arithmetic as from a grid query, so the results do
  // not change by a bit; only the traversal is cheaper. Margins of 0.25–3 max_step
  // along and across were tried: a larger one walks more points for fewer rebuilds,
  // and the cost was flat between 0.25 and 1 (docs/performance.md).
  // Storage is reserved at a list's first build (in the first sweep); a later list
  // that would not fit falls back to the grid query, so no update allocates.
  struct Candidate {
    double x, y;
    int index;
  };
  struct PointList {
    std::vector<Candidate> points;  // sized at the first build; the first n are the list
    std::size_t n = 0;
    Vector2d c = Vector2d::Zero(), e = Vector2d(1.0, 0.0);  // the pose it was built at
    bool valid = false;
  };
  const double margin_x = 0.5 * s.max_step, margin_y = 0.5 * s.max_step;
  std::vector<PointList> lists(hyper ? static_cast<std::size_t>(N) : 0);
  // Is the cut-off rectangle at (c, e) inside the list's grown rectangle? In the list's
  // frame the current one is centred at d with axes turned by Δ (cos Δ = e·e0,
  // sin Δ = e0 × e); its extent along x is |d_x| + cull_x|cos Δ| + cull_y|sin Δ|.
  auto covers = [&](const PointList& L, const Vector2d& c, const Vector2d& e) {
    if (!L.valid) return false;
    const Vector2d rel = c - L.c;
    const double dx = L.e.x() * rel.x() + L.e.y() * rel.y(), dy = -L.e.y() * rel.x() + L.e.x() * rel.y();
    const double cosd = std::abs(L.e.x() * e.x() + L.e.y() * e.y()), sind = std::abs(L.e.x() * e.y() - L.e.y() * e.x());
    const double slack = 1e-9 * (1.0 + cull_x + cull_y + std::abs(c.x()) + std::abs(c.y()));
    return std::abs(dx) + cull_x * cosd + cull_y * sind <= cull_x + margin_x - slack &&
           std::abs(dy) + cull_x * sind + cull_y * cosd <= cull_y + margin_y - slack;
  };
  // Calls f(local) for the points of list L inside the cut-off rectangle at (c, e), in list order.
  auto for_each_listed = [&](const PointList& L, const Vector2d& c, const Vector2d& e, auto&& f) {
    for (const Candidate* it = L.points.data(); it != L.points.data() + L.n; ++it) {
      const Vector2d local = to_local(Vector2d(it->x, it->y), c, e);
      if (inside(local, 0.0, 0.0)) f(local);
    }
  };
  // The updates' push at point i, from its candidate list (rebuilt when it no longer covers the pose).
  auto hyper_push_listed = [&](Eigen::Index i, const Vector2d& P, const Vector2d& e) -> NetRepulsion {
    const Vector2d c = P - s1 * e;
    PointList& L = lists[static_cast<std::size_t>(i)];
    if (!covers(L, c, e)) {
      hits.clear();
      grid.for_each_in_rectangle(c, e, reach_x + margin_x, reach_y + margin_y, [&](const Vector2d& o, int index) {
        if (inside(to_local(o, c, e), margin_x, margin_y)) hits.push_back({index, o.x(), o.y()});
      });
      sort_hits();
      if (L.points.empty()) L.points.resize(std::min(grid.size(), 2 * hits.size() + 64));  // first build
      if (hits.size() > L.points.size()) {
        L.valid = false;
        return hyper_push(P, e, false);
      }
      L.n = hits.size();
      Candidate* out = L.points.data();
      for (const Hit& h : hits) *out++ = {h.x, h.y, h.index};
      L.c = c;
      L.e = e;
      L.valid = true;
    }
    acc.reset();
    // The kernel takes the points two at a time, in list order.
    Vector2d pending;
    bool have_pending = false;
    for_each_listed(L, c, e, [&](const Vector2d& local) {
      if (have_pending) acc.add_pair_push_only(pending, local);
      else pending = local;
      have_pending = !have_pending;
    });
    if (have_pending) acc.add_local_push_only(pending);
    return acc.finish(e, M);
  };
  // The result's diagnostics at point i (push, min_distance): from i's candidate list
  // while it still holds every point of the cut-off rectangle (the same points in
  // the same order as the grid query, so the same bits), else from the grid.
  auto diagnostic_push = [&](Eigen::Index i, const Vector2d& P, const Vector2d& e) -> NetRepulsion {
    const Vector2d c = P - s1 * e;
    const std::size_t li = static_cast<std::size_t>(i);
    if (li >= lists.size() || !covers(lists[li], c, e)) return hyper_push(P, e, true);
    acc.reset();
    for_each_listed(lists[li], c, e, [&](const Vector2d& local) { acc.add_local(local, false); });
    return acc.finish(e, M);
  };
  // Baseline: compression springs k_c(r0 − r) on each robot point, normalised alike.
  auto spring_push = [&](const Vector2d& X) -> Vector2d {
    const double r0 = s.baseline_radius;
    Vector2d sum = Vector2d::Zero();
    int active = 0;
    hits.clear();
    grid.for_each_in_box(X.array() - r0, X.array() + r0, [&](const Vector2d& o, int index) {
      const Vector2d diff = X - o;
      if (diff.norm() > r0) return;
      hits.push_back({index, diff.x(), diff.y()});
    });
    sort_hits();
    for (const Hit& h : hits) {
      const Vector2d diff(h.x, h.y);
      const double r = diff.norm();
      ++active;
      // A point exactly at X has no direction: push along +y by convention.
      sum += s.baseline_k * (r0 - r) * (r > kTinyLength ? Vector2d(diff / r) : Vector2d(0.0, 1.0));
    }
    double denom = 1.0;
    switch (potential_.normalization()) {
      case Normalization::active: denom = active > 0 ? active : 1.0; break;
      case Normalization::all_points: denom = M > 0 ? double(M) : 1.0; break;
      case Normalization::sum: break;
    }
    return sum / denom;
  };

  auto local_energy_q = [&](Eigen::Index i, const Vector2d& P, const Vector2d& Q) {
    return spring_energy(k, P, w.P.row(i - 1).transpose(), w.l0p[i - 1]) +
           spring_energy(k, P, w.P.row(i + 1).transpose(), w.l0p[i]) +
           spring_energy(k, Q, w.Qc[i - 1], w.l0q[i - 1]) + spring_energy(k, Q, w.Qc[i + 1], w.l0q[i]);
  };
  // Also returns e(θ) in *e, so that the caller need not take sin and cos again.
  auto local_energy = [&](Eigen::Index i, const Vector2d& P, double theta, Vector2d* e) {
    *e = heading_vector(theta);
    return local_energy_q(i, P, P + C * *e);
  };

  OptimizerResult out;
  // One update of interior point i; returns the move max(|ΔP|, C|Δθ|) [m].
  auto update = [&](Eigen::Index i) -> double {
    const Vector2d P0 = w.P.row(i).transpose();
    const double th0 = w.theta[i];
    const Vector2d Pm = w.P.row(i - 1).transpose(), Pp = w.P.row(i + 1).transpose();
    const Vector2d Qm = w.Qc[i - 1], Qp = w.Qc[i + 1];
    const Vector2d e0 = w.E[i];

    // Eq. 7, spring part: ΔP = −H⁻¹∇U with the safeguarded Hessian.
    Vector2d g = Vector2d::Zero();
    Matrix2d H = lambda * Matrix2d::Identity();
    add_spring(k, P0, Pm, w.l0p[i - 1], &g, &H);
    add_spring(k, P0, Pp, w.l0p[i], &g, &H);
    // H is symmetric positive definite with eigenvalues ≥ λ > 0: solve in closed form.
    const double det = H(0, 0) * H(1, 1) - H(0, 1) * H(1, 0);
    Vector2d dP(-(H(1, 1) * g.x() - H(0, 1) * g.y()) / det, -(H(0, 0) * g.y() - H(1, 0) * g.x()) / det);
    if (dP.norm() > s.max_step) dP *= s.max_step / dP.norm();
    // Eq. 9 at the new P: Newton on U_Q(θ), or a bounded gradient step where U'' ≤ 0.
    auto theta_step = [&](const Vector2d& P) {
      double d1 = 0.0, d2 = 0.0;
      add_angular_spring(k, C, P, e0, Qm, w.l0q[i - 1], &d1, &d2);
      add_angular_spring(k, C, P, e0, Qp, w.l0q[i], &d1, &d2);
      const double curvature_floor = lambda * C * C;
      double dth = d2 > curvature_floor ? -d1 / d2 : -d1 / (k * C * C);
      return std::clamp(dth, -s.max_dtheta, s.max_dtheta);
    };
    double dth = theta_step(P0 + dP);
    // Backtrack the spring step until the local spring energy does not rise.
    const double u0 = local_energy_q(i, P0, w.Qc[i]);
    double alpha = 1.0;
    int halvings = 0;
    Vector2d e1;  // e(th1), from the accepted trial
    while (local_energy(i, P0 + alpha * dP, th0 + alpha * dth, &e1) > u0) {
      if (++halvings > 30) {
        alpha = 0.0;
        e1 = heading_vector(th0 + alpha * dth);
        break;
      }
      alpha *= 0.5;
    }
    Vector2d P1 = P0 + alpha * dP;
    double th1 = th0 + alpha * dth;
    const double th_accepted = th1;

    // Obstacle push (Eq. 7's F term; robot 2's share along its circle, method.md).
    if (hyper || baseline) {
      Vector2d f1, f2;
      if (hyper) {
        const NetRepulsion r = hyper_push_listed(i, P1, e1);
        f1 = r.support_forces.row(0).transpose();
        f2 = r.support_forces.row(1).transpose();
      } else {
        f1 = spring_push(P1);
        f2 = spring_push(P1 + C * e1);
      }
      if (f1.norm() > s.max_step) f1 *= s.max_step / f1.norm();
      const Vector2d t(-e1.y(), e1.x());
      const double dth_push = std::clamp(f2.dot(t) / C, -s.max_dtheta, s.max_dtheta);
      P1 += f1;
      th1 += dth_push;
    }
    w.P.row(i) = P1.transpose();
    // refresh(i), reusing e(th1) when the push did not change th1's bits.
    if (th1 != th_accepted) e1 = heading_vector(th1);
    w.theta[i] = th1;
    w.E[i] = e1;
    w.Qc[i] = P1 + C * e1;
    ++out.updates;
    return std::max((P1 - P0).norm(), C * std::abs(th1 - th0));
  };

  double last_sweep_move = 0.0;
  if (N > 2) {
    if (s.order == IterationOrder::sweep_major) {
      for (int sweep = 0; sweep < s.iterations; ++sweep) {
        double move = 0.0;
        for (Eigen::Index i = 1; i + 1 < N; ++i) move = std::max(move, update(i));
        ++out.sweeps;
        last_sweep_move = move;
        if (move <= s.tolerance) break;
      }
    } else {
      // Point-major: the last "sweep" is the final iteration on each point.
      for (Eigen::Index i = 1; i + 1 < N; ++i) {
        double move = 0.0;
        for (int it = 0; it < s.iterations; ++it) {
          move = update(i);
          if (move <= s.tolerance) break;
        }
        last_sweep_move = std::max(last_sweep_move, move);
      }
      out.sweeps = s.iterations;
    }
  }

  // Results.
  out.P = w.P;
  out.theta = w.theta;
  out.Q.resize(N, 2);
  out.object_poses.resize(N, 3);
  out.repulsion = RowMatrixX2d::Zero(N, 2);
  out.min_distance.resize(N);
  out.spring_energy = 0.0;
  out.active_points = 0;
  for (Eigen::Index i = 0; i < N; ++i) {
    const Vector2d& e = w.E[i];
    out.Q.row(i) = (Vector2d(w.P.row(i).transpose()) + C * e).transpose();
    const Vector2d c = Vector2d(w.P.row(i).transpose()) - s1 * e;
    out.object_poses.row(i) << c.x(), c.y(), w.theta[i];
    const NetRepulsion r = diagnostic_push(i, w.P.row(i).transpose(), e);
    out.repulsion.row(i) = r.force.transpose();
    out.min_distance[i] = r.min_distance;
    out.active_points = std::max(out.active_points, r.active);
  }
  for (Eigen::Index j = 0; j + 1 < N; ++j) {
    out.spring_energy += spring_energy(k, out.P.row(j + 1).transpose(), out.P.row(j).transpose(), w.l0p[j]);
    out.spring_energy += spring_energy(k, out.Q.row(j + 1).transpose(), out.Q.row(j).transpose(), w.l0q[j]);
  }
  out.smallest_distance = out.min_distance.minCoeff();
  out.max_move_last_sweep = last_sweep_move;
  out.converged = last_sweep_move <= s.tolerance;
  return out;
}

}  // namespace hyperspring
