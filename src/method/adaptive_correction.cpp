// The `adaptive` correction (docs/method.md, "The adaptive correction"):
//   0. the given path, if it already certifies against the sensed points, is returned
//      unchanged (the correction never breaks a path it can prove clear);
//   1. coefficients from the sensed scan by the documented rule (sense → rule);
//   2. after each attempt the exact formation certificate (object and both discs,
//      motion included) against the sensed points; on failure escalate: the rule's
//      coefficients at full strength and budget, then start candidates (heading
//      exploration): witness repairs (the best path so far, shifted and turned
//      locally away from its worst contact) alternating with laterally shifted copies;
//      before them the lattice candidate (lattice_candidate.hpp), as it is and then
//      polished by the springs, then the coefficients of each tuned profile given as a
//      candidate (kind "profile"),
//   until one certifies, max_attempts or time_budget. The report is in the result.
// time_budget is also checked inside an attempt: after every optimiser sweep, and (through a
// cancellation scope of the correction, polled every 20 ms) inside the certificate checks and
// the lattice search; a check the budget cut short counts as unproven (clearance −∞), the
// lattice candidate it cut is skipped, and the result says budget_exhausted.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "hyperspring/cancellation.hpp"
#include "hyperspring/formation.hpp"
#include "hyperspring/geometry/formation_certificate.hpp"
#include "method/lattice_candidate.hpp"
#include "method/models/adaptive.hpp"

namespace hyperspring::detail {

namespace {

using Clock = std::chrono::steady_clock;

/// What the scan says about the start path (docs/method.md, "Coefficient rule").
struct Features {
  double intrusion = 0.0;  ///< largest depth [m] by which sensed points reach within margin of the object's sides
  bool two_sided = false;  ///< at the worst pose, returns within 0.5 m on both sides
  int side = 0;            ///< +1: the nearest returns are mostly on the left, −1 right
};

struct Path {
  RowMatrixX2d P;
  VectorXd theta;
};

PoseMatrix poses_of(const Path& p, double s1) {
  PoseMatrix out(p.P.rows(), 3);
  for (Eigen::Index i = 0; i < p.P.rows(); ++i) {
    const Vector2d c = centre_from_support(p.P.row(i).transpose(), heading_vector(p.theta[i]), s1);
    out.row(i) << c.x(), c.y(), p.theta[i];
  }
  return out;
}

Path path_of(const PoseMatrix& poses, double s1) {
  Path p{RowMatrixX2d(poses.rows(), 2), poses.col(2)};
  for (Eigen::Index i = 0; i < poses.rows(); ++i)
    p.P.row(i) = support_point(Vector2d(poses(i, 0), poses(i, 1)), heading_vector(poses(i, 2)), s1).transpose();
  return p;
}

Features sense(const PoseMatrix& poses, double L, double H, double r, double margin, const PointsRef& pts) {
  Features f;
  double side_sum = 0.0, worst = -1.0;
  const double hx = 0.5 * L + r, hy = 0.5 * H, reach = 1.0;
  for (Eigen::Index i = 0; i < poses.rows(); ++i) {
    poll_cancellation();  // every pose looks at every point: the correction's budget may end it
    const Vector2d c(poses(i, 0), poses(i, 1)), e = heading_vector(poses(i, 2));
    double gl = reach, gr = reach;
    for (Eigen::Index j = 0; j < pts.rows(); ++j) {
      const Vector2d rel = pts.row(j).transpose() - c;
      const double x = e.dot(rel), y = e.x() * rel.y() - e.y() * rel.x();
      if (std::abs(x) > hx || std::abs(y) > hy + reach) continue;
      if (y >= 0.0) gl = std::min(gl, y - hy);
      else gr = std::min(gr, -y - hy);
    }
    const double depth = margin - std::min(gl, gr);
    if (depth > worst) {
      worst = depth;
      f.two_sided = gl < 0.5 && gr < 0.5;
    }
    side_sum += 1.0 / std::max(gl + hy, 0.05) - 1.0 / std::max(gr + hy, 0.05);
  }
  f.intrusion = std::max(0.0, worst);
  f.side = side_sum > 0.0 ? 1 : (side_sum < 0.0 ? -1 : 0);
  return f;
}

/// The interior shifted by `shift` [m] along each pose's left normal, weighted sin²(πu), u ∈ [0, 1] the index.
PoseMatrix shifted(const PoseMatrix& poses, double shift) {
  PoseMatrix out = poses;
  const Eigen::Index n = poses.rows();
  for (Eigen::Index i = 1; i + 1 < n; ++i) {
    const double u = static_cast<double>(i) / static_cast<double>(n - 1), g = std::pow(std::sin(kPi * u), 2);
    out(i, 0) -= shift * g * std::sin(poses(i, 2));
    out(i, 1) += shift * g * std::cos(poses(i, 2));
  }
  return out;
}

/// A witness repair: around the worst contact (segment j, obstacle point o) the poses
/// move away from o across the object's axis and turn the near end away from it.
PoseMatrix repaired(const PoseMatrix& poses, Eigen::Index j, const Vector2d& o, double depth, double L, double spacing,
                    double rotate_step) {
  PoseMatrix out = poses;
  const Eigen::Index n = poses.rows();
  const Vector2d c(poses(j, 0), poses(j, 1)), e = heading_vector(poses(j, 2));
  const Vector2d rel = o - c;
  const double x = e.dot(rel), y = e.x() * rel.y() - e.y() * rel.x();
  const double away = y >= 0.0 ? -1.0 : 1.0;                          // across the axis, away from o
  const double turn = std::abs(x) > 0.25 * L ? -std::copysign(1.0, x * y) : 0.0;  // near end away from o
  const double sigma = std::max(1.0, 0.5 * L / std::max(spacing, 1e-9));
  for (Eigen::Index i = 1; i + 1 < n; ++i) {
    const double g = std::exp(-0.5 * std::pow(static_cast<double>(i - j) / sigma, 2));
    const Vector2d ni(-std::sin(poses(i, 2)), std::cos(poses(i, 2)));
    out(i, 0) += away * depth * g * ni.x();
    out(i, 1) += away * depth * g * ni.y();
    out(i, 2) += turn * rotate_step * g;
  }
  return out;
}

struct Checked {
  FormationCertificateResult cert;
  double clearance = 0.0;
};

}  // namespace

struct AdaptiveRun {
  const OptimizeCall& call;
  const AdaptiveSettings& a;
  double L, H, s1, s2;
  Obstacles sensed;
  Clock::time_point t0 = Clock::now();
  OptimizerResult best;
  Checked best_check;
  std::vector<AdaptiveAttempt> attempts;
  OptimizerResult last_result, last_repair;  // the latest attempt's result; the latest repair's
  Checked last_check, last_repair_check;
  bool repair_base = false;  // a repair has been made: the next one builds on it
  CancellationCheck outer = current_cancellation_check();  // the caller's (Ctrl-C): always honoured
  bool cancelled = false;      // the caller's check asked to stop
  bool budget_hit = false;     // time_budget has ended (part of) the correction

  explicit AdaptiveRun(const OptimizeCall& c)
      : call(c), a(c.settings.adaptive), L(c.potential.length()), H(c.potential.width()), s1(c.potential.s1()),
        s2(c.potential.s2()) {
    sensed.points = c.obstacles;
    best_check.clearance = -std::numeric_limits<double>::infinity();
  }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0).count(); }
  /// The correction's cancellation check: the caller's, then (outside the sweeps) the budget.
  bool stop_requested() {
    if (outer && outer()) return cancelled = true;
    if (elapsed() < a.time_budget) return false;
    return budget_hit = true;
  }
  /// After a Cancelled: rethrows it when the caller asked; otherwise the budget did (returns).
  void budget_or_rethrow() const {
    if (cancelled) throw Cancelled();
  }
  /// The certificate of `poses`; unproven (clearance −∞) when the budget ends it or has ended.
  Checked check(const PoseMatrix& poses) {
    Checked k{{}, -std::numeric_limits<double>::infinity()};
    if (budget_hit) return k;
    CertificateSettings cs;
    cs.corner_tolerance = a.check_tolerance;
    try {
      k.cert = certify_formation(poses, L, H, s1, s2, a.robot_radius, sensed, cs);
    } catch (const Cancelled&) {
      budget_or_rethrow();
      return k;
    }
    k.clearance = k.cert.clearance_lower_bound;
    return k;
  }
  /// Records an attempt; keeps it if it is the best so far. True if it certified.
  bool record(AdaptiveAttempt at, OptimizerResult r, const Checked& k, double t_start) {
    at.clearance = k.clearance;
    at.certified = k.clearance > a.clearance_margin;
    at.seconds = elapsed() - t_start;
    attempts.push_back(at);
    if (k.clearance > best_check.clearance || best.object_poses.rows() == 0) {  // the first is kept even unproven
      best = std::move(r);
      best_check = k;
      best.returned_attempt = static_cast<int>(attempts.size()) - 1;
    }
    return at.certified;
  }
  /// One optimiser run from `start`; its time counts from t_start (default: now).
  bool attempt(const char* kind, const Path& start, double B, double d_min, int iterations, double shift, bool own_rest,
               double t_start = -1.0, const AdaptiveCandidate* candidate = nullptr) {
    if (t_start < 0.0) t_start = elapsed();
    PotentialParams pp = call.potential.params();
    pp.B = B;
    pp.d_min = std::max(d_min, 1.1 * pp.d_max);
    OptimizerSettings s = call.settings;
    if (candidate) {  // a tuned profile's coefficients as they are
      pp.n = candidate->n;
      pp.B = candidate->B;
      pp.d_max = candidate->d_max;
      pp.d_min = candidate->d_min;
      s.k = candidate->k;
      iterations = candidate->iterations;
    }
    const HyperellipticPotential pot(pp);
    s.iterations = iterations;
    s.model = ObstacleModel::adaptive;
    const std::optional<VectorXd> none;
    const OptimizeCall c{pot, s, start.P, start.theta, call.obstacles, own_rest ? none : call.rest_p,
                         own_rest ? none : call.rest_q};
    // The in-attempt self-check (check_every): the sweeps end at the first certified checkpoint.
    std::optional<Checked> stop_check;
    PoseMatrix stop_poses;
    // time_budget also ends the sweeps (checked after each one), not only the attempts; while it
    // does not bind the checkpoint returns false for the sweeps without a self-check, as before.
    const AdaptiveModel::Checkpoint checkpoint = [&](const PathState& w, int sweeps) {
      if (elapsed() >= a.time_budget) return budget_hit = true;
      if (a.check_every <= 0 || sweeps % a.check_every != 0) return false;
      PoseMatrix poses = poses_of(Path{w.P, w.theta}, s1);
      Checked k = check(poses);
      if (budget_hit) return true;
      if (!(k.clearance > a.clearance_margin)) return false;
      stop_check = std::move(k);
      stop_poses = std::move(poses);
      return true;
    };
    int done = 0;  // sweeps completed (a sweep the budget cuts in the middle is lost)
    const AdaptiveModel::Checkpoint counted = [&](const PathState& w, int sweeps) {
      done = sweeps;
      return checkpoint(w, sweeps);
    };
    OptimizerResult r;
    try {
      r = run_adaptive_attempt(c, counted);
    } catch (const Cancelled&) {  // the budget ended a sweep: the attempt stands as its start, unproven
      budget_or_rethrow();
      r = result_of(poses_of(start, s1));
      r.sweeps = done;
      r.converged = false;
    }
    // The checkpoint's check stands for the result's when the poses are the same bits.
    const Checked k = stop_check && stop_poses == r.object_poses ? *stop_check : check(r.object_poses);
    last_result = r;
    last_check = k;
    AdaptiveAttempt at{kind, pp.B, pp.d_min, s.k, iterations, r.sweeps, shift, 0.0, false, 0.0,
                       candidate ? candidate->name : std::string()};
    return record(std::move(at), std::move(r), k, t_start);
  }
  bool out_of_budget() {
    if (static_cast<int>(attempts.size()) >= a.max_attempts) return true;
    if (elapsed() >= a.time_budget) budget_hit = true;
    return budget_hit;
  }
  /// Records poses as an attempt without an optimiser run (their own P, Q, θ).
  bool record_poses(const char* kind, const PoseMatrix& poses, double t_start);
  /// `poses` as a result (their own P, Q, θ; no push).
  OptimizerResult result_of(const PoseMatrix& poses) const;
  bool unchanged();
  bool lattice_attempts(double B, double d_min, int iterations);
  void escalate();
  OptimizerResult finish();
};

bool AdaptiveRun::record_poses(const char* kind, const PoseMatrix& poses, double t_start) {
  const Checked k = check(poses);
  return record({kind, 0.0, 0.0, call.settings.k, 0, 0, 0.0, 0.0, false, 0.0, {}}, result_of(poses), k, t_start);
}

OptimizerResult AdaptiveRun::result_of(const PoseMatrix& poses) const {
  const Path path = path_of(poses, s1);
  OptimizerResult r;
  r.P = path.P;
  r.theta = path.theta;
  r.object_poses = poses;
  r.Q.resize(r.P.rows(), 2);
  for (Eigen::Index i = 0; i < r.P.rows(); ++i)
    r.Q.row(i) = support_point(r.P.row(i).transpose(), heading_vector(r.theta[i]), s2 - s1).transpose();
  r.repulsion = RowMatrixX2d::Zero(r.P.rows(), 2);
  r.min_distance = VectorXd::Constant(r.P.rows(), std::numeric_limits<double>::infinity());
  r.smallest_distance = std::numeric_limits<double>::infinity();
  r.converged = true;
  return r;
}

bool AdaptiveRun::unchanged() {
  const Path given{call.P, call.theta};
  return record_poses("unchanged", poses_of(given, s1), 0.0);
}

bool AdaptiveRun::lattice_attempts(double B, double d_min, int iterations) {
  const double t_start = elapsed();
  PoseMatrix lat;
  try {
    lat = lattice_candidate(poses_of(Path{call.P, call.theta}, s1), call.obstacles,
                            {L, H, s1, s2, a.robot_radius, a.clearance_margin}, a);
  } catch (const Cancelled&) {
    budget_or_rethrow();
    return false;  // the budget ended the lattice search: no candidate
  }
  if (record_poses("lattice", lat, t_start)) return true;
  return !out_of_budget() && attempt("lattice_springs", path_of(lat, s1), B, d_min, iterations, 0.0, true);
}

void AdaptiveRun::escalate() {
  const HyperellipticPotential& p = call.potential;
  const Path given{call.P, call.theta};
  const PoseMatrix poses0 = poses_of(given, s1);
  const int it0 = call.settings.iterations;
  double B = p.B(), d_min = p.d_min();
  int iterations = it0, side = 1;
  if (a.adapt_coefficients) {
    Features f;
    try {
      f = sense(poses0, L, H, a.robot_radius, a.clearance_margin, call.obstacles);
    } catch (const Cancelled&) {
      budget_or_rethrow();
      return;  // the budget ended the sensing: no attempt beyond the given path
    }
    const double u = std::clamp(f.intrusion / a.intrusion_scale, 0.0, 1.0);
    B = a.B_min + (a.B_max - a.B_min) * u;
    iterations = static_cast<int>(std::lround(it0 + (std::max(a.iterations_max, it0) - it0) * u));
    if (f.two_sided) d_min = std::min(d_min, a.clutter_d_min);
    side = f.side != 0 ? f.side : 1;
  }
  if (attempt("rule", given, B, d_min, iterations, 0.0, false) || out_of_budget()) return;
  const double B_full = std::max(B, a.B_max);
  const int it_full = std::max(iterations, a.iterations_max);
  if (attempt("escalated", given, B_full, d_min, it_full, 0.0, false) || out_of_budget()) return;
  if (a.lattice && (lattice_attempts(B_full, d_min, it_full) || out_of_budget())) return;
  for (const AdaptiveCandidate& c : a.candidates)
    if (attempt("profile", given, c.B, c.d_min, c.iterations, 0.0, false, -1.0, &c) || out_of_budget()) return;
  if (!a.heading_exploration) return;
  const double spacing = poses0.rows() > 1 ? (poses0.row(1).head<2>() - poses0.row(0).head<2>()).norm() : 1.0;
  int shift_index = 0;
  for (int round = 0; !out_of_budget(); ++round) {
    if (round % 2 == 0) {  // witness repair of the last repair (the best path for the first one)
      const FormationCertificateResult& c = repair_base ? last_repair_check.cert : best_check.cert;
      const PoseMatrix& base = repair_base ? last_repair.object_poses : best.object_poses;
      const bool object_worse = c.object.clearance_lower_bound <= c.robot_clearance;
      Eigen::Index j = object_worse ? c.object.segment + (c.object.fraction > 0.5 ? 1 : 0) : c.robot_segment;
      j = std::clamp<Eigen::Index>(j, 1, std::max<Eigen::Index>(1, base.rows() - 2));
      Vector2d o = c.object.witness_point;
      if (!object_worse || !o.allFinite()) {  // the robot's nearest point: approximate by the disc centre's side
        const double s = c.robot == 1 ? s1 : s2;
        const Vector2d x = base.row(j).head<2>().transpose() + s * heading_vector(base(j, 2));
        o = x + Vector2d(-std::sin(base(j, 2)), std::cos(base(j, 2))) * (side * 0.3);
      }
      const double depth = std::min(2.0 * a.shift_step, a.clearance_margin - (repair_base ? last_repair_check.clearance : best_check.clearance) + 0.1);
      const Path start = path_of(repaired(base, j, o, depth, L, spacing, a.rotate_step), s1);
      if (attempt("repair", start, B_full, d_min, it_full, depth, true)) return;
      last_repair = last_result;
      last_repair_check = last_check;
      repair_base = true;
    } else {  // laterally shifted copy of the given path: away from the nearest returns first
      const int k = shift_index++;
      const double shift = -side * (k % 2 == 0 ? 1.0 : -1.0) * a.shift_step * (1 + k / 2);
      if (attempt("shifted", path_of(shifted(poses0, shift), s1), B_full, d_min, it_full, shift, true)) return;
    }
  }
}

OptimizerResult AdaptiveRun::finish() {
  OptimizerResult out = std::move(best);
  out.attempts = std::move(attempts);
  out.certified_attempt = -1;
  for (std::size_t k = 0; k < out.attempts.size(); ++k)
    if (out.attempts[k].certified && static_cast<int>(k) == out.returned_attempt) out.certified_attempt = static_cast<int>(k);
  out.correction_seconds = elapsed();
  out.budget_exhausted = budget_hit && out.certified_attempt < 0;
  return out;
}

OptimizerResult run_adaptive(const OptimizeCall& call) {
  AdaptiveRun run(call);
  const CancellationScope scope([&run] { return run.stop_requested(); });
  if (!run.unchanged()) run.escalate();
  return run.finish();
}

}  // namespace hyperspring::detail
