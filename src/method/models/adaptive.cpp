// The adaptive obstacle model (see the header) and its driver instance.
#include "method/models/adaptive.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/validation.hpp"

namespace hyperspring::detail {

void AdaptiveModel::validate(const OptimizerSettings& s, const KeyPaths& keys) {
  const AdaptiveSettings& a = s.adaptive;
  auto key = [&](const char* f) { return keys(std::string("adaptive.") + f); };
  auto in_range = [&](const char* f, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi))
      throw_invalid(key(f) + " must be in [" + format_value(lo) + ", " + format_value(hi) + "], got " + format_value(v));
  };
  require_non_negative(key("robot_radius").c_str(), a.robot_radius);
  require_non_negative(key("clearance_margin").c_str(), a.clearance_margin);
  require_positive(key("check_tolerance").c_str(), a.check_tolerance);
  require_positive(key("time_budget").c_str(), a.time_budget);
  if (a.max_attempts < 1) throw_invalid(key("max_attempts") + " must be >= 1, got " + std::to_string(a.max_attempts));
  if (a.check_every < 0) throw_invalid(key("check_every") + " must be >= 0, got " + std::to_string(a.check_every));
  if (!(a.uncertified_speed_fraction > 0.0 && a.uncertified_speed_fraction <= 1.0))
    throw_invalid(key("uncertified_speed_fraction") + " must be in (0, 1], got " + format_value(a.uncertified_speed_fraction));
  require_non_negative(key("uncertified_stop_distance").c_str(), a.uncertified_stop_distance);
  require_positive(key("B_min").c_str(), a.B_min);
  if (!(a.B_max >= a.B_min) || !std::isfinite(a.B_max))
    throw_invalid(key("B_max") + " must be finite and >= B_min, got " + format_value(a.B_max));
  require_positive(key("intrusion_scale").c_str(), a.intrusion_scale);
  require_positive(key("clutter_d_min").c_str(), a.clutter_d_min);
  if (a.iterations_max < 1)
    throw_invalid(key("iterations_max") + " must be >= 1, got " + std::to_string(a.iterations_max));
  in_range("proximity_power", a.proximity_power, 0.0, 8.0);
  in_range("bending_k", a.bending_k, 0.0, 10.0);
  require_positive(key("shift_step").c_str(), a.shift_step);
  require_positive(key("rotate_step").c_str(), a.rotate_step);
  require_positive(key("lattice_offset").c_str(), a.lattice_offset);
  require_positive(key("lattice_step").c_str(), a.lattice_step);
  in_range("lattice_turn", a.lattice_turn, 1e-9, 0.5 * kPi);
  require_positive(key("lattice_turn_step").c_str(), a.lattice_turn_step);
  for (std::size_t i = 0; i < a.candidates.size(); ++i) {
    const AdaptiveCandidate& c = a.candidates[i];
    const std::string at = key("candidates") + "[" + std::to_string(i) + "]" + (c.name.empty() ? "" : " (" + c.name + ")");
    auto bad = [&](const char* f, const std::string& rule, double v) {
      throw_invalid(at + "." + f + " must be " + rule + ", got " + format_value(v));
    };
    if (!(c.n >= 1.0) || !std::isfinite(c.n)) bad("n", "finite and >= 1", c.n);
    if (!(c.B >= 0.0) || !std::isfinite(c.B)) bad("B", "finite and >= 0", c.B);
    if (!(c.d_max > 0.0) || !std::isfinite(c.d_max)) bad("d_max", "finite and > 0", c.d_max);
    if (!(c.d_min >= c.d_max) || !std::isfinite(c.d_min)) bad("d_min", "finite and >= d_max", c.d_min);
    if (!(c.k > 0.0) || !std::isfinite(c.k)) bad("k", "finite and > 0", c.k);
    if (c.iterations < 1 || c.iterations > kMaxOptimizerIterations)
      bad("iterations", "in [1, " + std::to_string(kMaxOptimizerIterations) + "]", c.iterations);
  }
  const double offsets = 2.0 * std::floor(a.lattice_offset / a.lattice_step) + 1.0;
  const double turns = 2.0 * std::floor(a.lattice_turn / a.lattice_turn_step) + 1.0;
  if (offsets > 201.0)
    throw_invalid(key("lattice_offset") + " / " + key("lattice_step") + " gives " + format_value(offsets) +
                  " offsets; at most 201");
  if (turns > 61.0)
    throw_invalid(key("lattice_turn") + " / " + key("lattice_turn_step") + " gives " + format_value(turns) +
                  " headings; at most 61");
  if (offsets * turns > 4000.0)
    throw_invalid("the lattice has " + format_value(offsets * turns) + " states (offsets × headings); at most 4000");
}

AdaptiveModel::AdaptiveModel(const ModelInputs& in)
    : kernel_(kernel_of(in.potential)),
      s1_(in.potential.s1()),
      reach_x_((1.0 + in.potential.d_min()) * in.potential.a()),
      reach_y_((1.0 + in.potential.d_min()) * in.potential.b()),
      power_(in.settings.adaptive.proximity_power),
      beta_(in.settings.adaptive.bending_k / (1.0 + in.settings.adaptive.bending_k)),
      proximity_(in.settings.adaptive.proximity_weighting),
      lateral_(in.settings.adaptive.lateral_push),
      bending_(in.settings.adaptive.bending),
      grid_(reachable_obstacle_grid(in.obstacles, in.P, in.settings.max_step, in.settings.iterations,
                                    std::abs(s1_) + std::hypot(reach_x_, reach_y_), 0.5 * reach_y_)) {}

AdaptiveModel::Sums AdaptiveModel::gather(const Vector2d& P, const Vector2d& e) const {
  const Vector2d c = centre_from_support(P, e, s1_);
  Sums s;
  grid_.for_each_in_rectangle(c, e, reach_x_, reach_y_, [&](const Vector2d& o, int) {
    const Vector2d local = to_local(o, c, e);
    if (std::abs(local.x()) > reach_x_ || std::abs(local.y()) > reach_y_) return;
    Vector2d push;
    double d;
    if (!kernel_.push_local(local, &push, &d)) return;
    s.min_d = std::min(s.min_d, d);
    if (d > kernel_.d_min()) return;
    const double w = proximity_ ? std::pow(std::max(d, 0.02), -power_) : 1.0;  // d: 0 on the hyperellipse
    const double share2 = kernel_.lever_share_robot2(local.x());
    s.force += w * push;
    s.share1 += w * (1.0 - share2) * push;
    s.share2 += w * share2 * push;
    s.weight += w;
    ++s.active;
  });
  return s;
}

PushShares AdaptiveModel::push(Eigen::Index, const Vector2d& P, const Vector2d& e) {
  const Sums s = gather(P, e);
  if (s.active == 0) return {};
  Matrix2d R;
  R << e.x(), -e.y(), e.y(), e.x();
  PushShares out{R * (s.share1 / s.weight), R * (s.share2 / s.weight)};
  if (lateral_) {  // keep only the component across the object's axis
    const Vector2d t(-e.y(), e.x());
    out.robot1 = out.robot1.dot(t) * t;
    out.robot2 = out.robot2.dot(t) * t;
  }
  return out;
}

PoseDiagnostics AdaptiveModel::diagnose(Eigen::Index, const Vector2d& P, const Vector2d& e) {
  const Sums s = gather(P, e);
  Matrix2d R;
  R << e.x(), -e.y(), e.y(), e.x();
  return {s.active ? Vector2d(R * (s.force / s.weight)) : Vector2d::Zero(), s.active, s.min_d};
}

void AdaptiveModel::bend(const PathState& w, Eigen::Index i, const StepLimits& lim, Vector2d* P, double* theta) const {
  if (!bending_ || beta_ <= 0.0) return;
  Vector2d dP = 0.5 * beta_ * (w.point(i - 1) + w.point(i + 1) - 2.0 * *P);
  if (dP.norm() > lim.max_step) dP *= lim.max_step / dP.norm();
  *P += dP;
  *theta += std::clamp(beta_ * (0.5 * (w.theta[i - 1] + w.theta[i + 1]) - *theta), -lim.max_dtheta, lim.max_dtheta);
}

OptimizerResult run_adaptive_attempt(const OptimizeCall& call, AdaptiveModel::Checkpoint checkpoint) {
  return run_driver<AdaptiveModel>(call, [&](AdaptiveModel& m) { m.set_checkpoint(std::move(checkpoint)); });
}

}  // namespace hyperspring::detail
